#!/usr/bin/env python3
"""Lists the functions longer than a limit (80 lines by default) in C++ sources, from Universal Ctags'
start and end lines. Exits 1 when any is found.

    scripts/function-lengths.py src rhi          # every function over 80 lines
    scripts/function-lengths.py --limit 60 src   # a stricter limit
"""
import argparse
import subprocess
import sys


def functions(paths):
    out = subprocess.run(
        ["ctags", "-R", "-x", "--languages=C++", "--kinds-C++=f", "--fields=+ne",
         "--_xformat=%n\t%e\t%F\t%{scope}\t%N", *paths],
        check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        start, end, path, scope, name = line.split("\t")
        if start.isdigit() and end.isdigit():
            qualified = f"{scope}::{name}" if scope and scope != "-" else name
            yield path, int(start), int(end) - int(start) + 1, qualified


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--limit", type=int, default=80)
    parser.add_argument("paths", nargs="+")
    args = parser.parse_args()
    long = sorted((f for f in functions(args.paths) if f[2] > args.limit), key=lambda f: -f[2])
    for path, start, length, name in long:
        print(f"{path}:{start}: {name}: {length} lines")
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
