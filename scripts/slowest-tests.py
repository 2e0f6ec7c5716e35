#!/usr/bin/env python3
"""The slowest tests of a CI run, so that a test that grows slow is seen (scripts/test.sh).

    python3 scripts/slowest-tests.py [--top N] JUNIT.xml [JUNIT.xml ...]

Reads the JUnit files that `ctest --output-junit` wrote and prints the N slowest test cases
(default 20), slowest first, one line each: wall seconds, the test's name, its file's label
(the file's name without its folder, so that the sanitized run's tests are told apart), and
the total over all files. Informative only: exits 0 unless a file cannot be read.
Only the standard library: any python3 runs it.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET


def cases(path):
    """(seconds, name) of every <testcase> in one JUnit file."""
    root = ET.parse(path).getroot()
    out = []
    for case in root.iter("testcase"):
        try:
            seconds = float(case.get("time", "0"))
        except ValueError:
            seconds = 0.0
        out.append((seconds, case.get("name", "?")))
    return out


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--top", type=int, default=20, help="how many to print (default 20)")
    parser.add_argument("junit", nargs="+", help="ctest --output-junit files")
    args = parser.parse_args(argv)
    rows = []
    for path in args.junit:
        try:
            label = os.path.basename(os.path.dirname(os.path.abspath(path)))
            rows += [(s, n, label) for s, n in cases(path)]
        except (OSError, ET.ParseError) as e:
            sys.exit(f"slowest-tests: {path}: {e}")
    rows.sort(key=lambda r: (-r[0], r[1]))
    total = sum(r[0] for r in rows)
    print(f"slowest {min(args.top, len(rows))} of {len(rows)} tests ({total:.1f} s in all):")
    for seconds, name, label in rows[: args.top]:
        print(f"{seconds:8.2f} s  {name}  [{label}]")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
