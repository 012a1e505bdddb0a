#!/usr/bin/env python3
"""scripts/instruction_counts.py on the small scene, for two configurations of
the registry (a generic double and a specialized float, of the first and last
models on a generated algebra) and the baseline of their precisions: every
count read (the split sums to the total), the render phase alone counted (no
leaf test without the BSP), the generic implementation counted above the
baseline, with model functions as calls of their own, the report's sections, and the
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


registry = json.loads(subprocess.run([os.path.join(bin_dir, "raytrace"), "--list-configs", "--json"], check=True,
                                     capture_output=True, text=True).stdout)
baseline = next(c["model"] for c in registry if c["baseline"])
ga = [c["model"] for c in registry if c["impl"] != "none"]
generic, specialized = f"{ga[0]}-generic-double", f"{ga[-1]}-specialized-float"
run = subprocess.run([sys.executable, script, "--bin", bin_dir, "--scene", scene, "--size", "32x24", "--figure4", "",
                      "--configs", f"{generic},{specialized}", "--markdown", md, "--json", js],
                     capture_output=True, text=True)
if run.returncode != 0:
    sys.exit(f"instruction_counts.py failed ({run.returncode}):\n{run.stderr}")
rows = {f"{r['model']}-{r['impl']}-{r['precision']}".replace("-none", ""): r for r in json.load(open(js))}
check(sorted(rows) == sorted([f"{baseline}-double", f"{baseline}-float", generic, specialized]),
      f"configurations: {sorted(rows)}")
for name, r in rows.items():
    for mode in ("full", "prepass"):
        m = r[mode]
        check(m["total"] > 0, f"{name} {mode}: no instructions")
        check(sum(m["categories"].values()) == m["total"], f"{name} {mode}: the split does not sum to the total")
        check(m["categories"]["shading"] > 0, f"{name} {mode}: no shading counted")
    check(r["full"]["categories"]["leaf tests"] > 0, f"{name}: the full render has no leaf tests")
    check(r["prepass"]["categories"]["leaf tests"] == 0, f"{name}: leaf tests counted without the BSP")
g, la = rows.get(generic), rows.get(f"{baseline}-double")
if g and la:
    check(g["prepass"]["total"] > la["prepass"]["total"], f"{generic} counted at or below {baseline} without BSP")
    check(len(g["prepass"]["functions"]) > 0, f"{generic}: no model function counted as a call of its own")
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
