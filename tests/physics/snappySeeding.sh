#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Seeding on a snappyHexMesh mesh: a 3D tank with a cylinder standing in the
# water, cut out of the blockMesh box by snappyHexMesh from an STL
# (tests/cases/cylinderTank3D). The mesh has concave cells and warped
# faces, so the seeding locates points by OpenFOAM's tet decomposition; no
# fluid particle lies inside the cylinder or outside the tank, the fluid
# fills only the water set by setFields with the mass of its volume, and
# boundary particles line the cylinder's wall. Still water round the
# cylinder stays out of it and at rest for 2 s.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 21

case="$testRunDir/snappySeeding"
rm -rf "$case" && mkdir -p "$testRunDir"
cp -r "$SPHFOAM_PROJECT_DIR/tests/cases/cylinderTank3D" "$case"
if ! (
    cd "$case" || exit 1
    /usr/bin/python3 makeCylinder.py && blockMesh > log.blockMesh 2>&1 \
        && snappyHexMesh -overwrite > log.snappyHexMesh 2>&1 \
        && cp -r 0.orig 0 && setFields > log.setFields 2>&1
)
then
    fail "snappyHexMesh mesh of the cylinder tank" \
        "$(tail -n 3 "$case"/log.* 2>/dev/null)"
    exit 0
fi
pass "snappyHexMesh mesh of the cylinder tank"

if sphSeed -case "$case" > "$case/log.sphSeed" 2>&1
then
    pass "sphSeed seeds it"
else
    fail "sphSeed seeds it" "$(tail -n 5 "$case/log.sphSeed")"
fi
check "points located by the tet decomposition (concave cells)" \
    grep -q "by OpenFOAM's tet decomposition" "$case/log.sphSeed"
error="$(sed -n 's/.*mass error \([-0-9.e+]*\) %.*/\1/p' "$case/log.sphSeed")"
if awk -v e="$error" 'BEGIN { exit !(e != "" && e > -5 && e < 5) }'
then
    pass "fluid mass within 5 % of rho0 x water volume ($error %; 2 cm cells, dx = 1 cm)"
else
    fail "fluid mass within 5 % of rho0 x water volume" "mass error '$error' %"
fi
runChecker "cylinder seeding" "$testLib/checkCylinderSeeding.py" "$case"

# Still water round the cylinder: the same mesh filled to 0.2 m at
# dx = 2 cm, the default physics, for 2 s. At every write none gets into
# the cylinder or out of the tank, and the water is at rest
still="$testRunDir/snappyStillTank"
rm -rf "$still" && cp -r "$case" "$still"
rm -rf "$still/0" "$still/VTK" "$still"/log.s[pe]*
cp -r "$still/0.orig" "$still/0"
setEntry "$still" system/setFieldsDict regions \
    "(boxToCell { box (-1 -1 -1) (1 1 0.2); fieldValues (volScalarFieldValue alpha.water 1); })"
setEntry "$still" constant/sphProperties dx 0.02
setEntry "$still" system/controlDict endTime 2
setEntry "$still" system/controlDict writeInterval 0.5
if (cd "$still" && setFields > log.setFields 2>&1) && runSolver "$still"
then
    pass "still water round the cylinder runs 2 s"
else
    fail "still water round the cylinder runs 2 s" \
        "$(tail -n 5 "$still"/log.s[pe]*)"
fi
for t in 0.5 1 1.5 2
do
    runChecker "still water round the cylinder at t = $t" \
        "$testLib/checkCylinderSeeding.py" "$still" --dx 0.02 --time "$t" \
        --still 0.2
done
