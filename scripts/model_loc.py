#!/usr/bin/env python3
"""Lines of code of each of the paper's computations in each model of the registry.

    scripts/model_loc.py                  print the tables (markdown)
    scripts/model_loc.py --write FILE     replace the tables in FILE (between the markers)
    scripts/model_loc.py --check FILE     exit 1 if FILE's tables differ from the code's

The counting rule: a computation's lines are the non-blank lines of the
model function(s) that carry it out, from the signature (and a `template` /
`requires` line just above it) to the closing brace, less the lines that are
only a comment. Lines are as the code is formatted (clang-format, 120
columns). Each row names the Model-concept function(s) it counts; helper
functions a model writes for itself are counted once, in their own row, and
not again in each computation that calls them. The generated algebra (GA
models) is counted by its spec: the statements of algebras/NAME.gaspec.

The equation table lists the numbers the model's own comments cite, in the
function and in the comment block just above it: "(16)", "(7)-(9)", "eq 62",
"eqs. 65-66", "equation 8".

A function named in a row that cannot be found (or is found twice) is an
error, so a renamed or removed function fails the check instead of
silently dropping out of the table.
"""
import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def registry():
    """The registry's models (cmake/list_registry.cmake): (name, header, spec or None, class)."""
    out = subprocess.run(["cmake", "-P", os.path.join(ROOT, "cmake", "list_registry.cmake")], check=True,
                         capture_output=True, text=True).stdout
    models = []
    for line in out.splitlines():
        name, algebra, _, stem, klass = line.split()
        models.append((name, f"raytracer/models/{stem}.hpp", None if algebra == "-" else f"algebras/{algebra}.gaspec",
                       klass))
    return models


MODELS = registry()  # column, header, spec, class


def fn(name, params=None):
    """A static member function by name; `params` (a regex) picks an overload by its parameter list."""
    return ("fn", name, params)


def type_(name):
    """A member type, a struct or an alias."""
    return ("type", name, None)


# (group, computation, paper section, [entities]), the same entities in every
# model (the Model concept's); what else the class holds, the model's own
# algebra and helpers, is "the rest of the model class".
ROWS = [
    ("ray tracer", "point and direction from coordinates", "3", [fn("point"), fn("direction")]),
    ("ray tracer", "line through two points", "3", [fn("line", r"Point& \w+, const Point&")]),
    ("ray tracer", "plane through a point, with a normal", "3", [fn("plane", r"Point&.*Direction&")]),
    ("ray tracer", "sphere from centre and radius", "3", [fn("sphere")]),
    ("ray tracer", "triangle set-up (once per triangle)", "3", [fn("triangle"), fn("plane_of")]),
    ("paper", "rotation/translation operator from a motion", "x.1", [fn("transform")]),
    # A model may move every kind of element with one template (const X&).
    ("paper", "rotation/translation of a point", "x.1", [fn("apply", r"Point&|const X&")]),
    ("paper", "rotation of a direction", "x.1", [fn("rotate")]),
    ("paper", "rotation/translation of a line", "x.1", [fn("apply", r"Line&")]),
    ("paper", "rotation/translation of a plane", "x.1", [fn("apply", r"Plane&|const X&")]),
    ("paper", "line-plane intersection (BSP crossing)", "x.2", [fn("cross", r"Line&")]),
    ("ray tracer", "traversal form and axis-plane crossing (BSP)", "x.2", [fn("axis_line"), fn("cross", r"AxisLine")]),
    ("ray tracer", "triangle form for the four-at-a-time filter (BSP leaves)", "x.2", [fn("triangle_form")]),
    ("paper", "line-triangle intersection", "x.2", [fn("intersect", r"Triangle&")]),
    ("paper", "line-sphere intersection", "x.3", [fn("intersect", r"Sphere&")]),
    ("paper", "reflection of a directed line", "x.4", [fn("reflect")]),
    ("paper", "refraction (Snell's law)", "x.5", [fn("refract")]),
    ("paper", "angle between a line and a plane's normal", "3", [fn("cos_angle", r"Plane&")]),
    ("paper", "angle between two lines", "3", [fn("cos_angle", r"Line& \w+, const Line&")]),
    ("paper", "distance between two points", "3", [fn("distance")]),
    ("paper", "signed distance of a point to a plane", "3", [fn("signed_distance")]),
    ("shading", "blend of shading normals", "-", [fn("blend")]),
    ("shading", "coordinates out (BSP build, bounds)", "-", [fn("coordinates")]),
    ("shading", "chains of motions: compose, renormalize", "-", [fn("compose"), fn("renormalize")]),
    ("model", "representations (the seven Model types)", "x",
     [type_(t) for t in ("Point", "Direction", "Line", "Plane", "Sphere", "Transform", "Triangle")]),
]

MARK = ("<!-- model_loc.py: begin (generated; run scripts/model_loc.py --write docs/models.md) -->",
        "<!-- model_loc.py: end -->")


def code_part(line):
    """The line without its // comment (no string literal in these headers holds //)."""
    i = line.find("//")
    return line if i < 0 else line[:i]


def comment_part(line):
    i = line.find("//")
    return "" if i < 0 else line[i + 2:]


def is_code(line):
    return code_part(line).strip() != ""


class Header:
    def __init__(self, path, klass):
        self.path = path
        with open(os.path.join(ROOT, path), encoding="utf-8") as f:
            self.lines = f.read().split("\n")
        self.code = [code_part(l) for l in self.lines]
        self.klass = self._class_range(klass)

    def _match_brace(self, i, open_ch="{", close_ch="}"):
        """From line i, the line of the brace closing the first `open_ch` at or after line i."""
        depth, seen = 0, False
        for j in range(i, len(self.code)):
            for ch in self.code[j]:
                if ch == open_ch:
                    depth, seen = depth + 1, True
                elif ch == close_ch:
                    depth -= 1
                    if seen and depth == 0:
                        return j
        raise SystemExit(f"{self.path}:{i + 1}: unbalanced braces")

    def _class_range(self, klass):
        for i, c in enumerate(self.code):
            if re.match(r"\s*struct " + re.escape(klass) + r"\s*\{", c):
                return (i, self._match_brace(i))
        raise SystemExit(f"{self.path}: no model class")

    def _params(self, i, col):
        """The parameter list of a call-like text starting at line i, column col ('(')."""
        text, depth = "", 0
        for j in range(i, len(self.code)):
            start = col if j == i else 0
            for ch in self.code[j][start:]:
                if ch == "(":
                    depth += 1
                    if depth == 1:
                        continue
                elif ch == ")":
                    depth -= 1
                    if depth == 0:
                        return text
                text += ch
        return text

    def find(self, entity):
        """(first, last) line indices of the entity's definition."""
        kind, name, params = entity
        lo, hi = self.klass
        hits = []
        for i in range(lo + 1, hi):
            c = self.code[i]
            if kind == "fn":
                m = re.search(r"\bstatic\b[^;{=]*?\b" + re.escape(name) + r"\s*\(", c)
                if not m:
                    continue
                p = self._params(i, m.end() - 1)
                if params and not re.search(params, p):
                    continue
                first = i
                while first - 1 > lo and re.match(r"\s*(template\s*<|requires\b)", self.code[first - 1]):
                    first -= 1
                # a declaration ends at ';' before any '{'
                hits.append((first, self._match_brace(i)))
            elif kind == "type":
                if re.match(r"\s*struct " + re.escape(name) + r"\s*\{", c):
                    hits.append((i, self._match_brace(i)))
                elif re.match(r"\s*using " + re.escape(name) + r"\s*=", c):
                    j = i
                    while ";" not in self.code[j]:
                        j += 1
                    hits.append((i, j))
        if len(hits) != 1:
            where = ", ".join(str(a + 1) for a, _ in hits) or "nowhere"
            raise SystemExit(f"{self.path}: {kind} {name} {params or ''}: found {len(hits)} times ({where})")
        return hits[0]

    def preceding_comment(self, first):
        out, i = [], first - 1
        while i >= 0 and self.lines[i].strip().startswith("//"):
            out.append(self.lines[i])
            i -= 1
        return out[::-1]

    def code_lines(self, first, last):
        return {i for i in range(first, last + 1) if is_code(self.lines[i])}


def equations(texts):
    nums = set()
    for t in texts:
        for a, b in re.findall(r"\((\d{1,2})\)\s*-\s*\((\d{1,2})\)", t):
            nums.update(range(int(a), int(b) + 1))
        for a, b in re.findall(r"\b(?:eqs?\.?|equations?)\s*\(?(\d{1,2})\)?(?:\s*-\s*\(?(\d{1,2})\)?)?", t):
            nums.update(range(int(a), int(b or a) + 1))
        for a in re.findall(r"\((\d{1,2})\)", t):
            nums.add(int(a))
    return sorted(n for n in nums if 1 <= n <= 66)


def eq_text(nums):
    if not nums:
        return "-"
    runs, start = [], nums[0]
    for a, b in zip(nums, nums[1:] + [None]):
        if b != a + 1:
            runs.append(f"({start})" if start == a else f"({start})-({a})")
            start = b
    return ", ".join(runs)


def spec_counts(path):
    counts = {"type": 0, "constant": 0, "function": 0, "other": 0, "bench": 0}
    bench = False
    with open(os.path.join(ROOT, path), encoding="utf-8") as f:
        for line in f:
            if re.match(r"#.*for benchmarks and tests", line):
                bench = True  # from here on, functions the model does not call
            s = line.split("#", 1)[0].strip()
            if not s:
                continue
            k = s.split()[0]
            counts[k if k in counts else "other"] += 1
            if bench and k == "function":
                counts["bench"] += 1
    return counts


def measure():
    headers = {m: Header(h, k) for m, h, _, k in MODELS}
    rows = []  # (group, label, section, {model: (lines, shared, eqs)})
    used = {m: {} for m, _, _, _ in MODELS}  # line index -> the rows counting it
    found = []
    for r, (group, label, section, ents) in enumerate(ROWS):
        cells = {}
        for m, _, _, _ in MODELS:
            h = headers[m]
            lines, texts = set(), []
            for e in ents:
                first, last = h.find(e)
                lines |= h.code_lines(first, last)
                texts += [comment_part(l) for l in h.lines[first:last + 1]] + h.preceding_comment(first)
            for i in lines:
                used[m].setdefault(i, set()).add(r)
            cells[m] = (lines, equations(texts))
        found.append((group, label, section, cells))
    for group, label, section, cells in found:
        rows.append((group, label, section,
                     {m: (len(ls), any(len(used[m][i]) > 1 for i in ls), eqs) for m, (ls, eqs) in cells.items()}))
    totals = {}
    for m, hpath, spec, _ in MODELS:
        h = headers[m]
        lo, hi = h.klass
        klass = h.code_lines(lo, hi)
        paper = {i for i, rs in used[m].items() if any(ROWS[r][0] == "paper" for r in rs)}
        whole = h.code_lines(0, len(h.lines) - 1)
        comments = sum(1 for l in h.lines if l.strip().startswith("//"))
        totals[m] = {
            "paper": len(paper),
            "rest": len(klass - set(used[m])),
            "class": len(klass),
            "whole": len(whole),
            "comments": comments,
            "spec": spec_counts(spec) if spec else None,
            "spec_name": os.path.basename(spec) if spec else None,
        }
    return rows, totals


def table(rows, totals):
    names = [m for m, _, _, _ in MODELS]
    out = []
    sec = {"x": "4.x", "x.1": "4.x.1", "x.2": "4.x.2", "x.3": "4.x.3", "x.4": "4.x.4", "x.5": "4.x.5", "3": "3",
           "-": ""}
    out.append("| computation | paper | " + " | ".join(names) + " |")
    out.append("|---|---|" + "---:|" * len(names))

    def cell(c):
        n, shared, _ = c
        return f"{n}*" if shared else str(n)

    for group in ("ray tracer", "paper", "shading", "model"):
        if group == "shading":
            out.append("| **the paper's computations (the rows in italics, each line once)** | | " +
                       " | ".join(f"**{totals[m]['paper']}**" for m in names) + " |")
        for g, label, section, cells in rows:
            if g != group:
                continue
            lab = f"*{label}*" if g == "paper" else label
            out.append(f"| {lab} | {sec[section]} | " + " | ".join(cell(cells[m]) for m in names) + " |")
    out.append("| the rest of the model class (the model's own algebra and helpers, aliases, name, access) | | " +
               " | ".join(str(totals[m]["rest"]) for m in names) + " |")
    out.append("| **the model class** | | " + " | ".join(f"**{totals[m]['class']}**" for m in names) + " |")
    out.append("| the whole header, code lines | | " + " | ".join(str(totals[m]["whole"]) for m in names) + " |")
    out.append("| the whole header, comment lines | | " +
               " | ".join(str(totals[m]["comments"]) for m in names) + " |")

    def spec(m, key):
        s = totals[m]["spec"]
        if not s:
            return "-"
        if key == "function":
            return str(s["function"]) + (f" ({s['bench']})" if s["bench"] else "")
        return str(sum(v for k, v in s.items() if k != "bench"))

    out.append("| algebra spec: `function` statements | | " + " | ".join(spec(m, "function") for m in names) + " |")
    out.append("| algebra spec: all statements | | " + " | ".join(spec(m, "all") for m in names) + " |")
    out.append("")
    out.append("`*` the function also serves another row (one `apply` template that moves points and planes); "
               "the totals count each line once. In parentheses: of the spec's functions, those in the spec's "
               "section \"for benchmarks and tests\" (not for the model).")
    out.append("")
    out.append("Equation numbers cited in each function's comments (and in the comment just above it):")
    out.append("")
    out.append("| computation | " + " | ".join(names) + " |")
    out.append("|---|" + "---|" * len(names))
    for g, label, section, cells in rows:
        if g == "model" or all(not cells[m][2] for m in names):
            continue
        out.append(f"| {label} | " + " | ".join(eq_text(cells[m][2]) for m in names) + " |")
    return "\n".join(out) + "\n"


def splice(doc, tab):
    a, b = doc.find(MARK[0]), doc.find(MARK[1])
    if a < 0 or b < a:
        raise SystemExit(f"markers not found: {MARK[0]!r} ... {MARK[1]!r}")
    return doc[:a + len(MARK[0])] + "\n" + tab + doc[b:]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--write", metavar="FILE")
    g.add_argument("--check", metavar="FILE")
    args = ap.parse_args()
    tab = table(*measure())
    if args.write:
        with open(args.write, encoding="utf-8") as f:
            doc = f.read()
        new = splice(doc, tab)
        if new != doc:
            with open(args.write, "w", encoding="utf-8") as f:
                f.write(new)
        return 0
    if args.check:
        with open(args.check, encoding="utf-8") as f:
            doc = f.read()
        if splice(doc, tab) != doc:
            sys.stderr.write(f"{args.check}: the tables are out of date; the code gives:\n\n{tab}\n"
                             f"run: scripts/model_loc.py --write {args.check}\n")
            return 1
        print(f"{args.check}: tables up to date")
        return 0
    sys.stdout.write(tab)
    return 0


if __name__ == "__main__":
    sys.exit(main())
