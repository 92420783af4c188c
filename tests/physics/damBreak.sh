#!/bin/bash
# A coarse dam break (the damBreak tutorial at dx = 5 mm): mass is
# conserved exactly and the front advances monotonically.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"

case="$(prepareCase "$tutorials/damBreak" damBreakCoarse)" || exit 1
setEntry "$case" constant/sphProperties dx 0.005
setEntry "$case" system/controlDict endTime 0.25
setEntry "$case" system/controlDict writeInterval 0.025

if ! runSolver "$case"
then
    fail "damBreak runs" "$(tail -n 5 "$case/log.sphFoam")"
    exit 0
fi
pass "damBreak runs"

/usr/bin/python3 "$testLib/checkDamBreak.py" "$case"
