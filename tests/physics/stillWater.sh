#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Still water 0.4 m deep at dx = 1 cm with density diffusion (fourtakas),
# modified boundaries (mdbc) and the interior kernel gradient correction,
# with the Shepard filter (tests/cases/stillWater/constant/sphProperties):
# every pressure probe, on the walls and inside, within 1 % of
# rho g (H - y) from t = 0.5 s on; no gap between the water and the walls
# larger than dx/2; the kinetic energy decays.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 5

case="$(prepareCase "$SPHFOAM_PROJECT_DIR/tests/cases/stillWater" \
    stillWater)" || exit 1
setEntry "$case" system/controlDict endTime 1.25
setEntry "$case" system/controlDict writeInterval 0.25

if ! runSolver "$case"
then
    fail "still water runs" "$(tail -n 5 "$case/log.sphFoam")"
    exit 0
fi
pass "still water runs"

runChecker "still water" "$testLib/checkStillWater.py" "$case" \
    --width 0.5 --depth 0.4 --dx 0.01 --from 0.5 --tol 0.01
