#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Function objects on the still-water tank (H = 0.3 m, 0.5 m wide, 2D):
# sphProbes give rho g (H - y) on the walls, sphInterfaceHeight the level,
# sphSurgeFront the tank width, sphToMesh the water volume; their VOF twins
# in interFoam write the same files with the same answers.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 23

case="$(prepareCase "$tutorials/hydrostaticTank" functionObjects)" || exit 1
# Three wall patches, for the force on each
/usr/bin/python3 - "$case" <<'PYEOF'
import glob, sys
case = sys.argv[1]
path = case + "/system/blockMeshDict"
text = open(path).read()
walls = text[text.index("    walls\n"):text.index("    atmosphere\n")]
split = "".join(
    "    %s\n    {\n        type wall;\n        faces (%s);\n    }\n"
    % (name, face) for name, face in (("leftWall", "(0 4 7 3)"),
                                      ("rightWall", "(1 2 6 5)"),
                                      ("lowerWall", "(0 1 5 4)")))
open(path, "w").write(text.replace(walls, split))
for field in glob.glob(case + "/0/*"):
    text = open(field).read()
    open(field, "w").write(text.replace("    walls\n", '    ".*Wall"\n'))
PYEOF
blockMesh -case "$case" > "$case/log.blockMesh" 2>&1
setFields -case "$case" > "$case/log.setFields" 2>&1
setEntry "$case" system/controlDict endTime 1
setEntry "$case" system/controlDict writeInterval 0.5
cat >> "$case/system/controlDict" <<'DICT'

libs ("libsphFunctionObjects.so");

functions
{
    // Pressure sensors on both side walls, one in the water, one in the air
    sensorsSPH
    {
        type            sphProbes;
        fields          (p U rho);
        probeLocations
        (
            (0 0.05 0.005) (0 0.15 0.005) (0.5 0.25 0.005)
            (0.25 0.1 0.005) (0.25 0.35 0.005)
        );
        writeControl    timeStep;
        writeInterval   50;
    }
    gaugesSPH
    {
        type            sphInterfaceHeight;
        locations       ((0.25 0 0) (0.05 0.1 0.005));
        writeControl    timeStep;
        writeInterval   50;
    }
    gaugesVOF
    {
        type            interfaceHeight;
        locations       ((0.25 0 0) (0.05 0.1 0.005));
        writeControl    timeStep;
        writeInterval   10;
    }
    frontSPH
    {
        type            sphSurgeFront;
        writeControl    timeStep;
        writeInterval   50;
    }
    frontVOF
    {
        type            surgeFront;
        writeControl    timeStep;
        writeInterval   10;
    }
    toMesh
    {
        type            sphToMesh;
        writeControl    writeTime;
    }
    forceLeft
    {
        type            sphWallForce;
        patches         (leftWall);
        writeControl    timeStep;
        writeInterval   50;
    }
    forceRight
    {
        $forceLeft;
        patches         (rightWall);
    }
    forceBottom
    {
        $forceLeft;
        patches         (lowerWall);
    }
}
DICT

if ! runSolver "$case"
then
    fail "sphFoam with function objects runs" "$(tail -n 5 "$case/log.sphFoam")"
    exit 0
fi
pass "sphFoam with function objects runs"

# interFoam on the same case, briefly (still water stays still)
vof="$testRunDir/functionObjectsVOF"
rm -rf "$vof" && cp -r "$case" "$vof" && rm -rf "$vof"/[1-9]* "$vof"/0.[0-9]* \
    "$vof/postProcessing"
setEntry "$vof" system/controlDict endTime 0.05
setEntry "$vof" system/controlDict functions/sensorsSPH/writeInterval 1
if ! interFoam -case "$vof" > "$vof/log.interFoam" 2>&1
then
    fail "interFoam with the VOF function objects runs" \
        "$(tail -n 5 "$vof/log.interFoam")"
    exit 0
fi
pass "interFoam with the VOF function objects runs"
check "SPH function objects inactive in interFoam" \
    grep -q "sphProbes sensorsSPH: no SPH particles in this run; inactive" \
    "$vof/log.interFoam"
check "VOF function objects inactive in sphFoam" \
    grep -q "interfaceHeight gaugesVOF: no field alpha.water in this run" \
    "$case/log.sphFoam"

runChecker "function objects" "$testLib/checkFunctionObjects.py" "$case" "$vof" \
    --depth 0.3 --width 0.5 --dx 0.01 --thickness 0.01

# badProbes NAME SED: the case with its controlDict edited by SED
badProbes()
{
    local c="$testRunDir/$1"
    rm -rf "$c" && cp -r "$case" "$c" && rm -rf "$c"/0.[0-9]* "$c"/[1-9]*
    sed -i "$2" "$c/system/controlDict"
    echo "$c"
}

c="$(badProbes functionObjectsBadField \
    's/fields          (p U rho);/fields          (p T);/')"
expectFailure "bad input: sphProbes with an unknown field" "$c" \
    "Unknown field 'T'" "sphProbes" "(p U rho)"

c="$(badProbes functionObjectsBadWallPressure \
    's/fields          (p U rho);/fields          (p U rho); wallPressure mean;/')"
expectFailure "bad input: sphProbes with an unknown wallPressure method" "$c" \
    "Unknown wallPressure 'mean'" "sphProbes" "(force fit)"
