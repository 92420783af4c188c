#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# The harness's own test: Alltest's counting (tests/lib/harness) run on a
# tiny script, and on a real one, with checkers broken on purpose by
# SPHFOAM_TEST_BREAK (set here only, in child runs): a checker that crashes
# in the middle, a check that goes missing (also behind a check printed
# twice), a script that exits with an error, plans nothing or hangs must
# each show up as a FAIL.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
. "$testLib/harness"
plan 8

fixture="$SPHFOAM_PROJECT_DIR/tests/harness/fixture/checks.sh"

# counted MODE SCRIPT: the child run's output, then "COUNTED passed failed"
counted()
{
    (
        export SPHFOAM_TEST_BREAK="$1"
        [ "$1" = hang ] && export SPHFOAM_TEST_TIMEOUT=3
        runTestScript "$2"
        echo "COUNTED $scriptPassed $scriptFailed"
    )
}

# expectCount NAME MODE SCRIPT PASSED FAILED PATTERN: the child run counts
# PASSED and FAILED (PASSED may be "any") and prints a FAIL line matching
# PATTERN (grep -E; empty: no FAIL line at all)
expectCount()
{
    local name="$1" mode="$2" script="$3" np="$4" nf="$5" pattern="$6" out
    out="$(counted "$mode" "$script" 2>&1)"
    local got p f
    got="$(echo "$out" | sed -n 's/^COUNTED //p')"
    p="${got% *}"
    f="${got#* }"
    if [ -z "$got" ]
    then
        fail "$name" "no count: $(echo "$out" | tail -n 3 | tr '\n' ' ')"
    elif { [ "$np" != any ] && [ "$p" != "$np" ]; } \
        || { [ "$nf" = "1+" ] && [ "$f" -lt 1 ]; } \
        || { [ "$nf" != "1+" ] && [ "$f" != "$nf" ]; }
    then
        fail "$name" "counted $p passed, $f failed (expected $np, $nf):" \
            "$(echo "$out" | grep '^FAIL' | tr '\n' ' ')"
    elif [ -z "$pattern" ] && echo "$out" | grep -q "^FAIL "
    then
        fail "$name" "unexpected $(echo "$out" | grep '^FAIL' | head -n 1)"
    elif [ -n "$pattern" ] && ! echo "$out" | grep -qE "^FAIL .*$pattern"
    then
        fail "$name" "no FAIL line matching '$pattern':" \
            "$(echo "$out" | grep -E '^(PASS|FAIL)' | tr '\n' ' ')"
    else
        pass "$name ($p passed, $f failed)"
    fi
}

expectCount "harness: an intact script counts its 3 checks" \
    "" "$fixture" 3 0 ""
expectCount "harness: a checker crashing in the middle is a FAIL" \
    crash "$fixture" 2 1 "checker checker.py did not finish"
expectCount "harness: a check gone missing is a FAIL" \
    skip "$fixture" 2 1 "printed 2 of the 3 checks it planned"
expectCount "harness: a check printed twice does not hide one never printed" \
    twice "$fixture" 2 2 "printed 2 of the 3 checks it planned"
expectCount "harness: a script that hangs is stopped at the time limit, a FAIL" \
    hang "$fixture" 1 3 "stopped at the time limit of 3 s"
expectCount "harness: a script exiting with an error is a FAIL" \
    exit "$fixture" 3 1 "exited with status 3"
expectCount "harness: a script without a plan is a FAIL" \
    noplan "$fixture" 3 1 "declares no plan"
# A real script (sphSeed's, the quickest) with its checker crashing
expectCount "harness: a crash of a real checker (checkSeeding.py) is a FAIL" \
    crash "$SPHFOAM_PROJECT_DIR/tests/utilities/sphSeed.sh" any 1+ \
    "did not finish"
