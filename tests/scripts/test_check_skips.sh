#!/usr/bin/env bash
# The skip-is-failure policy of CI: scripts/check-skips.py passes a ctest run whose skips are
# all in the allow-list and fails one with an unlisted skip (SKIP_RETURN_CODE, a GoogleTest
# "[  SKIPPED ]" line, a DISABLED test), a failure, an empty run, or an allow-list entry without
# a reason. The JUnit files come from a real ctest run, so a change of ctest's format shows here.
# And scripts/slowest-tests.py (beside check-skips.py) names a test that sleeps 1 s first.
#   test_check_skips.sh PYTHON CHECK_SKIPS_PY CMAKE CTEST
set -euo pipefail
PY="$1" CHECK="$2" CMAKE="$3" CTEST="$4"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fails=0
expect() {  # expect EXIT_CODE DESCRIPTION ALLOWLIST JUNIT...
  local want="$1" what="$2"; shift 2
  local got=0
  "$PY" "$CHECK" "$@" >"$work/out.txt" 2>&1 || got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; sed 's/^/  | /' "$work/out.txt"; fails=$((fails + 1))
  else
    echo "ok: $what (exit $got): $(tail -1 "$work/out.txt")"
  fi
}
# One fake project per case, each test a shell one-liner.
make_run() {  # make_run NAME CMAKE_BODY -> $work/NAME.xml
  mkdir -p "$work/$1"
  printf 'cmake_minimum_required(VERSION 3.25)\nproject(fake NONE)\nenable_testing()\n%s\n' \
    "$2" >"$work/$1/CMakeLists.txt"
  "$CMAKE" -S "$work/$1" -B "$work/$1/b" >/dev/null
  (cd "$work/$1/b" && "$CTEST" --output-junit "$work/$1.xml" >/dev/null 2>&1) || true
}
PASS='add_test(NAME Fake.Pass COMMAND sh -c "exit 0")'
make_run listed "$PASS
add_test(NAME Fake.RootSkip COMMAND sh -c \"echo 'root ignores permissions'; exit 77\")
set_tests_properties(Fake.RootSkip PROPERTIES SKIP_RETURN_CODE 77)"
make_run gtest "$PASS
add_test(NAME Suite.NeedsMpirun COMMAND sh -c \"echo '[  SKIPPED ] Suite.NeedsMpirun (0 ms)'\")
set_tests_properties(Suite.NeedsMpirun PROPERTIES SKIP_REGULAR_EXPRESSION \"\\\\[  SKIPPED \\\\]\")"
make_run disabled "$PASS
add_test(NAME Fake.Off COMMAND sh -c \"exit 0\")
set_tests_properties(Fake.Off PROPERTIES DISABLED TRUE)"
make_run failed "$PASS
add_test(NAME Fake.Broken COMMAND sh -c \"exit 1\")"
make_run empty ""
make_run timed "$PASS
add_test(NAME Fake.Slow COMMAND sh -c \"sleep 1\")"

printf '# comment\nFake.RootSkip root ignores permissions  # trailing comment\n\n' >"$work/allow"
printf 'Fake.RootSkip\n' >"$work/noreason"
: >"$work/none"
expect 0 "a listed skip passes" "$work/allow" "$work/listed.xml"
expect 1 "the same skip unlisted fails" "$work/none" "$work/listed.xml"
expect 1 "an unlisted GoogleTest skip fails" "$work/allow" "$work/gtest.xml"
expect 1 "an unlisted skip in the second file fails" "$work/allow" "$work/listed.xml" "$work/gtest.xml"
expect 1 "a disabled test fails" "$work/allow" "$work/disabled.xml"
expect 1 "a failed test fails" "$work/allow" "$work/failed.xml"
expect 1 "a run of no test fails" "$work/allow" "$work/empty.xml"
expect 1 "a missing JUnit file fails" "$work/allow" "$work/missing.xml"
expect 1 "an allow-list line without a reason fails" "$work/noreason" "$work/listed.xml"
grep -q "Suite.NeedsMpirun SKIPPED" <("$PY" "$CHECK" "$work/allow" "$work/gtest.xml" || true) ||
  { echo "FAIL: the unlisted skip is not named"; fails=$((fails + 1)); }
# The durations: the sleeping test first, with its second (ctest's JUnit time attribute).
SLOWEST="$(dirname "$CHECK")/slowest-tests.py"
"$PY" "$SLOWEST" --top 1 "$work/timed.xml" >"$work/slow.txt" 2>&1 || true
if grep -Eq '^ +(1|2)\.[0-9]+ s  Fake.Slow' "$work/slow.txt" && ! grep -q Fake.Pass "$work/slow.txt"; then
  echo "ok: slowest-tests names the slow test: $(tail -1 "$work/slow.txt")"
else
  echo "FAIL: slowest-tests"; sed 's/^/  | /' "$work/slow.txt"; fails=$((fails + 1))
fi
[ "$fails" -eq 0 ] || { echo "$fails case(s) failed"; exit 1; }
echo "check-skips: every case as expected"
