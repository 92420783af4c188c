#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Water that comes in through an inlet, by each law of the case's U
# condition: a fixedValue velocity, a uniformFixedValue ramp in time and a
# flowRateInletVelocity bring rho U h per unit time and depth over the part
# wetted at the start, a variableHeightFlowRateInletVelocity its whole flow
# rate while the water at it rises; the balance holds to the bit, and (the
# variable height, whose wetted buffer follows the water) threads, ranks
# and a restart give the same bits.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 18

endTime=0.3
halfTime=0.1
U=0.2
h=0.3

# The hydrostatic tank (0.5 x 0.4 m, water 0.3 m deep) with its left wall
# an inlet at U m/s and its right wall joined to the open atmosphere
base="$testRunDir/inflowBase"
rm -rf "$base"
cp -r "$tutorials/hydrostaticTank" "$base"
(cd "$base" && rm -rf 0 && cp -r 0.orig 0)
/usr/bin/python3 - "$base/system/blockMeshDict" <<'PYEOF'
import sys
path = sys.argv[1]
text = open(path).read()
text = text.replace("""            (0 4 7 3)
            (1 2 6 5)
            (0 1 5 4)
        );
    }
    atmosphere
    {
        type patch;
        faces
        (
            (3 7 6 2)
        );""", """            (0 1 5 4)
        );
    }
    inlet
    {
        type patch;
        faces
        (
            (0 4 7 3)
        );
    }
    atmosphere
    {
        type patch;
        faces
        (
            (3 7 6 2)
            (1 2 6 5)
        );""", 1)
open(path, "w").write(text)
PYEOF
setEntry "$base" 0/alpha.water boundaryField/inlet "{ type zeroGradient; }"
setEntry "$base" 0/p_rgh boundaryField/inlet "{ type fixedFluxPressure; value uniform 0; }"
blockMesh -case "$base" > "$base/log.blockMesh" 2>&1
setFields -case "$base" > "$base/log.setFields" 2>&1
setEntry "$base" system/controlDict writeInterval $halfTime
setEntry "$base" system/controlDict functions \
    "{ volume { type sphWaterVolume; libs (\"libsphFunctionObjects.so\"); writeControl timeStep; writeInterval 10; } }"

# makeLaw NAME CONDITION: the base case with the inlet's U condition
makeLaw()
{
    local case="$testRunDir/inflow_$1"
    rm -rf "$case"
    cp -r "$base" "$case"
    setEntry "$case" 0/U boundaryField/inlet "$2"
    echo "$case"
}

# checkBrought NAME VOLUME_DAT RATE [POWER]: the mass brought in follows
# RATE T (t/T)^POWER (POWER 1 unless given; T the last row's time): its
# integral over the run to 2 %. (The buffer brings whole rows of particles,
# a step of mass each time a row crosses: the steps' mean follows the rate)
checkBrought()
{
    awk -v name="$1" -v rate="$3" -v p="${4:-1}" '!/^#/ {
        if (n++) I += 0.5 * ($4 + m) * ($1 - t)
        t = $1; m = $4 } END {
        want = rate * t * t / (p + 1)
        ok = (I > 0 && (I - want) / want < 0.02 && (want - I) / want < 0.02)
        printf "%s %s: %.4g kg s over %g s, %.4g expected (in at the end %.4g kg)\n",
            (ok ? "PASS" : "FAIL"), name, I, t, want, m }' "$2"
}

# The first three over the 0.3 m wetted at the start (the mesh is 0.01 m
# thick): rho U h 0.01 kg/s at U m/s; the ramp from 0 to 2 U over the run
# brings as much by its end, in proportion to the time squared
rhoUh=$(awk -v U=$U -v h=$h 'BEGIN { print 1000 * U * h * 0.01 }')
area=0.004
Q=$(awk -v U=$U -v A=$area 'BEGIN { print U * A }')
for law in \
    "fixedValue|1|{ type fixedValue; value uniform ($U 0 0); }" \
    "uniformFixedValue|2|{ type uniformFixedValue; uniformValue table ((0 (0 0 0)) ($endTime ($(awk -v U=$U 'BEGIN { print 2 * U }') 0 0))); }" \
    "flowRateInletVelocity|1|{ type flowRateInletVelocity; volumetricFlowRate constant $Q; value uniform (0 0 0); }"
do
    name="${law%%|*}"
    power="$(echo "$law" | cut -d'|' -f2)"
    case="$(makeLaw "$name" "${law#*|*|}")" || exit 1
    setEntry "$case" system/controlDict endTime $endTime
    OMP_NUM_THREADS=2 check "$name inlet run" runSolver "$case"
    vol="$case/postProcessing/volume/0/volume.dat"
    runChecker "$name balance" "$testLib/checkMassBalance.py" \
        "$name: inside + out - in = the start, to the bit" "$vol" in 1e-14
    checkBrought "$name inlet brings rho U h" "$vol" $rhoUh $power
done

# The variable height: its flow rate Q (over the tank's 0.4 m high side)
# whatever the water's height at it, its buffer wetted as the water rises
makeCase()
{
    local case
    case="$(makeLaw "variableHeight_$1" \
        "{ type variableHeightFlowRateInletVelocity; flowRate constant $Q; alpha alpha.water; value uniform (0 0 0); }")" \
        || return 1
    setEntry "$case" 0/alpha.water boundaryField/inlet \
        "{ type variableHeightFlowRate; lowerBound 0; upperBound 1; value uniform 0; }"
    setEntry "$case" system/controlDict endTime "$2"
    echo "$case"
}
one="$(makeCase threads1 $endTime)" || exit 1
OMP_NUM_THREADS=1 check "variable-height inlet run" runSolver "$one"
vol="$one/postProcessing/volume/0/volume.dat"
runChecker "variable-height balance" "$testLib/checkMassBalance.py" \
    "variable height: inside + out - in = the start, to the bit" "$vol" in 1e-14
checkBrought "variable-height inlet brings its flow rate" "$vol" \
    $(awk -v Q=$Q 'BEGIN { print 1000 * Q }')

sameBitsEverywhere "variable height: " "$one" makeCase $endTime $halfTime
