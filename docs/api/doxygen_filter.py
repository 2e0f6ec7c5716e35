#!/usr/bin/env python3
"""Doxygen INPUT_FILTER: reads grangas's plain // comments as documentation, unchanged on disk.

The headers comment in plain `//` (DEVELOPERS.md: a header comment saying what the file offers,
comments saying why). For the API reference a leading comment block becomes the file's
documentation (@file), a full-line `//` comment documents the declaration below it, and a
`//` after a declaration's `;`, `,` or `{` documents that member (`///<`).
"""
import re
import sys

FULL = re.compile(r"^(\s*)//(?![/!])(.*)$")
TRAIL = re.compile(r"^(\s*[^/\s].*?[;,{])(\s+)//(?![/!])(.*)$")
CLOSE = re.compile(r"^\s*}.*//")  # "}  // namespace grangas" documents nothing


def main(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    out, head = [], True
    for line in lines:
        m = FULL.match(line)
        if head and m and not m.group(1):
            out.append(("/// @file\n" if not out else "") + "///" + m.group(2))
            continue
        if head and out:
            out.append("")  # a blank line ends the file comment before #pragma once
        head = False
        if m:
            out.append(f"{m.group(1)}///{m.group(2)}")
        elif not CLOSE.match(line) and (t := TRAIL.match(line)):
            out.append(f"{t.group(1)}{t.group(2)}///<{t.group(3)}")
        else:
            out.append(line)
    sys.stdout.write("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1])
