#!/usr/bin/env python3
"""Instruction counts of every configuration's render phase, by callgrind.

Figure 4's times are noisy on a shared machine; the instructions a render
executes are not. This renders the scene once per configuration under
callgrind, counting only the render phase (the tile loop of
Renderer::render: the same phase figure4 times, scene loading and the BSP
build left out), with the BSP (full render) and without it (--prepass: the
recorded candidates replayed), and writes each configuration's count beside
the baseline's (3D LA), split by where the instructions go, and the model
functions that are calls of their own, side by side with the baseline's.

  scripts/instruction_counts.py [--bin build/bin] [--scene scenes/paper.scene]
      [--size 320x240] [--figure4 docs/results/figure4.json] [--jobs 2]
      [--configs NAME,...] [--markdown FILE] [--json FILE]

Needs valgrind (callgrind, callgrind_annotate).
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

# The render phase: the per-worker tile loop (a std::function) that
# Renderer::for_tiles hands to run_workers for render(); the prepass has its
# own, which is not counted.
RENDER_PHASE = "std::_Function_handler<void (int), rt::Renderer<*>::for_tiles<*::render(*"
# The registry's configurations (raytrace --list-configs --json), and from
# them the baseline model, the model classes' and the algebras' function names;
# set by load_registry.
CONFIGS = []
BASELINE = None
MODEL_CLASS = None
ALGEBRA_FUNCTION = None

# Where instructions go, by function name (first match wins). Model
# functions the compiler inlined count where they were inlined.
CATEGORIES = [
    ("leaf tests", lambda f: "candidate_lanes<" in f),  # shared: 4 triangle forms at a time
    ("traversal", lambda f: f.startswith("rt::World<") or f.startswith("rt::Bsp<")),
    ("shading", lambda f: "rt::Renderer<" in f),
    ("model functions", lambda f: MODEL_CLASS.match(f) is not None),
    ("generated functions", lambda f: ALGEBRA_FUNCTION.match(f) is not None),
    ("textures", lambda f: f.startswith("rt::Texture::")),
]


def load_figure4(path):
    """figure4's rows by configuration, in its order; None for ''."""
    if not path:
        return None
    if not os.path.isfile(path):
        sys.exit(f"instruction_counts.py: --figure4 {path}: no such file ('' for none)")
    try:
        rows = json.load(open(path))
        return {(r["model"], r["impl"], r["precision"]): r for r in rows}
    except (ValueError, KeyError, TypeError) as e:
        sys.exit(f"instruction_counts.py: {path}: not figure4's JSON ({type(e).__name__}: {e})")


def load_registry(bin_dir):
    """Reads the registry from BIN/raytrace --list-configs --json."""
    global CONFIGS, BASELINE, MODEL_CLASS, ALGEBRA_FUNCTION
    exe = os.path.join(bin_dir, "raytrace")
    if not os.access(exe, os.X_OK):
        sys.exit(f"instruction_counts.py: {exe} is missing; run ./build.sh first")
    CONFIGS = json.loads(subprocess.run([exe, "--list-configs", "--json"], check=True, capture_output=True,
                                        text=True).stdout)
    BASELINE = next(c["model"] for c in CONFIGS if c["baseline"])
    classes = sorted({re.escape(c["type"]) for c in CONFIGS})
    algebras = sorted({re.escape(c["algebra"]) for c in CONFIGS if c["algebra"]})
    MODEL_CLASS = re.compile(r"^(" + "|".join(classes) + r")<[^>]*(<[^>]*>)?[^>]*>::(\w+)")
    ALGEBRA_FUNCTION = re.compile(r"^(" + "|".join(algebras) + r")::(f32|f64)::(\w+)")


def configurations(figure4):
    """figure4's configurations, or else the registry's: double before float, in the registry's order."""
    if figure4:
        return list(figure4)
    return [(c["model"], c["impl"], c["precision"]) for p in ("double", "float") for c in CONFIGS
            if c["precision"] == p]


def exe_name(model, impl, precision):
    return f"rt-{model}-{precision}" if impl == "none" else f"rt-{model}-{impl}-{precision}"


def parse_annotate(text):
    """Self Ir and calls per function from `callgrind_annotate --tree=caller`."""
    funcs, calls, total = {}, 0, None
    for line in text.splitlines():
        m = re.match(r"^\s*([\d,]+) \([ \d.]+%\)\s+PROGRAM TOTALS", line)
        if m:
            total = int(m.group(1).replace(",", ""))
            continue
        m = re.match(r"^\s*([\d,]+) \([ \d.]+%\)\s+<\s+\S*?:.*\(([\d,]+)x\)", line)
        if m:
            calls += int(m.group(2).replace(",", ""))
            continue
        m = re.match(r"^\s*([\d,]+) \([ \d.]+%\)\s+\*\s+[^:]*:(.*?)(?: \[[^\]]*\])?\s*$", line)
        if m:
            name = re.sub(r"'\d+$", "", m.group(2))  # recursion levels of one function
            ir = int(m.group(1).replace(",", ""))
            f = funcs.setdefault(name, {"ir": 0, "calls": 0})
            f["ir"] += ir
            f["calls"] += calls
            calls = 0
            continue
        if not line.strip():
            calls = 0
    return total, funcs


def measure(binary, scene, size, prepass):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "callgrind.out")
        cmd = ["valgrind", "--tool=callgrind", f"--toggle-collect={RENDER_PHASE}", f"--callgrind-out-file={out}",
               binary, "--scene", scene, "--out", os.path.join(tmp, "image.png"), "--size", size, "--threads", "1",
               "--quiet"] + (["--prepass"] if prepass else [])
        run = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if run.returncode != 0:
            own = "\n".join(l for l in run.stderr.splitlines() if not re.match(r"^==\d+==", l))  # not valgrind's
            raise RuntimeError(f"{os.path.basename(binary)}{' --prepass' if prepass else ''} failed "
                               f"(exit {run.returncode}):\n{own[-2000:]}")
        text = subprocess.run(["callgrind_annotate", "--tree=caller", "--threshold=100", out], check=True,
                              capture_output=True, text=True).stdout
    total, funcs = parse_annotate(text)
    if not total:
        raise RuntimeError(f"{binary}: callgrind counted nothing in the render phase ({RENDER_PHASE})")
    by_category = {name: 0 for name, _ in CATEGORIES}
    by_category["other"] = 0
    for f, v in funcs.items():
        cat = next((name for name, test in CATEGORIES if test(f)), "other")
        by_category[cat] += v["ir"]
    if sum(by_category.values()) != total:  # every function read: the split accounts for every instruction
        raise RuntimeError(f"{binary}: the functions' counts sum to {sum(by_category.values())}, "
                           f"not the total {total}")
    model_functions = {}
    for f, v in funcs.items():
        m = MODEL_CLASS.match(f) or ALGEBRA_FUNCTION.match(f)
        if m and v["calls"]:
            key = m.group(3) if MODEL_CLASS.match(f) else f"{m.group(1)}::{m.group(3)}"
            # Overloads (intersect with a triangle or a sphere) by the roles of
            # their parameters: the core's Line, Triangle, Sphere and Transform
            # by name, any other value (a point, plane, scalar, hit) as x.
            sig = f[f.index("(", m.end()):] if "(" in f[m.end():] else ""
            key += "(" + ", ".join(role(a) for a in split_args(sig)) + ")"
            e = model_functions.setdefault(key, {"ir": 0, "calls": 0})
            e["ir"] += v["ir"]
            e["calls"] += v["calls"]
    return {"total": total, "categories": by_category, "functions": model_functions}


def role(parameter):
    name = re.sub(r"\b(const|volatile)\b|[&*\s]", "", parameter).split("::")[-1]
    return name if name in ("Line", "Triangle", "Sphere", "Transform") else "x"


def split_args(sig):
    """The parameter types of '(A, B<C, D>, E)'."""
    inner = sig[1:sig.rfind(")")] if sig.startswith("(") else ""
    out, depth, cur = [], 0, ""
    for ch in inner:
        if ch in "<(":
            depth += 1
        elif ch in ">)":
            depth -= 1
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if cur.strip():
        out.append(cur.strip())
    return out


def mega(x):
    return f"{x / 1e6:.1f}"


def markdown(results, configs, times, args):
    lines = []
    lines.append(f"Scene {args.scene} at {args.size}, one thread, the render phase only (as figure4 times it), "
                 "counted by callgrind (`scripts/instruction_counts.py`): millions of instructions executed, "
                 f"and the ratio to {BASELINE} in the same precision" + (f", beside the time ratio of {args.figure4}. "
                                                                   if times else ". ") +
                 "Instructions are not cycles (a division or a cache miss costs more than an addition), "
                 "but they do not move with the machine's load.")
    lines.append("")
    lines.append("### The render phase")
    lines.append("")
    timed = bool(times)  # figure4's time ratios, when its JSON was given
    lines.append("| model | impl | precision | full render (M instr.) | ratio |" + (" time ratio |" if timed else "")
                 + " without BSP (M instr.) | ratio |" + (" time ratio |" if timed else ""))
    lines.append("|---|---|---|" + "---:|" * (6 if timed else 4))
    for c in configs:
        m, impl, p = c
        base = results[(BASELINE, "none", p)]
        r = results[c]
        t = times.get(c, {})
        def ratio(mode):
            return f"{r[mode]['total'] / base[mode]['total']:.3f}"
        def tr(key):
            return (f" {t[key]:.2f} |" if key in t else " |") if timed else ""
        lines.append(f"| {m} | {impl} | {p} | {mega(r['full']['total'])} | {ratio('full')} |{tr('ratio_full')} "
                     f"{mega(r['prepass']['total'])} | {ratio('prepass')} |{tr('ratio_without_bsp')}")
    lines.append("")
    cats = [name for name, _ in CATEGORIES] + ["other"]
    shown = "double" if any(c[2] == "double" for c in configs) else configs[0][2]  # the precision broken down
    for mode, title in (("full", "full render"), ("prepass", "without BSP")):
        lines.append(f"### Where the instructions go, {title}")
        lines.append("")
        lines.append(f"{shown.capitalize()}, millions, and the difference to {BASELINE}. Leaf tests are the shared four-at-a-time "
                     "triangle tests (core/lanes.hpp); traversal is the BSP walk with the model's inlined crossing "
                     "and bounding-sphere tests; shading is Renderer::trace with what it inlined; model and "
                     "generated functions are those the compiler left as calls.")
        lines.append("")
        lines.append("| configuration | " + " | ".join(cats) + " | total |")
        lines.append("|---|" + "---:|" * (len(cats) + 1))
        base = results[(BASELINE, "none", shown)][mode]
        for c in configs:
            if c[2] != shown:
                continue
            r = results[c][mode]
            cells = []
            for cat in cats:
                v, b = r["categories"][cat], base["categories"][cat]
                cells.append(mega(v) if c[0] == BASELINE else f"{mega(v)} ({'+' if v >= b else ''}{mega(v - b)})")
            tot = r["total"]
            cells.append(mega(tot) if c[0] == BASELINE else f"{mega(tot)} (+{mega(tot - base['total'])})")
            lines.append(f"| {exe_name(*c)[3:]} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append("### The model functions that are calls of their own")
    lines.append("")
    lines.append(f"Without BSP, {shown}: instructions per call, calls in brackets. A function missing from a "
                 "column was inlined into its caller there.")
    lines.append("")
    rows = [c for c in configs if c[2] == shown]
    names = sorted({k for c in rows for k in results[c]["prepass"]["functions"]})
    lines.append("| function | " + " | ".join(exe_name(*c)[3:] for c in rows) + " |")
    lines.append("|---|" + "---:|" * len(rows))
    for n in names:
        cells = []
        for c in rows:
            f = results[c]["prepass"]["functions"].get(n)
            cells.append(f"{f['ir'] / f['calls']:.0f} ({f['calls']})" if f else "")
        lines.append(f"| `{n}` | " + " | ".join(cells) + " |")
    lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default="build/bin")
    ap.add_argument("--scene", default="scenes/paper.scene")
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--figure4", default="docs/results/figure4.json",
                    help="figure4's JSON of the same scene and size, for its configurations and time ratios "
                         "('' for none: every configuration, no time ratios)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--configs", help="comma-separated names, as `raytrace --list-configs` prints them; "
                    "the baseline of each precision is always measured")
    ap.add_argument("--markdown")
    ap.add_argument("--json")
    args = ap.parse_args()
    for tool in ("valgrind", "callgrind_annotate"):
        if not shutil.which(tool):
            sys.exit(f"instruction_counts.py: {tool} not found (Debian package valgrind)")
    if not os.path.exists(args.scene):
        sys.exit(f"instruction_counts.py: {args.scene}: no such scene")
    load_registry(args.bin)
    times = load_figure4(args.figure4) or {}
    configs = configurations(times)
    if args.configs:
        wanted = set(args.configs.split(","))
        unknown = wanted - {exe_name(*c)[3:] for c in configs}
        if unknown:
            sys.exit(f"instruction_counts.py: --configs: unknown configuration(s) {', '.join(sorted(unknown))}")
        precisions = {c[2] for c in configs if exe_name(*c)[3:] in wanted}
        configs = [c for c in configs if exe_name(*c)[3:] in wanted or (c[0] == BASELINE and c[2] in precisions)]
    for c in configs:
        if not os.access(os.path.join(args.bin, exe_name(*c)), os.X_OK):
            sys.exit(f"instruction_counts.py: {os.path.join(args.bin, exe_name(*c))} is missing; run ./build.sh first")
    jobs = [(c, mode) for c in configs for mode in ("full", "prepass")]
    results = {c: {} for c in configs}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(measure, os.path.join(args.bin, exe_name(*c)), args.scene, args.size, mode == "prepass"):
                   (c, mode) for c, mode in jobs}
        done = 0
        for fut in concurrent.futures.as_completed(futures):
            c, mode = futures[fut]
            try:
                results[c][mode] = fut.result()
            except RuntimeError as e:
                for f in futures:
                    f.cancel()
                sys.exit(f"instruction_counts.py: {e}")
            done += 1
            print(f"instruction_counts.py: {done}/{len(jobs)} {exe_name(*c)} {mode}", file=sys.stderr)
    if args.json:
        with open(args.json, "w") as f:
            json.dump([{"model": c[0], "impl": c[1], "precision": c[2], **results[c]} for c in configs], f, indent=1)
    text = markdown(results, configs, times, args)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    else:
        print(text)


if __name__ == "__main__":
    main()
