#!/usr/bin/env python3
"""scripts/instruction_counts.py on the small scene, for two configurations
and the 3dla of their precisions: every count read (the split sums to the
total), the render phase alone counted (no leaf test without the BSP), the
generic implementation counted above 3dla, the report's sections, and the
errors for an unknown configuration, for a JSON that is not figure4's and
for a render that fails.

  instruction_counts_check.py SOURCE_DIR BIN_DIR OUT_DIR
"""
import json
import os
import subprocess
import sys

source, bin_dir, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
script = os.path.join(source, "scripts", "instruction_counts.py")
scene = os.path.join(source, "tests", "raytracer", "data", "small.scene")
md, js = os.path.join(out, "instructions.md"), os.path.join(out, "instructions.json")
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


run = subprocess.run([sys.executable, script, "--bin", bin_dir, "--scene", scene, "--size", "32x24", "--figure4", "",
                      "--configs", "4dga-generic-double,5dga-specialized-float", "--markdown", md, "--json", js],
                     capture_output=True, text=True)
if run.returncode != 0:
    sys.exit(f"instruction_counts.py failed ({run.returncode}):\n{run.stderr}")
rows = {f"{r['model']}-{r['impl']}-{r['precision']}": r for r in json.load(open(js))}
check(sorted(rows) == ["3dla-none-double", "3dla-none-float", "4dga-generic-double", "5dga-specialized-float"],
      f"configurations: {sorted(rows)}")
for name, r in rows.items():
    for mode in ("full", "prepass"):
        m = r[mode]
        check(m["total"] > 0, f"{name} {mode}: no instructions")
        check(sum(m["categories"].values()) == m["total"], f"{name} {mode}: the split does not sum to the total")
        check(m["categories"]["shading"] > 0, f"{name} {mode}: no shading counted")
    check(r["full"]["categories"]["leaf tests"] > 0, f"{name}: the full render has no leaf tests")
    check(r["prepass"]["categories"]["leaf tests"] == 0, f"{name}: leaf tests counted without the BSP")
g, la = rows.get("4dga-generic-double"), rows.get("3dla-none-double")
if g and la:
    check(g["prepass"]["total"] > la["prepass"]["total"], "4dga generic counted at or below 3dla without BSP")
    check(any(k.startswith("reflect(") for k in g["prepass"]["functions"]), "4dga generic: no call of reflect counted")
text = open(md).read()
for section in ("### The render phase", "### Where the instructions go, full render",
                "### Where the instructions go, without BSP", "### The model functions that are calls of their own"):
    check(section in text, f"the report has no '{section}'")
check("time ratio" not in text, "time ratios without figure4's JSON")

bad = subprocess.run([sys.executable, script, "--bin", bin_dir, "--scene", scene, "--figure4", "",
                      "--configs", "6dga-double"], capture_output=True, text=True)
check(bad.returncode != 0 and "unknown configuration(s) 6dga-double" in bad.stderr,
      f"--configs 6dga-double: exit {bad.returncode}, {bad.stderr.strip()}")

# figure4's JSON that is not: located, before any render.
not_figure4 = os.path.join(out, "not_figure4.json")
with open(not_figure4, "w") as f:
    f.write('[{"model": "3dla"}]')
bad = subprocess.run([sys.executable, script, "--bin", bin_dir, "--scene", scene, "--figure4", not_figure4],
                     capture_output=True, text=True)
check(bad.returncode == 1 and f"{not_figure4}: not figure4's JSON (KeyError: 'impl')" in bad.stderr,
      f"--figure4 {not_figure4}: exit {bad.returncode}, {bad.stderr.strip()}")

# A render that fails: its own error, not valgrind's log or a traceback.
bad = subprocess.run([sys.executable, script, "--bin", bin_dir, "--scene", scene, "--figure4", "", "--size", "0x0",
                      "--configs", "3dla-double", "--jobs", "1"], capture_output=True, text=True)
check(bad.returncode == 1 and "rt-3dla-double failed (exit 2)" in bad.stderr and "zero-size image" in bad.stderr
      and "Traceback" not in bad.stderr and "==" not in bad.stderr,
      f"--size 0x0: exit {bad.returncode}, {bad.stderr.strip()}")

if failures:
    sys.exit("\n".join(failures))
print("instruction counts: ok")
