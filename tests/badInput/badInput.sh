#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Bad input stops sphFoam with a clear OpenFOAM-style error naming the
# file, the keyword and what is allowed; an unstable run stops without
# writing its state; a restart after a change of dx or of the mesh stops
# with the error that says so.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 34

base="$(prepareCase "$tutorials/hydrostaticTank" badInputBase)" || exit 1
props=constant/sphProperties

# variant NAME: a fresh copy of the base case; prints its directory
variant()
{
    local dest="$testRunDir/badInput_${1// /_}"
    rm -rf "$dest"
    cp -r "$base" "$dest"
    echo "$dest"
}

# badEntry NAME ENTRY VALUE PATTERN...: sphProperties entry set to VALUE
badEntry()
{
    local name="$1" entry="$2" value="$3" c
    shift 3
    c="$(variant "$name")"
    setEntry "$c" "$props" "$entry" "$value"
    expectFailure "bad input: $name" "$c" "$@"
}

c="$(variant noSphProperties)"
rm "$c/$props"
expectFailure "bad input: no constant/sphProperties" "$c" \
    "Cannot find" "constant/sphProperties" "dx 0.005;"

c="$(variant noDx)"
foamDictionary -entry dx -remove "$c/$props" > /dev/null
expectFailure "bad input: no dx" "$c" \
    "Required entry 'dx'" "sphProperties"

badEntry "negative dx" dx -0.01 "Entry 'dx' is -0.01" "0 < dx" \
    "sphProperties"
badEntry "zero dx" dx 0 "Entry 'dx' is 0" "0 < dx"
badEntry "dx too coarse" dx 0.1 "particle(s) across" "Use dx <=" \
    "sphProperties"
badEntry "dx too fine for memory" dx 1e-6 "Entry 'dx' is 1e-06" \
    "more than this machine can hold" "Use a larger dx"
badEntry "unknown kernel" kernel gaussian "Unknown kernel type gaussian" \
    "cubicSpline" "wendlandC2" "sphProperties"
badEntry "unknown boundary treatment" boundary adami \
    "Unknown boundary type adami" "dbc" "mdbc" "sphProperties"
badEntry "unknown momentum form" momentum sideways "sideways" "symmetric" \
    "asymmetric"
badEntry "CFL out of range" CFL 1.5 "Entry 'CFL' is 1.5" "0 < CFL <= 1"
badEntry "gamma out of range" gamma 0.5 "1 <= gamma <= 10"
badEntry "alpha out of range" alpha 2 "0 <= alpha <= 1"
badEntry "xsphEpsilon out of range" xsphEpsilon -0.1 "0 <= xsphEpsilon <= 1"
badEntry "verletSteps out of range" verletSteps 0 "1 <= verletSteps"
badEntry "densityFilterSteps out of range" densityFilterSteps -3 "1 <= densityFilterSteps"
badEntry "boundaryLayers too few" boundaryLayers 1 "needs at least 3 layers"
badEntry "maxLostFraction out of range" maxLostFraction 2 \
    "0 <= maxLostFraction <= 1"
badEntry "misspelt entry" CLF 0.3 "Unknown entry 'CLF'" "CFL"
badEntry "sps with artificial viscosity" sps on "'sps on'" \
    "needs 'viscosity laminar'" "sphProperties"
badEntry "sps neither on nor off" sps maybe "maybe" "off" "on"

c="$(variant noAlpha)"
rm "$c/0/alpha.water"
expectFailure "bad input: no 0/alpha.water" "$c" \
    "Cannot find" "0/alpha.water" "setFields"

c="$(variant noWater)"
foamDictionary -entry internalField -set "uniform 0" "$c/0/alpha.water" \
    > /dev/null
expectFailure "bad input: no water in alpha.water" "$c" \
    "No water" "alpha.water" "setFields"

# Walls of type patch whose velocity is not a wall's either (a patch with
# noSlip on U is a wall, as in OpenFOAM's sloshingTank2D)
c="$(variant noWall)"
sed -i 's/type wall;/type patch;/' "$c/system/blockMeshDict"
blockMesh -case "$c" > "$c/log.blockMesh" 2>&1
foamDictionary -entry boundaryField/walls/type -set zeroGradient "$c/0/U" \
    > /dev/null
expectFailure "bad input: no wall patch" "$c" \
    "No wall patch" "walls" "type wall" "noSlip"

# An open patch that brings water in: its bad input first (a velocity out
# of the domain, no water beside it at the start), then an inlet whose
# patch sphFoam cannot yet run (a flow rate through a patch that is not
# planar); and an open patch whose condition it cannot read. Each stops,
# never a silent wall or sink. The tank's right wall
# joins the open patch atmosphere, so that the water stands beside it
c="$(variant inletOutward)"
foamDictionary -entry boundaryField/atmosphere -set \
    "{ type fixedValue; value uniform (0 0.1 0); }" "$c/0/U" > /dev/null
expectFailure "bad input: an inlet's velocity out of the domain" "$c" \
    "Open patch atmosphere of 0/U: its fixedValue velocity points out of" \
    "0.1 m/s"
c="$(variant inletDry)"
foamDictionary -entry boundaryField/atmosphere -set \
    "{ type fixedValue; value uniform (0 -0.1 0); }" "$c/0/U" > /dev/null
expectFailure "bad input: an inlet with no water beside it" "$c" \
    "Open patch atmosphere of 0/U brings water in (fixedValue) but no cell" \
    "give its cells water (setFields)"
c="$(variant inlet)"
openRightWall "$c"
blockMesh -case "$c" > "$c/log.blockMesh" 2>&1
setFields -case "$c" > "$c/log.setFields" 2>&1
foamDictionary -entry boundaryField/atmosphere -set \
    "{ type flowRateInletVelocity; volumetricFlowRate constant 0.001; value uniform (0 0 0); }" \
    "$c/0/U" > /dev/null
expectFailure "bad input: an inlet sphFoam cannot yet run" "$c" \
    "Open patch atmosphere has the condition flowRateInletVelocity on U" \
    "only through a planar patch with a uniform velocity" \
    "pressureInletOutletVelocity"
c="$(variant unreadOpenPatch)"
foamDictionary -entry boundaryField/atmosphere/type -set mappedField \
    "$c/0/U" > /dev/null
expectFailure "bad input: an open patch's condition sphFoam cannot read" "$c" \
    "Open patch atmosphere has the condition mappedField" \
    "cannot read as an outflow or a wall" "inletOutlet"

c="$(variant restartWithoutCloud)"
mkdir -p "$c/0.5"
setEntry "$c" system/controlDict startFrom latestTime
expectFailure "bad input: latest time has no cloud" "$c" \
    "No sphCloud in time 0.5" "startFrom startTime"

# A run written at 0.05 s, then restarted from it after a change of dx,
# and after a change of the mesh (the tank 0.1 m wider): the boundary
# particles are not those of the run, and sphFoam says so
c="$(variant restartBase)"
setEntry "$c" system/controlDict endTime 0.05
setEntry "$c" system/controlDict writeInterval 0.05
if runSolver "$c" && [ -d "$c/0.05/lagrangian/sphCloud" ]
then
    newDx="$testRunDir/badInput_restartNewDx"
    rm -rf "$newDx" && cp -r "$c" "$newDx"
    setEntry "$newDx" system/controlDict startFrom latestTime
    setEntry "$newDx" system/controlDict endTime 0.1
    setEntry "$newDx" "$props" dx 0.008
    expectFailure "bad input: restart after a change of dx" "$newDx" \
        "The mesh and dx give" "the run being restarted had" \
        "mesh or sphProperties changed since it was written"
    newMesh="$testRunDir/badInput_restartNewMesh"
    rm -rf "$newMesh" && cp -r "$c" "$newMesh"
    setEntry "$newMesh" system/controlDict startFrom latestTime
    setEntry "$newMesh" system/controlDict endTime 0.1
    sed -i 's/^\( *(\)0\.5 /\10.6 /' "$newMesh/system/blockMeshDict"
    blockMesh -case "$newMesh" > "$newMesh/log.blockMesh" 2>&1
    expectFailure "bad input: restart after a change of the mesh" "$newMesh" \
        "The mesh and dx give" "the run being restarted had" \
        "mesh or sphProperties changed since it was written"
else
    fail "bad input: restart after a change of dx or mesh" \
        "the first run failed: $(tail -n 3 "$c/log.sphFoam")"
fi

# An unstable run: the density leaves the allowed band at the impact (with
# the paper's scheme, whose impact pressure is the noisiest). It stops with
# the time and particle, and writes nothing of that state.
c="$(prepareCase "$tutorials/damBreak" badInput_unstable)" || exit 1
cat "$SPHFOAM_PROJECT_DIR/etc/caseDicts/paperScheme" >> "$c/$props"
setEntry "$c" "$props" dx 0.005
setEntry "$c" "$props" densityRange "(0.98 1.02)"
setEntry "$c" system/controlDict writeInterval 0.025
setEntry "$c" system/controlDict endTime 0.3
expectFailure "unstable run stops with a clear message" "$c" \
    "The run became unstable at time" "fluid particle" "density" \
    "This state is not written"
last="$(foamListTimes -case "$c" -latestTime 2>/dev/null | tail -n 1)"
failTime="$(sed -n 's/.*unstable at time \([0-9.e-]*\) .*/\1/p' \
    "$c/log.sphFoam")"
if [ -n "$last" ] && [ -n "$failTime" ] \
   && awk -v a="$last" -v b="$failTime" 'BEGIN { exit !(a < b) }' \
   && ! grep -rqil "nan" "$c/$last/lagrangian"
then
    pass "unstable run keeps the times written before it ($last < $failTime)"
else
    fail "unstable run keeps the times written before it" \
        "latest time '$last', failure at '$failTime'"
fi

# Cells holding water larger than the kernel support (10 cm cells, 2h =
# 2.8 cm): the run goes on, with a warning naming the field and the mesh's
# dictionary
c="$(variant coarseMesh)"
sed -i 's/(50 40 1)/(5 4 1)/' "$c/system/blockMeshDict"
rm -rf "$c/0" && cp -r "$c/0.orig" "$c/0"
blockMesh -case "$c" > "$c/log.blockMesh" 2>&1
setFields -case "$c" > "$c/log.setFields" 2>&1
if runSolver "$c" -maxSteps 5 \
    && grep -q "cells holding water (alpha.water > 0.5 in .*) are larger than the kernel support" "$c/log.sphFoam" \
    && grep -q "system/blockMeshDict" "$c/log.sphFoam"
then
    pass "cells in the water larger than the kernel support: a warning"
else
    fail "cells in the water larger than the kernel support: a warning" \
        "$(grep -m1 -A4 'Warning\|FATAL' "$c/log.sphFoam" | tr '\n' ' ')"
fi

# A wall patch without faces (listed in blockMeshDict with none): the run
# goes on with the other walls, with a warning naming the patch
c="$(variant emptyWallPatch)"
sed -i '/^boundary$/{n;s/^($/(\n    unusedWall { type wall; faces (); }/}' \
    "$c/system/blockMeshDict"
blockMesh -case "$c" > "$c/log.blockMesh" 2>&1
setEntry "$c" 0/alpha.water boundaryField/unusedWall "{ type zeroGradient; }"
if runSolver "$c" -maxSteps 5 \
    && grep -q "Wall patch unusedWall of .*boundary has no faces" "$c/log.sphFoam"
then
    pass "a wall patch without faces: a warning naming it, the run goes on"
else
    fail "a wall patch without faces: a warning naming it" \
        "$(grep -m1 -A4 'Warning\|FATAL' "$c/log.sphFoam" | tr '\n' ' ')"
fi
