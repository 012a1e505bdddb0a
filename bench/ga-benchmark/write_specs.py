#!/usr/bin/env python3
"""Writes gaigen specs for ga-benchmark's models, in the suite's basis orders
and metrics (its vector_coords_t index i is basis vector i):

  Euclidean   eD ga (D 2-5): e1 .. eD,        e_i.e_i = 1
  conformal   cD ga (D 2-3): e1 .. eD no ni,  no.ni = -1
  Minkowski   mD ga (D 2-3): e1 .. eD ep em,  ep.ep = 1, em.em = -1
  homogeneous hD ga (D 2-4): e1 .. eD e0,     e0.e0 = 1

Each spec has one type per grade (kvector0 .. kvectorN) and, for every grade
and pair of grades, the functions the suite's operations call through
common/operations.hpp. The inverse kinematics algorithm (conformal D3) has an
algebra of its own, c3ga_ik: c3ga's basis and metric, the types of its inputs
and no functions; its profiles (ik-profiles/) add the functions it calls, on
the tight types the generator works out for their results.

usage: write_specs.py OUT_DIR [--models NAME ...]   (NAME: e3ga, c3ga, ...)
Writes OUT_DIR/gabm_NAME.gaspec (and gabm_c3ga_ik.gaspec with c3ga) and
prints the names written."""
import argparse
import itertools
import pathlib
import sys

MODELS = {  # name: (base dimensions D, extra basis vectors, their metric entries)
    **{f"e{d}ga": (d, [], []) for d in range(2, 6)},
    **{f"c{d}ga": (d, ["no", "ni"], ["no.ni = -1"]) for d in range(2, 4)},
    **{f"m{d}ga": (d, ["ep", "em"], ["ep.ep = 1", "em.em = -1"]) for d in range(2, 4)},
    **{f"h{d}ga": (d, ["e0"], ["e0.e0 = 1"]) for d in range(2, 5)},
}

BINARY = ["add", "sub", "cp", "gp", "hip", "lc", "rc", "op", "rp", "sp"]
UNARY = ["conjugate", "dual", "undual", "involution", "versor_inverse", "normalize",
         "reverse", "norm2", "neg"]


def blades(basis, grade):
    if grade == 0:
        return ["scalar"]
    return ["^".join(c) for c in itertools.combinations(basis, grade)]


def type_blades(basis, grade, pairs):
    """The blades of kvectorGRADE: in the order of the combinations up to
    half the dimension; above, in the order of their duals in grade N - GRADE
    (the basis vectors not paired by the metric with theirs), so that dual
    and undual copy the coordinates in order, up to sign (packed moves)."""
    n = len(basis)
    if 2 * grade <= n:
        return blades(basis, grade)
    out = []
    for combo in itertools.combinations(basis, n - grade):
        image = set(basis) - {pairs.get(v, v) for v in combo}
        out.append("^".join(v for v in basis if v in image))
    return out


def inverse_kinematics():
    """The types the suite's inverse kinematics (common/inverse_kinematics.hpp)
    builds its inputs in, in c3ga; its functions, and the types of their
    results, come from its profiles (ik-profiles/, made by ik-profile.sh)."""
    return ["type point = e1 e2 e3 no ni where no = 1",
            "type direction = e1 e2 e3",
            "type noType = no where no = 1",
            "type niType = ni where ni = 1"]


def spec(name, algorithm=False):
    """The spec of model NAME: its operations', or (algorithm) its inverse kinematics'."""
    d, extra, metric = MODELS[name]
    basis = [f"e{i}" for i in range(1, d + 1)] + extra
    n = len(basis)
    algebra = f"gabm_{name}_ik" if algorithm else f"gabm_{name}"
    out = [f"# ga-benchmark's {name}{' inverse kinematics' if algorithm else ''} (bench/ga-benchmark/write_specs.py)",
           f"algebra {algebra}",
           f"basis {' '.join(basis)}"]
    out += [f"metric e{i}.e{i} = 1" for i in range(1, d + 1)]
    out += [f"metric {m}" for m in metric]
    out.append("float double")
    pairs = {}  # the basis vectors the metric pairs (no.ni): a dual takes the other's place
    for m in metric:
        a, b = m.split(" = ")[0].split(".")
        pairs.update({a: b, b: a})
    if algorithm:  # only the grades its blades are made of (check/Check.cpp's MakeBlade)
        out += [f"type kvector{g} = {' '.join(blades(basis, g))}" for g in range(2)]
        return "\n".join(out + inverse_kinematics()) + "\n"
    out += [f"type kvector{g} = {' '.join(type_blades(basis, g, pairs))}" for g in range(n + 1)]
    for g in range(n + 1):
        out += [f"function {kind} kvector{g}" for kind in UNARY]
    for r, s in itertools.product(range(n + 1), repeat=2):
        out += [f"function {kind} kvector{r} kvector{s}" for kind in BINARY]
    return "\n".join(out) + "\n"


def write(path, text):
    if not path.exists() or path.read_text() != text:  # keep the build's timestamps
        path.write_text(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir", type=pathlib.Path)
    parser.add_argument("--models", nargs="+", choices=sorted(MODELS), default=sorted(MODELS))
    args = parser.parse_args()
    args.out_dir.mkdir(parents=True, exist_ok=True)
    for name in args.models:
        write(args.out_dir / f"gabm_{name}.gaspec", spec(name))
        print(name)
        if name == "c3ga":
            write(args.out_dir / "gabm_c3ga_ik.gaspec", spec(name, algorithm=True))
            print("c3ga_ik")
    return 0


if __name__ == "__main__":
    sys.exit(main())
