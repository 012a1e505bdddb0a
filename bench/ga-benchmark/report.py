#!/usr/bin/env python3
"""Writes docs/results/ga-benchmark.md (and its plot) from a run of
scripts/ga-benchmark.sh: every operation x model x dimension x grades case,
each solution's median time per operation (the suite's real_time, median of
its 30 repetitions of 10000 calls), and Gaigen's time over the fastest
peer's (the peers: every solution that is not gaigen's)."""
import argparse
import collections
import glob
import json
import os
import platform
import re
import statistics
import subprocess
import sys

OURS = ("Gaigen", "GaigenGeneric")
MODELS = {"0x01": "conformal", "0x02": "euclidean", "0x03": "homogeneous", "0x04": "minkowski"}
TIE = 0.05  # within 5%: a tie (the machine is shared; see the spread column)


def parse_name(name):
    """(operation, model, D, case, solution) of a suite benchmark's name."""
    fields = dict(f.split(":", 1) for f in name.split("/")[1:] if ":" in f)
    operation = name.split("/")[0].split("_", 2)[2]
    if "LeftGrade" in fields:
        case = f"{fields['LeftGrade']},{fields['RightGrade'].split('_')[0]}"
    elif "Grade" in fields:
        case = fields["Grade"].split("_")[0]
    else:
        case = "-"
    return operation, MODELS.get(fields["Model"], fields["Model"]), int(fields["D"]), case, fields["Solution"]


def read_results(work):
    medians, spreads, errors = {}, {}, {}
    for path in glob.glob(os.path.join(work, "results", "*.json")):
        with open(path) as f:
            runs = json.load(f)["benchmarks"]
        for b in runs:
            key = parse_name(b["name"].split("/iterations")[0] + "/")[:4], parse_name(b["name"] + "/")[4]
            if b.get("error_occurred"):
                errors[key] = b.get("error_message", "error")
            elif b.get("aggregate_name") == "median":
                medians[key] = b["real_time"] * 1e6  # ms per call -> ns
            elif b.get("aggregate_name") == "stddev":
                spreads[key] = b["real_time"] * 1e6
    return medians, spreads, errors


def compile_times(work):
    """Seconds per translation unit, by solution and operation group."""
    times = collections.defaultdict(list)
    log = os.path.join(work, "suite-build", ".ninja_log")
    if not os.path.exists(log):
        return times
    last = {}
    for line in open(log):
        parts = line.rstrip("\n").split("\t")
        if len(parts) == 5 and parts[3].endswith(".cpp.o"):
            last[parts[3]] = (int(parts[1]) - int(parts[0])) / 1000
    for target, seconds in last.items():
        m = re.match(r"CMakeFiles/GABenchmark_(\w+?)_(\w+?Model)_D(\d)_.*?([A-Za-z]+)\.dir/", target)
        if m:
            times[(m.group(4), m.group(1), m.group(2), m.group(3))].append(seconds)
    return times


CHECK_TOLERANCE = 1e-9  # of the largest value of the case, plus 1


def read_check(path):
    values = {}
    for line in open(path):
        f = line.split()
        values[(f[0], f[1], int(f[2]))] = [float(x) for x in f[3:]]
    return values


def check_against_gatl(work):
    """Per case, the largest difference between Gaigen's and GATL's probes
    (bench/ga-benchmark/check/Check.cpp), relative to 1 + GATL's largest."""
    worst = {}
    for ours in glob.glob(os.path.join(work, "check", "GaigenCheck_*_Gaigen.txt")):
        gatl = ours[: -len("_Gaigen.txt")] + "_GATL.txt"
        if not os.path.exists(gatl):
            continue
        m = re.search(r"GaigenCheck_\w+?_(\w+?)Model_D(\d)", ours)
        a, b = read_check(ours), read_check(gatl)
        for key, x in a.items():
            y = b.get(key)
            case = (key[0], m.group(1).lower(), int(m.group(2)), key[1])
            d = float("inf") if y is None or len(y) != len(x) else \
                max(abs(p - q) for p, q in zip(x, y)) / (1 + max(abs(q) for q in y))
            worst[case] = max(worst.get(case, 0.0), d)
    return worst


def commit(path):
    try:
        return subprocess.run(["git", "-C", path, "log", "-1", "--format=%h %cs"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (subprocess.CalledProcessError, FileNotFoundError):
        return "not found"


def machine():
    model = platform.processor() or "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    compiler = subprocess.run(["c++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    return f"{model}, {os.cpu_count()} cores, {platform.system()} {platform.release()}, {compiler}"


def fmt(x):
    return f"{x:.2f}" if x < 100 else f"{x:.0f}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--work", required=True)
    p.add_argument("--gabm", required=True)
    p.add_argument("--peers", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--subset", help="the benchmark's subset (default: the run's benchmark-subset.txt)")
    p.add_argument("--total", type=int, help="seconds in all (default: the sum of the parts)")
    a = p.parse_args()

    medians, spreads, errors = read_results(a.work)
    solutions = sorted({s for _, s in list(medians) + list(errors)}, key=lambda s: (s not in OURS, s))
    peers = [s for s in solutions if s not in OURS]
    cases = sorted({c for c, _ in list(medians) + list(errors)})
    parts = collections.Counter()
    for line in open(os.path.join(a.work, "times.txt")):
        if line.strip():
            name, seconds = line.split()
            parts[name] += int(seconds)
    total = a.total if a.total is not None else sum(int(v) for v in parts.values())

    def subset_of(part):
        path = os.path.join(a.work, f"{part}-subset.txt")
        lines = [line for line in open(path).read().splitlines() if line.strip()] if os.path.exists(path) else []
        return "; and ".join(lines) or "none"
    benchmark_subset = a.subset or subset_of("benchmark")

    tally = {peer: collections.Counter() for peer in peers + ["fastest peer"]}
    rows, ratios, losses = [], [], []
    for c in cases:
        ours = medians.get((c, "Gaigen"))
        cells = []
        for s in solutions:
            if (c, s) in medians:
                cells.append(fmt(medians[(c, s)]))
            else:
                cells.append(errors.get((c, s), "").replace("OPERATION_", "").lower().replace("_", " ") or "")
        peer_times = {s: medians[(c, s)] for s in peers if (c, s) in medians}
        ratio = ""
        if ours is not None and peer_times:
            fastest = min(peer_times, key=peer_times.get)
            r = ours / peer_times[fastest]
            ratios.append((c, r))
            ratio = f"**{r:.2f}** ({fastest})" if r > 1 + TIE else f"{r:.2f} ({fastest})"
            if r > 1 + TIE:
                losses.append((c, r, fastest))
            for peer, t in list(peer_times.items()) + [("fastest peer", peer_times[fastest])]:
                q = ours / t
                tally[peer]["win" if q < 1 - TIE else "loss" if q > 1 + TIE else "tie"] += 1
        rows.append(f"| {c[0]} | {c[1]} | {c[2]} | {c[3]} | " + " | ".join(cells) + f" | {ratio} |")

    out = []
    out.append("# ga-benchmark: gaigen beside GATL, Versor and Garamon\n")
    out.append(f"Made by `scripts/ga-benchmark.sh` (bench/ga-benchmark/report.py) on "
               f"{subprocess.run(['date', '-u', '+%Y-%m-%d %H:%M UTC'], capture_output=True, text=True).stdout.strip()}, "
               f"{machine()}; the machine is shared with other jobs, so single cases move by 10% and more "
               f"from run to run: read the tally, not one row.\n")
    out.append(f"Subset of the benchmark: {benchmark_subset}; of the check against GATL: {subset_of('check')}. "
               f"Each program ran on one core (taskset), every solution of a case one "
               f"after the other. Times are the suite's `real_time` per call in ns: the median of its 30 "
               f"repetitions of 10000 calls on its seeded inputs (its CPU time is quantized). Ours ÷ fastest "
               f"peer is the Gaigen solution's median over the fastest peer's, **bold** above {1 + TIE:.2f}; "
               f"a tie is within {TIE:.0%}.\n")
    out.append("Commits: " + ", ".join(
        [f"ga-benchmark {commit(a.gabm)}", f"gaigen (this tree) {commit(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))}"]
        + [f"{name} {commit(os.path.join(a.peers, name))}" for name in ("gatl", "versor", "garamon", "tbgal")
           if os.path.isdir(os.path.join(a.peers, name))]) + ".\n")
    out.append("Time of each part, summed over the runs: " + ", ".join(f"{k} {int(v) // 60} min {int(v) % 60} s" for k, v in parts.items())
               + f"; in all {total // 60} min {total % 60} s.\n")
    out.append("## Tally: Gaigen (specialized) against each peer\n")
    out.append("| against | cases | wins | ties | losses |\n|---|---|---|---|---|")
    for peer, t in tally.items():
        out.append(f"| {peer} | {sum(t.values())} | {t['win']} | {t['tie']} | {t['loss']} |")
    out.append("")
    out.append("## Where Gaigen is slower than the fastest peer\n")
    if losses:
        out.append("| operation | model | D | grades | ours ÷ fastest | fastest |\n|---|---|---|---|---|---|")
        for c, r, f in sorted(losses, key=lambda x: -x[1]):
            out.append(f"| {c[0]} | {c[1]} | {c[2]} | {c[3]} | {r:.2f} | {f} |")
    else:
        out.append("Nowhere in this subset.")
    out.append("")
    checked = check_against_gatl(a.work)
    if checked:
        bad = {c: d for c, d in checked.items() if not d <= CHECK_TOLERANCE}
        out.append("## Our results against GATL's on the suite's inputs\n")
        out.append(f"`bench/ga-benchmark/check/Check.cpp`, built for Gaigen and for GATL with each one's adapter, "
                   f"prints the results of the first 20 of the suite's seeded inputs of each case as their scalar "
                   f"products with every basis blade (equal exactly where the results are, in a nondegenerate "
                   f"metric). {len(checked)} cases (operation x model x D x grades, or each result of the inverse "
                   f"kinematics) compared: {len(checked) - len(bad)} agree to {CHECK_TOLERANCE:g} of 1 + the largest "
                   f"value; the largest difference is {max(checked.values()):.1e}.\n")
        if bad:
            out.append("| operation | model | D | grades | largest difference |\n|---|---|---|---|---|")
            for c, d in sorted(bad.items()):
                out.append(f"| {c[0]} | {c[1]} | {c[2]} | {c[3]} | {d:.2e} |")
            out.append("")
    ct = compile_times(a.work)
    if ct:
        out.append("## Compile time per translation unit (s, median and max over the suite's programs)\n")
        out.append("Built with `-j` as given to the script, on the shared machine.\n")
        out.append("| solution | operations | model | D | units | median | max |\n|---|---|---|---|---|---|---|")
        for (s, op, m, d), v in sorted(ct.items()):
            out.append(f"| {s} | {op} | {m} | {d} | {len(v)} | {statistics.median(v):.1f} | {max(v):.1f} |")
        out.append("")
    out.append("## Every case (ns per call)\n")
    out.append(f"![Gaigen over the fastest peer]({os.path.splitext(os.path.basename(a.out))[0]}.png)\n")
    out.append("| operation | model | D | grades | " + " | ".join(solutions) + " | ours ÷ fastest peer |")
    out.append("|---|---|---|---|" + "---|" * (len(solutions) + 1))
    out += rows
    with open(a.out, "w") as f:
        f.write("\n".join(out) + "\n")
    plot(ratios, os.path.splitext(a.out)[0] + ".png", a.work)
    return 0


def plot(ratios, png, work):
    """Gaigen over the fastest peer, one point per case, by operation."""
    if not ratios:
        return
    data = os.path.join(work, "ratios.dat")
    with open(data, "w") as f:  # one label per operation, at its first case
        last = None
        for i, (c, r) in enumerate(sorted(ratios)):
            f.write(f"{i} {r:.4f} \"{c[0] if c[0] != last else ''}\"\n")
            last = c[0]
    script = os.path.join(work, "ratios.gp")
    with open(script, "w") as f:
        f.write(f"""set terminal pngcairo size 1400,600 noenhanced
set output '{png}'
set logscale y 2
set ylabel 'Gaigen / fastest peer (median time)'\nset xlabel 'cases by operation (model, dimension, grades within)'
set xtics rotate by 60 right font ',8'\nset bmargin 9
set grid ytics
set key off
set title 'ga-benchmark: below 1, Gaigen is faster than every peer'
plot '{data}' using 1:2:xtic(3) with points pt 7 ps 0.6, 1 with lines lc rgb 'black'
""")
    subprocess.run(["gnuplot", script], check=True)


if __name__ == "__main__":
    sys.exit(main())
