#!/bin/bash
# ParaView (Debian's 5.11, pvpython under xvfb) reads what sphFoam writes:
# the case with its OpenFOAM reader, the .pvd and the .xmf, with the
# cloud's values; and renders the particles. sphRender does it for users.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"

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

"$SPHFOAM_PROJECT_DIR/etc/pvpython" "$testLib/paraviewCheck.py" "$case" 0.1 \
    > "$case/log.paraviewCheck" 2>&1
grep -E "^(PASS|FAIL) " "$case/log.paraviewCheck" \
    || fail "ParaView check runs" "$(grep -v '^ *[0-9]* *0x' \
        "$case/log.paraviewCheck" | tail -n 5 | tr '\n' ' ')"

if sphRender -case "$case" -out "$case/pictures" 0.05 0.1 \
    > "$case/log.sphRender" 2>&1 \
   && [ -s "$case/pictures/particles_p_0.1.png" ]
then
    pass "sphRender writes pictures of the particles"
else
    fail "sphRender writes pictures of the particles" \
        "$(tail -n 3 "$case/log.sphRender")"
fi
