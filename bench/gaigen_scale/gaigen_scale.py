#!/usr/bin/env python3
"""Generator scale: for n = 3..8, a Euclidean metric and a seeded random dense
rational metric, each with one type per grade and all six products (gp op lc
rc sp hip) on every pair of grades. Times gaigen, measures its peak RSS
(wait4) and output size, and writes a markdown table.

  bench/gaigen_scale/gaigen_scale.py [--gaigen build/bin/gaigen]
      [--dims 3-8] [--markdown docs/results/gaigen-scale.md] [--work DIR]
"""
import argparse
import os
import random
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

PRODUCTS = ["gp", "op", "lc", "rc", "sp", "hip"]


def dense_metric(n, seed):
    """A symmetric matrix of small random rationals, every entry nonzero."""
    rng = random.Random(seed * 100 + n)
    m = [[Fraction(0)] * n for _ in range(n)]
    for i in range(n):
        for j in range(i, n):
            value = Fraction(0)
            while value == 0:
                value = Fraction(rng.randint(-9, 9), rng.randint(1, 4))
            m[i][j] = m[j][i] = value
    return m


def spec_text(name, n, metric):
    basis = [f"e{i + 1}" for i in range(n)]
    lines = [f"algebra {name}", "basis " + " ".join(basis)]
    for i in range(n):
        for j in range(i, n):
            if metric[i][j] != 0:
                lines.append(f"metric {basis[i]}.{basis[j]} = {metric[i][j]}")
    for g in range(n + 1):
        blades = ["^".join(basis[i] for i in range(n) if b >> i & 1) or "scalar"
                  for b in range(1 << n) if bin(b).count("1") == g]
        lines.append(f"type g{g} = " + " ".join(blades))
    for p in PRODUCTS:
        for r in range(n + 1):
            for s in range(n + 1):
                lines.append(f"function {p} g{r} g{s}")
    return "\n".join(lines) + "\n"


def run_gaigen(gaigen, spec, out):
    """(seconds, peak RSS in MB, output bytes) of one gaigen run."""
    start = time.perf_counter()
    proc = subprocess.Popen([gaigen, spec, "--out", out], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    seconds = time.perf_counter() - start
    if status != 0:
        sys.exit(f"gaigen_scale: gaigen failed on {spec}: {proc.stderr.read().decode()}")
    size = sum(os.path.getsize(os.path.join(out, f)) for f in os.listdir(out))
    return seconds, usage.ru_maxrss / 1024, size


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gaigen", default="build/bin/gaigen")
    ap.add_argument("--dims", default="3-8", help="a range such as 3-8")
    ap.add_argument("--seed", type=int, default=9)
    ap.add_argument("--markdown", help="write the table here (else stdout)")
    ap.add_argument("--append", help="a markdown file to add after the table (earlier numbers)")
    ap.add_argument("--work", help="directory for specs and output (default: a temporary one)")
    args = ap.parse_args()
    low, high = (int(x) for x in args.dims.split("-"))
    work = args.work or tempfile.mkdtemp(prefix="gaigen_scale_")
    os.makedirs(work, exist_ok=True)
    rows = []
    for n in range(low, high + 1):
        cells = [str(n)]
        for kind in ("euclidean", "dense"):
            metric = [[Fraction(int(i == j)) for j in range(n)] for i in range(n)] if kind == "euclidean" else dense_metric(n, args.seed)
            name = f"scale_{kind}_{n}"
            spec = os.path.join(work, name + ".gaspec")
            with open(spec, "w") as f:
                f.write(spec_text(name, n, metric))
            out = os.path.join(work, name)
            os.makedirs(out, exist_ok=True)
            seconds, rss, size = run_gaigen(args.gaigen, spec, out)
            cells += [f"{seconds:.2f} s", f"{rss:.0f} MB", f"{size / 1e6:.2f} MB"]
            print(f"n={n} {kind}: {seconds:.2f} s, {rss:.0f} MB, {size / 1e6:.2f} MB", file=sys.stderr)
        rows.append(cells)
    table = ["| n | Euclidean: time | peak RSS | output | dense: time | peak RSS | output |",
             "|---|---|---|---|---|---|---|"] + ["| " + " | ".join(r) + " |" for r in rows]
    text = "\n".join(table) + "\n"
    if args.markdown:
        text = ("# Generator scale\n\n"
                "gaigen on one type per grade and all six products (gp op lc rc sp hip) on every\n"
                "pair of grades, single-threaded; output is the three generated files. Dense: a\n"
                f"seeded random symmetric metric of small rationals, every entry nonzero (seed {args.seed}).\n"
                "Regenerate with `bench/gaigen_scale/gaigen_scale.py --append bench/gaigen_scale/before.md --markdown docs/results/gaigen-scale.md`.\n\n"
                + text)
    if args.append:
        with open(args.append) as f:
            text += f.read()
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
