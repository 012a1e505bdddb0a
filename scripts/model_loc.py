#!/usr/bin/env python3
"""Lines of code of each of the paper's computations in each of the five models.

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
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

MODELS = [  # column, header, spec
    ("3dla", "raytracer/models/la3d.hpp", None),
    ("3dga", "raytracer/models/ga3d.hpp", "algebras/e3ga.gaspec"),
    ("4dla", "raytracer/models/la4d.hpp", None),
    ("4dga", "raytracer/models/ga4d.hpp", "algebras/h3ga.gaspec"),
    ("5dga", "raytracer/models/ga5d.hpp", "algebras/c3ga.gaspec"),
]


def fn(name, params=None):
    """A static member function by name; `params` (a regex) picks an overload by its parameter list."""
    return ("fn", name, params)


def struct(name):
    return ("struct", name, None)


def using(name):
    return ("using", name, None)


ALL = object()  # the same entities in every model

# (group, computation, paper section, {model: [entities]} or ALL: [entities])
ROWS = [
    ("ray tracer", "point and direction from coordinates", "3", {ALL: [fn("point"), fn("direction")]}),
    ("ray tracer", "line through two points", "3", {ALL: [fn("line", r"Point& \w+, const Point&")]}),
    ("ray tracer", "plane through a point, with a normal", "3", {ALL: [fn("plane", r"Point&.*Direction&")]}),
    ("ray tracer", "sphere from centre and radius", "3", {ALL: [fn("sphere")]}),
    ("ray tracer", "triangle set-up (once per triangle)", "3", {ALL: [fn("triangle"), fn("plane_of")]}),
    ("paper", "rotation/translation operator from a motion", "x.1", {ALL: [fn("transform")]}),
    ("paper", "rotation/translation of a point", "x.1", {
        "3dla": [fn("apply", r"Point&")], "3dga": [fn("apply", r"Point&")], "4dla": [fn("apply", r"Point&")],
        "4dga": [fn("apply", r"const X&")], "5dga": [fn("apply", r"Point&")]}),
    ("paper", "rotation of a direction", "x.1", {ALL: [fn("rotate")]}),
    ("paper", "rotation/translation of a line", "x.1", {ALL: [fn("apply", r"Line&")]}),
    ("paper", "rotation/translation of a plane", "x.1", {
        "3dla": [fn("apply", r"Plane&")], "3dga": [fn("apply", r"Plane&")], "4dla": [fn("apply", r"Plane&")],
        "4dga": [fn("apply", r"const X&")], "5dga": [fn("apply", r"Plane&")]}),
    ("paper", "line-plane intersection (BSP crossing)", "x.2", {ALL: [fn("cross", r"Line&")]}),
    ("ray tracer", "traversal form and axis-plane crossing (BSP)", "x.2",
     {ALL: [fn("axis_line"), fn("cross", r"AxisLine")]}),
    ("ray tracer", "triangle form for the four-at-a-time filter (BSP leaves)", "x.2", {ALL: [fn("triangle_form")]}),
    ("paper", "line-triangle intersection", "x.2", {ALL: [fn("intersect", r"Triangle&")]}),
    ("paper", "line-sphere intersection", "x.3", {ALL: [fn("intersect", r"Sphere&")]}),
    ("paper", "reflection of a directed line", "x.4", {ALL: [fn("reflect")]}),
    ("paper", "refraction (Snell's law)", "x.5", {ALL: [fn("refract")]}),
    ("paper", "angle between a line and a plane's normal", "3", {ALL: [fn("cos_angle", r"Plane&")]}),
    ("paper", "angle between two lines", "3", {ALL: [fn("cos_angle", r"Line& \w+, const Line&")]}),
    ("paper", "distance between two points", "3", {ALL: [fn("distance")]}),
    ("paper", "signed distance of a point to a plane", "3", {ALL: [fn("signed_distance")]}),
    ("shading", "blend of shading normals", "-", {ALL: [fn("blend")]}),
    ("shading", "coordinates out (BSP build, bounds)", "-", {ALL: [fn("coordinates")]}),
    ("shading", "chains of motions: compose, renormalize (issue 12)", "-", {
        "3dla": [fn("compose"), fn("renormalize")], "3dga": [fn("compose"), fn("renormalize")],
        "4dla": [fn("compose"), fn("renormalize"), fn("rigid")],
        "4dga": [fn("compose"), fn("renormalize"), struct("Matrix"), fn("matrix_of")],
        "5dga": [fn("compose"), fn("renormalize")]}),
    ("model", "representations (the seven Model types)", "x", {
        "3dla": [using("Point"), using("Direction"), struct("Line"), struct("Plane"), struct("Sphere"),
                 struct("Transform"), struct("Triangle")],
        "3dga": [using("Point"), using("Direction"), struct("Line"), struct("Plane"), struct("Sphere"),
                 struct("Transform"), struct("Triangle")],
        "4dla": [using("Point"), using("Direction"), struct("Plucker"), struct("Line"), struct("Plane"),
                 struct("Sphere"), struct("Transform"), struct("Triangle")],
        "4dga": [using("Point"), using("Direction"), struct("Line"), using("Plane"), struct("Sphere"),
                 using("Transform"), struct("Triangle")],
        "5dga": [using("Point"), using("Direction"), struct("Line"), struct("Plane"), using("Sphere"),
                 using("Transform"), struct("Triangle")]}),
    ("model", "the model's own algebra and helpers", "-", {
        "3dla": [struct("Vec"), fn("add"), fn("sub"), fn("mul"), fn("madd"), fn("dot"), fn("cross_product"),
                 fn("unit")],
        "3dga": [fn("scalar"), fn("sandwich")],
        "4dla": [struct("Vec3"), fn("add"), fn("sub"), fn("mul", r"F s"), fn("madd"), fn("dot"),
                 fn("cross_product"), struct("Vec4"), fn("side"), fn("line_through"), fn("mul", r"\[4\]\[4\]")],
        "4dga": [fn("dir")],
        "5dga": [fn("direction_of"), fn("as_point")]}),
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
    def __init__(self, path):
        self.path = path
        with open(os.path.join(ROOT, path), encoding="utf-8") as f:
            self.lines = f.read().split("\n")
        self.code = [code_part(l) for l in self.lines]
        self.klass = self._class_range()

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

    def _class_range(self):
        for i, c in enumerate(self.code):
            if re.match(r"\s*struct (LA3D|LA4D|GA3D|GA4D|GA5D)\s*\{", c):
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
            elif kind == "struct":
                if re.match(r"\s*struct " + re.escape(name) + r"\s*\{", c):
                    hits.append((i, self._match_brace(i)))
            elif kind == "using":
                if re.match(r"\s*using " + re.escape(name) + r"\s*=", c):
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
    headers = {m: Header(h) for m, h, _ in MODELS}
    rows = []  # (group, label, section, {model: (lines, shared, eqs)})
    used = {m: {} for m, _, _ in MODELS}  # line index -> the rows counting it
    found = []
    for r, (group, label, section, sel) in enumerate(ROWS):
        cells = {}
        for m, _, _ in MODELS:
            h = headers[m]
            ents = sel.get(m, sel.get(ALL))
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
    for m, hpath, spec in MODELS:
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
    names = [m for m, _, _ in MODELS]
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
    out.append("| the rest of the model class (aliases, name, access) | | " +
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
    out.append("`*` the function also serves another row (4dga's one `apply` template moves points and planes); "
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
