#!/usr/bin/env python3
"""The registry is the one list of models: for every model but the baseline
(which every ratio and image difference is taken against), count the code
files outside the model's own that name it, by its name (NAME), its header's
stem (STEM) or its class (CLASS). A model's own files are its header, its
specs (algebras/ALGEBRA.gaspec, algebras/thin/ALGEBRA.gaspec) and its test
folder (tests/models/STEM/); docs (docs/, *.md) are aside. At most two may
name it: the registry, and one test that needs that model by name.

  model_mentions.py SOURCE_DIR    (the models from cmake -P cmake/list_registry.cmake)
"""
import os
import re
import subprocess
import sys

REGISTRY = "raytracer/models/registry.cmake"
ALLOWED = 2
# Not code: documentation, and the figures and data that the results scripts write.
TEXT = re.compile(r"(^docs/|\.md$|\.png$|\.json$|(?<!CMakeLists)\.txt$|\.rays$)")


def tracked_files(source):
    try:
        out = subprocess.run(["git", "-C", source, "ls-files"], check=True, capture_output=True, text=True).stdout
        return out.splitlines()
    except (OSError, subprocess.CalledProcessError):
        sys.exit(f"model_mentions.py: {source}: not a git work tree (git ls-files failed)")


def main():
    source = sys.argv[1]
    listed = subprocess.run(["cmake", "-P", os.path.join(source, "cmake", "list_registry.cmake")], check=True,
                            capture_output=True, text=True).stdout
    models = [line.split() for line in listed.splitlines()]
    if not models:
        sys.exit("model_mentions.py: the registry lists no model")
    files = [f for f in tracked_files(source) if not TEXT.search(f) and os.path.isfile(os.path.join(source, f))]
    texts = {}
    for f in files:
        try:
            texts[f] = open(os.path.join(source, f), encoding="utf-8").read()
        except UnicodeDecodeError:
            pass  # binary data
    failures = []
    for name, algebra, baseline, stem, cls in models:
        own = {f"raytracer/models/{stem}.hpp"}
        if algebra != "-":
            own |= {f"algebras/{algebra}.gaspec", f"algebras/thin/{algebra}.gaspec"}
        pattern = re.compile(r"(?<![A-Za-z0-9_])(" + "|".join(map(re.escape, (name, stem, cls))) + r")(?![0-9])")
        naming = sorted(f for f, text in texts.items()
                        if f not in own and not f.startswith(f"tests/models/{stem}/") and pattern.search(text))
        print(f"{name}: {len(naming)} file(s) outside its own name it: {', '.join(naming) or 'none'}")
        if REGISTRY not in naming:
            failures.append(f"{name}: {REGISTRY} does not name it")
        if baseline != "1" and len(naming) > ALLOWED:
            failures.append(f"{name}: named by {len(naming)} files outside its own, at most {ALLOWED} allowed "
                            f"(the registry and one test): {', '.join(f for f in naming if f != REGISTRY)}")
    for f in failures:
        print("FAILED: " + f)
    sys.exit(1 if failures else 0)


main()
