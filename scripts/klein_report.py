#!/usr/bin/env python3
"""docs/results/klein.md from scripts/klein.sh's results: per operation and
build variant, each side's median real time over the repetitions (and its
spread, max - min over the median), our time over klein's, and each side's
instructions per call counted by callgrind (inclusive: libm's sin, cos,
atan2 and sqrt too).

  scripts/klein_report.py --results DIR --calls N --klein-dir DIR --variants V...
"""
import argparse
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys

OPERATIONS = [  # bench_klein's names, in its order, and what they are
    ("motor_compose", "motor * motor"),
    ("rotor_compose", "rotor * rotor"),
    ("motor_point", "motor applied to a point"),
    ("motor_plane", "motor applied to a plane"),
    ("motor_line", "motor applied to a line"),
    ("exp_line", "exp(line)"),
    ("log_motor", "log(motor)"),
    ("sqrt_motor", "sqrt(motor)"),
    ("join_points", "join of two points"),
    ("meet_planes", "meet of three planes"),
    ("project_point", "a point's projection on a plane"),
]
VARIANTS = {
    "bench_klein": "the tree's flags, -msse3 (SLP vectorizer off where GCC 12.2's defect is)",
    "bench_klein_slp": "-msse3 -ftree-slp-vectorize",
    "bench_klein_sse41": "-msse4.1 -DKLEIN_SSE_4_1 -ftree-slp-vectorize (klein's klein_sse42 target)",
    "bench_klein_avx2": "-march=x86-64-v3 -DKLEIN_SSE_4_1 -ftree-slp-vectorize (AVX2, FMA: three-operand encodings)",
}


def times(path):
    """{(operation, side): [real_time ns, ...]} of the repetitions."""
    runs = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        op, side = b["run_name"].split("/")[:2]
        assert b["time_unit"] == "ns", b
        runs.setdefault((op, side), []).append(b["real_time"])
    return runs


def instructions(path, calls):
    """{(operation, side): instructions per call} from callgrind_annotate --inclusive=yes."""
    pattern = re.compile(r"^\s*([\d,]+) .*run_(ours|klein)<\(anonymous namespace\)::(\w+),")
    out = {}
    for line in open(path):
        m = pattern.match(line)
        if m:
            side = "gaigen" if m.group(2) == "ours" else "klein"
            out[(m.group(3), side)] = int(m.group(1).replace(",", "")) / calls
    return out


def disassembly(binary):
    """{side: (instructions, packed float instructions, float-double conversions)} in the
    timed functions' machine code (objdump), summed over the operations."""
    text = command("objdump", "-d", "--no-show-raw-insn", "-C", binary)
    header = re.compile(r"^[0-9a-f]+ <.*run_(ours|klein)<\(anonymous namespace\)::\w+,.*>:$")
    counts = {"gaigen": [0, 0, 0], "klein": [0, 0, 0]}
    side = None
    for line in text.splitlines():
        m = header.match(line)
        if m:
            side = "gaigen" if m.group(1) == "ours" else "klein"
            continue
        if not line.strip() or line.endswith(">:"):
            side = None
            continue
        parts = line.split("\t")
        if side and len(parts) >= 2:
            mnemonic = parts[1].split()[0] if parts[1].split() else ""
            counts[side][0] += 1
            counts[side][1] += mnemonic.endswith("ps") and not mnemonic.startswith(("mov", "xor", "and", "or"))
            counts[side][2] += mnemonic.lstrip("v") in ("cvtss2sd", "cvtsd2ss")
    return counts


def losses(table, variants):
    """Where ours is not within 1.2 times klein's, by instructions and by time, and why."""
    print("## Where gaigen is not within 1.2 times klein\n")
    for v in variants:
        runs, counts = table[v]
        slow = []
        for op, what in OPERATIONS:
            i = counts[(op, "gaigen")] / counts[(op, "klein")]
            t = statistics.median(runs[(op, "gaigen")]) / statistics.median(runs[(op, "klein")])
            if i > 1.2 or t > 1.2:
                slow.append(f"{what} ({i:.2f} instructions, {t:.2f} time)")
        print(f"- {v}: " + ("; ".join(slow) if slow else "none"))
    print("""
Why, from the counts and the machine code below:

- The products and sandwiches (compositions, a motor applied to a point, a
  plane, a line; the join, the meet, the projection): with `lanes 4` in
  bench/klein/pga_klein.gaspec, gaigen emits them in four-lane vector code
  (gaigen/src/emit_lanes.cpp, docs/generator.md's "Lane code"), as klein is
  written by hand: each group of four result coordinates a sum of columns,
  one term per coordinate, the operands' coordinates shuffled into place,
  the signs as an `xor` mask. The compositions and the join come out near
  klein's instructions. The sandwiches stay above: gaigen computes
  `V X ~V` in two stages (`V X`, then times `~V`) from the expanded
  polynomials, and the shuffles that line the intermediate's coordinates up
  with `~V`'s are two-vector patterns that GCC builds from two or three
  shuffles and register copies at SSE (motor on point: about 40 shuffles
  and 37 `movaps` for 13 packed multiplications), where klein's sandwiches
  are formulas arranged by hand around few shuffles. The x86-64-v3 build
  (AVX's three-operand forms, FMA) drops the copies and fuses the
  multiply-adds on both sides. exp, log and sqrt stay scalar: their fields
  are one or two terms times runtime coefficients, which the model finds
  cheaper without lanes.
- sqrt(motor): klein's is `normalize(1 + m)`, right for a unit motor only,
  with `rcpps`/`rsqrtps` and one Newton step; ours is the square root of a
  motor of any norm (rho = sqrt|<M ~M>_0| first), without cancellation near
  M = -rho, with the rotation by pi's plane, in exact `sqrtss` and `divss`.
- log(motor) and exp(line): about klein's instructions (both call libm's
  atan2, or sin and cos); a time ratio above 1.2 there is the latency of
  an exact `sqrtss` and `divss` against klein's approximations.
- The SLP vectorizer, off in the tree on GCC 12.2 (`bench_klein` against
  `bench_klein_slp`, our instructions per call below): it packs some of our
  short products and lengthens others. The defect it is off for (a
  double's rounding to float dropped) cannot touch this code: the timed
  functions convert no double to float (the conversions column below), and
  the lane code is explicit vector code, which the SLP vectorizer does not
  rewrite.
""")
    if "bench_klein" in table and "bench_klein_slp" in table:
        off, on = table["bench_klein"][1], table["bench_klein_slp"][1]
        print("SLP off -> on, our instructions per call: " + "; ".join(
            f"{op} {off[(op, 'gaigen')]:.0f} -> {on[(op, 'gaigen')]:.0f}" for op, _ in OPERATIONS) + "\n")


def command(*args):
    try:
        return subprocess.run(args, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def machine():
    model = "unknown"
    if os.path.exists("/proc/cpuinfo"):
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    return f"{model}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results", required=True)
    p.add_argument("--calls", type=int, required=True)
    p.add_argument("--klein-dir", required=True)
    p.add_argument("--variants", nargs="+", required=True)
    p.add_argument("--bin", required=True, help="the directory of the bench_klein executables")
    a = p.parse_args()
    klein_commit = command("git", "-C", a.klein_dir, "log", "-1", "--format=%H (%cs)")
    our_commit = command("git", "log", "-1", "--format=%H (%cs)")
    print("# gaigen's PGA against klein\n")
    print("Made by `scripts/klein.sh KLEIN_DIR` (bench/klein/bench_klein.cpp): our 3D PGA, "
          "bench/klein/pga_klein.gaspec generated by gaigen in float (specialized; bench/klein/ours.hpp), "
          "against [klein](https://github.com/jeremyong/klein) (hand-written SSE), in one process on the same "
          "1024 seeded inputs. Before any timing, every result of ours is checked against klein's on every input "
          "(to 1e-4 of the largest coordinate; the program stops, naming the operation, on a mismatch); "
          "each variant's largest difference is listed at the end.\n")
    print(f"- date: {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC")
    print(f"- machine: {machine()} (shared: the times are noisy, the instruction counts are not)")
    print(f"- compiler: {command('c++', '--version').splitlines()[0]}, Release (-O3)")
    print(f"- klein: {klein_commit}")
    print(f"- gaigen (this tree): {our_commit}")
    print("- time: Google Benchmark real time per call, the median of the repetitions (both sides interleaved "
          "at random, on one core), and the spread (max - min) / median; ratio = ours / klein's median")
    print(f"- instructions: callgrind, inclusive instructions of the called function per call ({a.calls} calls; "
          "libm's sin, cos, atan2 included), through the same kind of opaque function on both sides "
          "(arguments by reference, result stored by reference)\n")
    table = {}
    for v in a.variants:
        runs = times(os.path.join(a.results, v + ".json"))
        counts = instructions(os.path.join(a.results, v + ".annotate"), a.calls)
        table[v] = (runs, counts)
        print(f"## {v}: {VARIANTS.get(v, v)}\n")
        print("| operation | gaigen ns | klein ns | ratio | gaigen instr. | klein instr. | instr. ratio |")
        print("|---|---:|---:|---:|---:|---:|---:|")
        for op, what in OPERATIONS:
            row = [f"{what} (`{op}`)"]
            med = {}
            for side in ("gaigen", "klein"):
                r = runs.get((op, side))
                if not r:
                    sys.exit(f"klein_report.py: no times of {op}/{side} in {v}.json")
                med[side] = statistics.median(r)
                row.append(f"{med[side]:.1f} ±{(max(r) - min(r)) / med[side] * 100:.0f}%")
            row.append(f"{med['gaigen'] / med['klein']:.2f}")
            c = {side: counts.get((op, side)) for side in ("gaigen", "klein")}
            if None in c.values():
                sys.exit(f"klein_report.py: no instruction count of {op} in {v}.annotate")
            row += [f"{c['gaigen']:.0f}", f"{c['klein']:.0f}", f"{c['gaigen'] / c['klein']:.2f}"]
            print("| " + " | ".join(row) + " |")
        print()
    losses(table, a.variants)
    print("## The machine code of the timed functions (objdump, all operations together)\n")
    print("Packed: arithmetic and shuffles on 4 floats at once (`mulps`, `addps`, `shufps`, ...). "
          "Conversions: `cvtss2sd`, `cvtsd2ss`, the double-float round trips that GCC 12.2's SLP defect "
          "(tests/compiler/float_round_trip.cpp) can get wrong; none means the defect cannot touch this code.\n")
    print("| variant | gaigen instructions | packed | conversions | klein instructions | packed | conversions |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for v in a.variants:
        d = disassembly(os.path.join(a.bin, v))
        print(f"| {v} | " + " | ".join(str(x) for side in ("gaigen", "klein") for x in d[side]) + " |")
    print()
    print("## The checks (largest difference of ours from klein's, relative to the largest coordinate)\n")
    for v in a.variants:
        print(f"{v}:\n")
        print("```")
        for line in open(os.path.join(a.results, v + ".check")):
            if line.startswith("bench_klein: ") or line.startswith("Load Average"):
                print(line.rstrip().replace("bench_klein: ", ""))
        print("```\n")


if __name__ == "__main__":
    main()
