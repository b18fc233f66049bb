#!/usr/bin/python3
"""Lists the C++ functions longer than a limit (default 80 lines) under the given folders.

Usage: scripts/function_lengths.py [--max N] DIR...   (exit 1 when any is longer)

A function is a definition whose body opens with `{` at the end of a line and closes with `}`
at the same indentation (the formatted tree's layout: .clang-format); lambdas and classes are
skipped, since they close with `};` or `})`.
"""
import argparse
import pathlib
import re
import sys

SIGNATURE = re.compile(r"^(\s*)[A-Za-z_][\w:<>,\s\*&~]*\([^;]*\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>]+)?\s*\{\s*$")


def functions(path):
    lines = path.read_text().split("\n")
    i = 0
    while i < len(lines):
        m = SIGNATURE.match(lines[i])
        control = re.match(r"^\s*(if|for|while|switch|else|do|catch|try)\b", lines[i])
        if m and not control:
            indent = m.group(1)
            for j in range(i + 1, len(lines)):
                if lines[j] == indent + "}":
                    name = lines[i].strip()
                    yield name[:90], i + 1, j - i + 1
                    break
        i += 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--max", type=int, default=80)
    ap.add_argument("dirs", nargs="+")
    a = ap.parse_args()
    long = []
    for d in a.dirs:
        for p in sorted(pathlib.Path(d).rglob("*.cpp")):
            for name, line, n in functions(p):
                if n > a.max:
                    long.append((n, f"{p}:{line}", name))
    for n, where, name in sorted(long, reverse=True):
        print(f"{n:5d} {where} {name}")
    print(f"{len(long)} functions over {a.max} lines")
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
