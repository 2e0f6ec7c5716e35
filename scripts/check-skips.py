#!/usr/bin/env python3
"""The skip-is-failure policy of CI (scripts/test.sh, DEVELOPERS.md).

    python3 scripts/check-skips.py ALLOWLIST JUNIT.xml [JUNIT.xml ...]

Reads the JUnit files that `ctest --output-junit` wrote and fails (exit 1) when a test was
skipped or disabled and its name is not in ALLOWLIST (.ci/allowed-skips: one test name per
line, then its reason; '#' starts a comment). A skip is allowed only for a reason outside the
project's control (root ignoring permissions, say): a test that skips for want of a package the
setup could install is a failure. Also fails on a file with no test in it (ctest ran nothing).
The last line printed is the plain count 'ci: N passed, N failed, N skipped'.
Only the standard library: any python3 runs it.
"""
import sys
import xml.etree.ElementTree as ET


def read_allowlist(path):
    allowed = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            name, _, reason = line.partition(" ")
            if not reason.strip():
                sys.exit(f"check-skips: {path}:{number}: '{name}' has no reason")
            allowed[name] = reason.strip()
    return allowed


def outcome(case):
    """'skipped', 'failed' or 'passed' for one <testcase> of ctest's JUnit output."""
    status = case.get("status", "")
    if case.find("failure") is not None or case.find("error") is not None or status == "fail":
        return "failed"
    if case.find("skipped") is not None or status in ("notrun", "disabled"):
        return "skipped"
    return "passed"


def last_line_of_output(case):
    out = (case.findtext("system-out") or "").strip().splitlines()
    return out[-1][:120] if out else ""


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    allowed = read_allowlist(argv[1])
    counts = {"passed": 0, "failed": 0, "skipped": 0}
    bad = []
    for junit in argv[2:]:
        try:
            cases = ET.parse(junit).getroot().iter("testcase")
        except (OSError, ET.ParseError) as e:
            print(f"check-skips: cannot read {junit}: {e}")
            return 1
        n = 0
        for case in cases:
            n += 1
            result = outcome(case)
            counts[result] += 1
            name = case.get("name", "")
            if result != "skipped":
                continue
            if name in allowed:
                print(f"check-skips: {name} skipped (allowed: {allowed[name]})")
            else:
                bad.append((name, last_line_of_output(case)))
        if n == 0:
            print(f"check-skips: {junit} holds no test")
            return 1
    for name, why in bad:
        print(f"check-skips: {name} SKIPPED and not in {argv[1]}: {why}")
    if bad:
        print(f"check-skips: {len(bad)} test(s) skipped without an allowed reason: a skip in CI "
              "is a failure (install what they need in scripts/install-deps.sh)")
    print(f"ci: {counts['passed']} passed, {counts['failed']} failed, {counts['skipped']} skipped")
    return 1 if bad or counts["failed"] else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
