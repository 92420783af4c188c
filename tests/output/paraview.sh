#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# ParaView (Debian's 5.11, pvpython under xvfb) reads what sphFoam writes:
# the case with its OpenFOAM reader, the .pvd and the .xmf, with the
# cloud's values; and renders the particles in colours that match their
# pressures. sphRender does it for users.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 13

case="$(prepareCase "$tutorials/damBreak" paraview)" || exit 1
foamDictionary -case "$case" -disableFunctionEntries -entry functions \
    -remove "$case/system/controlDict" > /dev/null 2>&1
setEntry "$case" constant/sphProperties dx 0.005
setEntry "$case" constant/sphProperties writeFormats "(foam vtk hdf5)"
setEntry "$case" system/controlDict endTime 0.1
setEntry "$case" system/controlDict writeInterval 0.05
if ! runSolver "$case"
then
    fail "sphFoam run for ParaView" "$(tail -n 3 "$case/log.sphFoam")"
    exit 0
fi
pass "sphFoam run for ParaView"

runChecker "ParaView check" --with "$SPHFOAM_PROJECT_DIR/etc/pvpython" \
    "$testLib/paraviewCheck.py" "$case" 0.1

# sphRender's pictures: one per time, of the size asked, with the walls in
# their grey and the particles in colours of the scale (not only the bar)
if sphRender -case "$case" -out "$case/pictures" 0.05 0.1 \
    > "$case/log.sphRender" 2>&1
then
    pass "sphRender runs"
    runChecker "sphRender pictures" "$testLib/checkRender.py" \
        "$case/pictures/particles_p_0.05.png" "$case/pictures/particles_p_0.1.png"
else
    fail "sphRender runs" "$(tail -n 3 "$case/log.sphRender")"
fi
