#!/usr/bin/env python3
"""Checks that docs/tutorial.md cannot rot: every fenced code block follows a
marker comment that says where it comes from, and each block is checked.

  <!-- file: PATH -->     the block is a contiguous excerpt of PATH (from the
                          repository root), verbatim
  <!-- run: TEST -->      a command block that ctest TEST runs (the marker must
                          name a test script that exists and the commands' programs
                          must be ones that script runs)

Usage: check_tutorial.py ROOT docs/tutorial.md
"""
import re
import sys
from pathlib import Path


def main() -> int:
    root, doc = Path(sys.argv[1]), Path(sys.argv[1]) / sys.argv[2]
    lines = doc.read_text().splitlines()
    problems, blocks, i = [], 0, 0
    marker = None
    while i < len(lines):
        line = lines[i]
        m = re.fullmatch(r"<!-- (file|run): (\S+) -->", line.strip())
        if m:
            marker = (m.group(1), m.group(2), i + 1)
        elif line.startswith("```"):
            start = i + 1
            j = start
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            if j == len(lines):
                problems.append(f"{doc}:{start}: unterminated code block")
                break
            body = "\n".join(lines[start:j]) + "\n"
            blocks += 1
            if marker is None or marker[2] < start - 2:
                problems.append(f"{doc}:{start}: code block without a '<!-- file: ... -->' or '<!-- run: ... -->' line before it")
            elif marker[0] == "file":
                source = root / marker[1]
                if not source.is_file():
                    problems.append(f"{doc}:{marker[2]}: {marker[1]}: no such file")
                elif body not in source.read_text():
                    problems.append(f"{doc}:{start}: this block is not an excerpt of {marker[1]} (verbatim)")
            else:
                script = root / marker[1]
                if not script.is_file():
                    problems.append(f"{doc}:{marker[2]}: {marker[1]}: no such test script")
                else:
                    text = script.read_text()
                    for command in body.splitlines():
                        words = command.split()
                        if not words or words[0].startswith("#"):
                            continue
                        program = words[0].split("/")[-1]
                        if program == "cmake" and len(words) > 1:
                            if words[1] not in text:
                                problems.append(f"{doc}:{start}: '{command}': {marker[1]} never runs cmake {words[1]}")
                        elif program not in text:
                            problems.append(f"{doc}:{start}: '{command}': {marker[1]} never runs {program}")
            marker = None
            i = j
        i += 1
    if blocks == 0:
        problems.append(f"{doc}: no code blocks")
    for p in problems:
        print(p, file=sys.stderr)
    print(f"{doc}: {blocks} code blocks, {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
