#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Water that leaves through an open patch goes out of the domain, as in
# interFoam: the particles are removed and counted as out (not lost), the
# run goes on (unless maxOutFraction says otherwise), sphWaterVolume's
# balance holds to the bit, and threads, ranks and a restart give the same
# bits.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 15

endTime=0.3
halfTime=0.1

# makeCase NAME END: the hydrostatic tank with its right wall opened (the
# face joins the atmosphere patch): the water runs out; prints the case
makeCase()
{
    local case="$testRunDir/outflow_$1"
    rm -rf "$case"
    cp -r "$base" "$case"
    setEntry "$case" system/controlDict endTime "$2"
    echo "$case"
}

base="$testRunDir/outflowBase"
rm -rf "$base"
cp -r "$tutorials/hydrostaticTank" "$base"
(cd "$base" && rm -rf 0 && cp -r 0.orig 0)
openRightWall "$base"
blockMesh -case "$base" > "$base/log.blockMesh" 2>&1
setFields -case "$base" > "$base/log.setFields" 2>&1
setEntry "$base" system/controlDict writeInterval $halfTime
setEntry "$base" system/controlDict functions \
    "{ volume { type sphWaterVolume; libs (\"libsphFunctionObjects.so\"); writeControl timeStep; writeInterval 10; } discharge { type sphDischarge; libs (\"libsphFunctionObjects.so\"); patches (atmosphere); writeControl timeStep; writeInterval 1; } }"

one="$(makeCase threads1 $endTime)" || exit 1
if OMP_NUM_THREADS=1 runSolver "$one"
then
    pass "the tank drains through its open side to t = $endTime s (default maxLostFraction 0.01)"
else
    fail "the tank drains through its open side" \
        "$(grep -m1 -A3 FATAL "$one/log.sphFoam" | tr '\n' ' ')"
    exit 0
fi

# Counted: what is left plus what went out is what was seeded, none lost
n0="$(sed -n 's/^    fluid particles \([0-9]*\),.*/\1/p' "$one/log.sphFoam")"
last="$(grep "particles = " "$one/log.sphFoam" | tail -n 1)"
left="$(echo "$last" | sed -n 's/.*particles = \([0-9]*\) (lost \([0-9]*\), out \([0-9]*\)).*/\1 \2 \3/p')"
read -r nLeft nLost nOut <<< "$left"
if [ -n "$nOut" ] && [ "$nLost" -eq 0 ] && [ $((100*nOut)) -gt "$n0" ] \
    && [ $((nLeft + nOut)) -eq "$n0" ] \
    && grep -q "^Fluid particles go out through open patches" "$one/log.sphFoam"
then
    pass "out, not lost: $nOut of $n0 particles went out, $nLeft are left, none lost"
else
    fail "out, not lost, and counted" "seeded '$n0', last line '$last'"
fi
runChecker "mass balance" "$testLib/checkMassBalance.py" \
    "sphWaterVolume: inside + out = the start, to the bit" \
    "$one/postProcessing/volume/0/volume.dat" out 0

# interFoam's twin: the water's face fluxes through the open patch, summed
# every step (to the file's 8 digits)
vof="$(makeCase interFoam $endTime)" || exit 1
setEntry "$vof" system/controlDict functions/volume/type waterVolume
setEntry "$vof" system/controlDict functions/discharge/type discharge
interFoam -case "$vof" > "$vof/log.interFoam" 2>&1
runChecker "VOF mass balance" "$testLib/checkMassBalance.py" \
    "waterVolume (interFoam): inside + out = the start" \
    "$vof/postProcessing/volume/0/volume.dat" out 1e-6
runChecker "VOF discharge" "$testLib/checkDischarge.py" \
    "discharge (interFoam): its flow rate over the run is the water out" \
    "$vof/postProcessing/discharge/0/discharge.dat" \
    "$vof/postProcessing/volume/0/volume.dat" 1000 0.001

# sphDischarge: the flux extrapolated to the patch from the slab inside
# it. With shifting and XSPH off the particles move at their velocity (the
# defaults' shifting carries the water out of the open side about 10 %
# faster than its velocity: the particles by the opening lack neighbours
# beyond it)
flux="$(makeCase discharge $endTime)" || exit 1
setEntry "$flux" constant/sphProperties shiftingCoefficient 0
setEntry "$flux" constant/sphProperties xsphEpsilon 0
OMP_NUM_THREADS=2 runSolver "$flux"
runChecker "SPH discharge" "$testLib/checkDischarge.py" \
    "sphDischarge: its flow rate over the run is the water out" \
    "$flux/postProcessing/discharge/0/discharge.dat" \
    "$flux/postProcessing/volume/0/volume.dat" 1000 0.05
# sphVofCompare pairs the two discharges
if sphVofCompare -sph "$flux" -vof "$vof" -out "$flux/compare" \
        > "$flux/log.sphVofCompare" 2>&1 \
    && grep -q "^## discharge" "$flux/compare/report.md" \
    && [ -s "$flux/compare/discharge.png" ]
then
    pass "sphVofCompare compares the SPH and VOF discharges"
else
    fail "sphVofCompare compares the SPH and VOF discharges" \
        "$(tail -n 3 "$flux/log.sphVofCompare")"
fi

# A limit the case sets stops the run
stops="$(makeCase stop $endTime)" || exit 1
setEntry "$stops" constant/sphProperties maxOutFraction 0.05
expectFailure "maxOutFraction 0.05 stops the run" "$stops" \
    "fluid particles have gone out through open patches" \
    "maxOutFraction 0.05"

# 1 and 2 threads, a restart, 2 and 3 ranks; and the 3 ranks' files
sameBitsEverywhere "" "$one" makeCase $endTime $halfTime
par="$testRunDir/outflow_ranks3"
sameFiles "3 ranks: sphWaterVolume and sphDischarge write the serial run's files" \
    "$one" "$par" 2 postProcessing/volume/0/volume.dat \
    postProcessing/discharge/0/discharge.dat
