#!/usr/bin/env python3
"""The documentation as a product (ctest docs.links): fails, naming file and line, when

* a Markdown link [text](target) or a backticked repository path (`docs/config.md`,
  `tests/install/install_test.sh`) names a file that does not exist;
* a page under docs/ cannot be reached from docs/index.md by following links;
* a page, or a comment in the code, narrates the project's history instead of describing the
  product: a work session or a tracker issue named by its number, or "#" and a number (no reader
  can look those up; history goes to CHANGELOG.md and commit messages).

Usage: check_docs.py SOURCE_DIR
"""
import os
import re
import sys

SKIP_DIRS = {".git", "__pycache__", "node_modules", ".ipynb_checkpoints"}
TOP = ("docs", "src", "tests", "python", "bench", "scripts", "examples", "validation", "fuzz",
       "cmake", ".ci")
EXT = r"(?:md|cpp|hpp|py|sh|toml|cmake|ipynb|txt|csv|json|cff|in|supp)"
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
LOCAL = re.compile(r"`([\w.-]+\.md)`")  # a page beside this one, named bare
PATH = re.compile(r"`((?:%s)/[\w./+-]*\.%s)`" % ("|".join(re.escape(t) for t in TOP), EXT))
# History in a page: rounds of work and tracker numbers mean nothing to a reader.
DIARY_MD = re.compile(r"\b(?:[Ss]essions? \d|[Tt]his session\b|[Ii]ssues? #?\d|(?<!-)\b[Rr]ounds? \d)"
                      r"|(?<![\w&/])#\d+\b")
# The same in code comments (a colour such as #222 in CSS is not a comment about history).
DIARY_CODE = re.compile(r"\b(?:[Ss]essions? \d|[Tt]his session\b|[Ii]ssues? #?\d|(?<!-)\b[Rr]ounds? \d)")
CODE_EXT = (".cpp", ".hpp", ".h", ".c", ".py", ".sh", ".cmake", ".toml", ".txt", ".in")


def walk(root):
    for d, dirs, files in os.walk(root):
        dirs[:] = [x for x in dirs if x not in SKIP_DIRS and not x.startswith("build")]
        for f in files:
            yield os.path.relpath(os.path.join(d, f), root)


def strip_code_blocks(text):
    """Lines inside ``` fences are examples, not links; they keep their line numbers."""
    out, fence = [], False
    for line in text.split("\n"):
        if line.lstrip().startswith("```"):
            fence = not fence
            out.append("")
        else:
            out.append("" if fence else line)
    return out


def targets(root, page, lines, errors):
    """The files a page links to; a missing one is an error."""
    here = os.path.dirname(page)
    found = set()
    for n, line in enumerate(lines, 1):
        for m in LINK.finditer(line):
            t = m.group(1).split("#")[0]
            if not t or re.match(r"^[a-z]+:", t):  # an anchor, http:, mailto:
                continue
            p = os.path.normpath(os.path.join(here, t))
            if not os.path.exists(os.path.join(root, p)):
                errors.append(f"{page}:{n}: link to {t}: no such file")
            found.add(p)
        for m in PATH.finditer(line):
            t = m.group(1)
            cands = [os.path.normpath(t), os.path.normpath(os.path.join(here, t))]
            hit = [c for c in cands if os.path.exists(os.path.join(root, c))]
            if not hit:
                errors.append(f"{page}:{n}: `{t}`: no such file")
            found.update(hit)
        for m in LOCAL.finditer(line):
            p = os.path.normpath(os.path.join(here, m.group(1)))
            if os.path.exists(os.path.join(root, p)):
                found.add(p)
    return found


def main(root):
    files = sorted(walk(root))
    pages = [f for f in files if f.endswith(".md")]
    errors, links = [], {}
    for page in pages:
        with open(os.path.join(root, page), encoding="utf-8") as f:
            lines = strip_code_blocks(f.read())
        links[page] = targets(root, page, lines, errors)
        for n, line in enumerate(lines, 1):
            if m := DIARY_MD.search(line):
                errors.append(f"{page}:{n}: history in a page ({m.group(0)!r}): describe the "
                              "product as it is; history goes to CHANGELOG.md")
    for f in files:
        if not f.endswith(CODE_EXT):
            continue
        # Python: comments and docstrings alike; elsewhere what follows the comment marker.
        comment = "" if f.endswith(".py") else "#" if f.endswith(CODE_EXT[5:]) else "//"
        with open(os.path.join(root, f), encoding="utf-8", errors="replace") as fh:
            for n, line in enumerate(fh, 1):
                i = line.find(comment)
                if i >= 0 and (m := DIARY_CODE.search(line[i:])):
                    errors.append(f"{f}:{n}: history in a comment ({m.group(0)!r})")
    # Every page under docs/ is reachable from the index.
    seen, todo = set(), ["docs/index.md"]
    while todo:
        p = todo.pop()
        if p in seen or p not in links:
            continue
        seen.add(p)
        todo.extend(links[p])
    for page in pages:
        if page.startswith("docs/") and page not in seen:
            errors.append(f"{page}: not reachable from docs/index.md")
    if "docs/index.md" not in links or len(seen) < 2:
        errors.append("docs/index.md not found or links no page: nothing was checked")
    for e in errors:
        print(e)
    print(f"check_docs: {len(pages)} pages, {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
