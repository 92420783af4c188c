#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# The 3D Lobovsky tutorial end to end at a coarse dx = 2.5 cm to t = 0.5 s
# (past the impact on the right wall), as a user runs it from a copy of the
# tutorials: Allrun makes the 2D case from ../lobovskyDamBreak and the 3D
# tank from it, runs sphFoam in both and interFoam in 2D, and compares the
# three with the experiment. The 3D run seeds the water at the tank's
# full width (mass 0.6 x 0.3 x 0.15 m of water) and loses no particle; its
# sensors and gauges sit on the middle plane; every sensor and gauge is
# compared for all three runs. Allclean removes what Allrun made.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 6

run="$testRunDir/lobovsky3D"
rm -rf "$run"
mkdir -p "$run"
cp -r "$tutorials/lobovskyDamBreak" "$tutorials/lobovskyDamBreak3D" "$run/"
case="$run/lobovskyDamBreak3D"
"$case/Allclean" > /dev/null
if "$case/Allrun" 0.025 0.5 > "$case/log.Allrun" 2>&1 \
   && [ -s "$case/comparison/report.md" ]
then
    pass "lobovskyDamBreak3D Allrun at dx = 2.5 cm: 3D and 2D SPH, 2D VOF, the comparison"
else
    fail "lobovskyDamBreak3D Allrun at dx = 2.5 cm" \
        "$(tail -n 5 "$case"/log.* "$case"/*/log.* 2>/dev/null | tail -n 8)"
fi

log="$case/threeD/log.sphFoam"
check "the 3D run is 3D, its water at the tank's full width (27 kg)" \
    awk '/^ *nDims *3$/ { d = 1 }
        /fluid particles [0-9]+, mass / { m = $5 + 0 }
        END { exit !(d && m > 26.5 && m < 27.5) }' "$log"
lost="$(grep -c "^Lost " "$log")"
if [ "$lost" = 0 ] && grep -q "^End" "$log"
then
    pass "the 3D run ends at t = 0.5 s without losing a particle"
else
    fail "the 3D run ends without losing a particle" \
        "$(grep -A1 "^Lost " "$log" | head -n 2 | tr '\n' ' ') $(tail -n 2 "$log")"
fi
check "the 3D run's sensors on the middle plane, z = 0.075 m" \
    grep -q "^# Probe 0 (1.61 0.003 0.075)" \
    "$case"/threeD/postProcessing/sensorsSPH/0/p

summary="$case/comparison/summary.csv"
count()
{
    summaryRows "$summary" "$@"
}
if [ "$(count sensors rms_sv)" = 4 ] && [ "$(count gauges rms_sv)" = 4 ] \
    && [ "$(count sensors rms_s2v)" = 4 ] && [ "$(count gauges rms_s2v)" = 4 ]
then
    pass "comparison: 4 sensors and 4 gauges of the 3D, 2D and VOF runs"
else
    fail "comparison: 4 sensors and 4 gauges of the three runs" \
        "$(cut -d, -f1-3 "$summary" 2>/dev/null | sort | uniq -c | tr '\n' ' ')"
fi

"$case/Allclean" > /dev/null
if [ ! -d "$case/threeD" ] && [ ! -d "$case/twoD" ] \
    && [ ! -d "$case/comparison" ]
then
    pass "Allclean removes the sub-cases and the comparison"
else
    fail "Allclean removes the sub-cases" "$(ls "$case")"
fi
