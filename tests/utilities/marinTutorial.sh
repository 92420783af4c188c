#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# The MARIN 3D tutorial end to end at a coarse dx = 8 cm to t = 0.3 s, as a
# user runs it from a copy: Allrun makes sphFoam's box and its run with the
# obstacle's STL as a wall surface, the snappyHexMesh mesh cut from the same
# STL and interFoam on 2 ranks, and the comparison of the two: the four
# gauges, the eight sensors, the front and the volume of both solvers; the
# SPH run seeds no fluid in the obstacle and loses none in it; interFoam's
# mesh has the obstacle as a wall patch; the VOF front is found over both
# ranks from the start; sphRender -vof draws the particles over the VOF
# surface in 3D, and refuses a VOF folder that is not a case or has no
# alpha.water at the picture's time. Allclean
# removes what Allrun made.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 13

case="$testRunDir/marinCoarse"
rm -rf "$case" "$case.ran"
mkdir -p "$testRunDir"
cp -r "$tutorials/marinDamBreak3D" "$case"
"$case/Allclean" > /dev/null
allowMpiAsRoot
if "$case/Allrun" 0.08 0.3 > "$case/log.Allrun" 2>&1 \
   && [ -s "$case/comparison/report.md" ]
then
    pass "marinDamBreak3D Allrun at dx = 8 cm: both solvers and the comparison"
else
    fail "marinDamBreak3D Allrun at dx = 8 cm" \
        "$(tail -n 5 "$case"/log.* "$case"/sph/log.* 2>/dev/null | tail -n 8)"
fi

count()
{
    summaryRows "$case/comparison/summary.csv" "$1" rms_sv
}
if [ "$(count gauges)" = 4 ] && [ "$(count sensors)" = 8 ] \
    && [ "$(count front)" = 1 ] && [ "$(count volume)" = 1 ]
then
    pass "comparison: 4 gauges, 8 sensors, the front and the volume of both solvers"
else
    fail "comparison: 4 gauges, 8 sensors, the front and the volume" \
        "gauges $(count gauges), sensors $(count sensors), front $(count front), volume $(count volume)"
fi

check "sphFoam takes the obstacle's STL as a wall surface" \
    grep -q "^ *[1-9][0-9]* lattice points of the mesh lie inside them" \
    "$case/sph/log.sphFoam"
lost="$(grep -c "^Lost " "$case/sph/log.sphFoam")"
if [ "$lost" = 0 ]
then
    pass "no SPH particle lost (none into the obstacle) by t = 0.3 s"
else
    fail "no SPH particle lost by t = 0.3 s" "$(grep -A1 "^Lost " \
        "$case/sph/log.sphFoam" | head -n 2 | tr '\n' ' ')"
fi
check "interFoam's mesh has the obstacle as a wall patch" \
    awk '/^ *obstacle$/ { f = 1 } f && /type *wall;/ { ok = 1; exit }
        END { exit !ok }' "$case/constant/polyMesh/boundary"
check "interFoam ran on 2 ranks to the end" \
    grep -q "^End" "$case/log.interFoam"
# The rank that writes the front holds no water at first: the front is the
# furthest over the ranks from the first sample (the water's edge at
# x = 1.992, along -x)
first="$(awk '!/^#/ { print $2; exit }' "$case"/postProcessing/frontVOF/0/*.dat \
    2> /dev/null)"
if awk -v f="$first" 'BEGIN { exit !(f != "" && f > -2.1 && f < -1.9) }'
then
    pass "VOF front on 2 ranks from the first sample ($first m along -x)"
else
    fail "VOF front on 2 ranks from the first sample" "first value '$first'"
fi

# The run ends before Allrun's picture times: a picture at its last write
if (cd "$case" && sphRender -case sph -vof . -out comparison 0.25 \
    > log.sphRender 2>&1)
then
    pass "sphRender -case sph -vof . runs"
    runChecker "sphRender -vof picture" "$testLib/checkRender.py" --3d --vof \
        "$case/comparison/particlesOverVOF_p_0.25.png"
else
    fail "sphRender -case sph -vof . runs" "$(tail -n 3 "$case/log.sphRender")"
fi
if (cd "$case" && sphRender -case sph -vof sph/constant -out comparison 0.25 \
    > log.sphRenderBad 2>&1)
then
    fail "sphRender -vof DIR refuses a DIR that is not a case" "it ran"
else
    checkLog "sphRender -vof DIR refuses a DIR that is not a case, naming it" \
        "sph/constant is not an OpenFOAM case" "$case/log.sphRenderBad"
fi
# The SPH sub-case is a case, but its time 0.25 holds only the particles
if (cd "$case" && sphRender -case sph -vof sph -out comparison 0.25 \
    > log.sphRenderNoAlpha 2>&1)
then
    fail "sphRender -vof DIR refuses a DIR without alpha.water" "it ran"
else
    checkLog "sphRender -vof DIR refuses a DIR without alpha.water, naming it" \
        "sph has no alpha.water at time 0.25" \
        "$case/log.sphRenderNoAlpha"
fi

cp -r "$case" "$case.ran"
"$case/Allclean" > /dev/null
if [ ! -d "$case/sph" ] && [ ! -d "$case/comparison" ] \
    && [ ! -d "$case/processor0" ] && [ ! -d "$case/0.3" ]
then
    pass "Allclean removes the runs, the sub-case and the comparison"
else
    fail "Allclean removes the runs" "$(ls "$case")"
fi
