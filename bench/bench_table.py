#!/usr/bin/env python3
"""Turns Google Benchmark JSON from bench_models into a markdown table: one row
per operation, one column per configuration, ns per operation (the median when
the run had repetitions).

    build/bin/bench_models --benchmark_format=json --benchmark_repetitions=5 > ops.json
    bench/bench_table.py ops.json > ops.md
"""
import json
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: bench_table.py BENCHMARK.json")
    try:
        with open(sys.argv[1]) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"bench_table.py: {sys.argv[1]}: {e}")
    times = {}   # (op, config) -> ns
    ops, configs = [], []
    for b in data.get("benchmarks", []):
        aggregate = b.get("aggregate_name")
        if aggregate not in (None, "median"):
            continue
        name = b.get("run_name", b["name"])
        if "/" not in name:
            continue
        op, config = name.split("/", 1)
        if (op, config) in times and aggregate is None:
            continue   # repetitions without aggregates: keep the first
        scale = {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        times[(op, config)] = b["cpu_time"] * scale
        if op not in ops:
            ops.append(op)
        if config not in configs:
            configs.append(config)
    if not times:
        sys.exit(f"bench_table.py: {sys.argv[1]}: no benchmarks of the form op/configuration")
    short = [c.removeprefix("rt-") for c in configs]
    print("| operation | " + " | ".join(short) + " |")
    print("|---|" + "---|" * len(configs))
    for op in ops:
        cells = [f"{times[(op, c)]:.1f}" if (op, c) in times else "" for c in configs]
        print(f"| {op} | " + " | ".join(cells) + " |")
    print("\nns per operation (CPU time), lower is better.")


if __name__ == "__main__":
    main()
