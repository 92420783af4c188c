#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# A small 3D dam break (a mesh without empty patches runs in 3D): the walls
# hold the water on every side, the water volume stays the seeded volume
# and the front advances. The 3D pair loop with the options whose terms
# have a 2D and a 3D form (shifting, diffusion, modified boundaries, the
# lattice-normalised gradient) gives the same bits on 1 and 2 threads, and
# across a restart.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 13

case="$(prepareCase "$SPHFOAM_PROJECT_DIR/tests/cases/damBreak3D" \
    damBreak3D)" || exit 1
if ! runSolver "$case"
then
    fail "3D dam break runs" "$(tail -n 5 "$case/log.sphFoam")"
    exit 0
fi
pass "3D dam break runs"
check "3D dam break runs in 3 dimensions" \
    grep -qE "^ +nDims +3$" "$case/log.sphFoam"

runChecker "3D dam break" "$testLib/checkDamBreak.py" "$case" --dx 0.01 \
    --advance 0.05

# sphRender's 3D view: the water seen from above and aside
if sphRender -case "$case" -out "$case/pictures" 0.12 > "$case/log.sphRender" 2>&1
then
    pass "sphRender runs on a 3D case"
    runChecker "sphRender 3D picture" "$testLib/checkRender.py" --3d \
        "$case/pictures/particles_p_0.12.png"
else
    fail "sphRender runs on a 3D case" "$(tail -n 3 "$case/log.sphRender")"
fi

options3D="shiftingCoefficient 2; densityDiffusion fourtakas; boundary mdbc; kernelGradientCorrection lattice;"
for run in 1 2 Restart
do
    options="$(prepareCase "$SPHFOAM_PROJECT_DIR/tests/cases/damBreak3D" \
        "damBreak3DOptions$run")" || exit 1
    echo "$options3D" >> "$options/constant/sphProperties"
done
for threads in 1 2
do
    OMP_NUM_THREADS=$threads check \
        "3D dam break with shifting, fourtakas, mdbc, lattice runs on $threads thread(s)" \
        runSolver "$testRunDir/damBreak3DOptions$threads"
done
sameFiles "3D with shifting, fourtakas, mdbc, lattice: 1 and 2 threads identical" \
    "$testRunDir/damBreak3DOptions1/0.12" "$testRunDir/damBreak3DOptions2/0.12" \
    4 lagrangian/sphCloud/positions lagrangian/sphCloud/U \
    lagrangian/sphCloud/rho lagrangian/sphCloud/p

# Stopped at t = 0.06 and restarted on 2 threads: the 1-thread run's bits
restart="$testRunDir/damBreak3DOptionsRestart"
setEntry "$restart" system/controlDict endTime 0.06
OMP_NUM_THREADS=2 runSolver "$restart"
setEntry "$restart" system/controlDict startFrom latestTime
setEntry "$restart" system/controlDict endTime 0.12
OMP_NUM_THREADS=2 check "3D with the same options restarted at t = 0.06 runs" \
    runSolver "$restart"
sameFiles "3D with the same options: restarted equals uninterrupted" \
    "$testRunDir/damBreak3DOptions1/0.12" "$restart/0.12" \
    4 lagrangian/sphCloud/positions lagrangian/sphCloud/U \
    lagrangian/sphCloud/rho lagrangian/sphCloud/p
