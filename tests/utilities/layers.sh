#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# The layers of libsph (docs/architecture.md): every source file of src/sph
# has a layer and none includes a header of a higher one; and the checker
# finds an upward include planted in a copy of the tree.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 3

cd "$SPHFOAM_PROJECT_DIR" || exit 1
checker=tests/lib/checkLayers.py

check "every file of src/sph has a layer and none includes a higher one" \
    /usr/bin/python3 "$checker" .

# A copy of the sources with the kernel (layer 0) including the system
# (layer 2), and one with a folder the layers do not name
copy="$testRunDir/layers"
rm -rf "$copy"
mkdir -p "$copy"
git ls-files -z src/sph | grep -z "\.[CH]$" \
    | xargs -0 cp --parents -t "$copy" || exit 1
sed -i '0,/#include/s//#include "sphSystem.H"\n#include/' \
    "$copy/src/sph/kernels/sphKernel/sphKernel.H"
out="$(/usr/bin/python3 "$checker" "$copy" 2>&1)"
if [ $? -ne 0 ] \
    && echo "$out" | grep -q "sphKernel.H:.*(layer 0) includes system/sphSystem.H (layer 2)"
then
    pass "an include of the system in the kernel is found"
else
    fail "an include of the system in the kernel is found" "$(echo "$out" | tail -n 2)"
fi

sed -i 's/#include "sphSystem.H"//' "$copy/src/sph/kernels/sphKernel/sphKernel.H"
mkdir -p "$copy/src/sph/newFolder"
echo '#include "sphSolver.H"' > "$copy/src/sph/newFolder/newPart.C"
out="$(/usr/bin/python3 "$checker" "$copy" 2>&1)"
if [ $? -ne 0 ] && echo "$out" | grep -q "^newFolder/newPart.C: no layer"
then
    pass "a file in a folder without a layer is found"
else
    fail "a file in a folder without a layer is found" "$(echo "$out" | tail -n 2)"
fi
rm -rf "$copy"
