#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# A mesh finer than the particle spacing and aligned with the seeding
# lattice (the VOF mesh at 5 mm, the particles at 10 mm): lattice points
# then fall on mesh vertices, where round-off can fail the face test of
# every cell around one. Before the seeding looked again there, one such
# point inside the tank was taken for outside the mesh, and the Lobovsky
# run lost 19 particles through it and stopped at t = 1.05 s.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 2

case="$testRunDir/meshFinerThanDx"
rm -rf "$case"
cp -r "$tutorials/lobovskyDamBreak" "$case"
rm -rf "$case/reference" "$case/0"
cp -r "$case/0.orig" "$case/0"
setEntry "$case" constant/sphProperties dx 0.01
setEntry "$case" system/blockMeshDict nx 322
setEntry "$case" system/blockMeshDict ny 120
setEntry "$case" system/controlDict endTime 1.1
setEntry "$case" system/controlDict writeInterval 0.55
blockMesh -case "$case" > "$case/log.blockMesh" 2>&1
setFields -case "$case" > "$case/log.setFields" 2>&1

if runSolver "$case"
then
    pass "Lobovsky, dx = 10 mm on a 5 mm mesh, runs to t = 1.1 s"
else
    fail "Lobovsky, dx = 10 mm on a 5 mm mesh, runs to t = 1.1 s" \
        "$(grep -A2 'FATAL' "$case/log.sphFoam" | tr '\n' ' ')"
fi
lost="$(grep -c 'left the mesh' "$case/log.sphFoam")"
if [ "$lost" = 0 ]
then
    pass "no particle leaves the mesh inside the closed tank"
else
    fail "no particle leaves the mesh inside the closed tank" \
        "$(grep 'left the mesh' "$case/log.sphFoam" | head -n 1)"
fi
