#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Water that comes in through an inlet (a fixedValue velocity on a patch):
# the buffer behind the patch brings rho U h per unit time and depth, the
# balance holds to the bit, and threads, ranks and a restart give the same
# bits.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 9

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
setEntry "$base" 0/U boundaryField/inlet "{ type fixedValue; value uniform ($U 0 0); }"
setEntry "$base" 0/alpha.water boundaryField/inlet "{ type zeroGradient; }"
setEntry "$base" 0/p_rgh boundaryField/inlet "{ type fixedFluxPressure; value uniform 0; }"
blockMesh -case "$base" > "$base/log.blockMesh" 2>&1
setFields -case "$base" > "$base/log.setFields" 2>&1
setEntry "$base" system/controlDict writeInterval $halfTime
setEntry "$base" system/controlDict functions \
    "{ volume { type sphWaterVolume; libs (\"libsphFunctionObjects.so\"); writeControl timeStep; writeInterval 10; } }"

makeCase()
{
    local case="$testRunDir/inflow_$1"
    rm -rf "$case"
    cp -r "$base" "$case"
    setEntry "$case" system/controlDict endTime "$2"
    echo "$case"
}

one="$(makeCase threads1 $endTime)" || exit 1
OMP_NUM_THREADS=1 check "inflow run" runSolver "$one"
vol="$one/postProcessing/volume/0/volume.dat"
runChecker "inflow balance" "$testLib/checkMassBalance.py" \
    "sphWaterVolume: inside + out - in = the start, to the bit" "$vol" in 1e-14
# Brought in: rho U h per unit time, times the mesh's thickness (0.01 m)
awk -v U=$U -v h=$h '!/^#/ { t = $1; m = $4 } END {
    want = 1000 * U * h * 0.01 * t
    ok = (m > 0 && (m - want) / want < 0.02 && (want - m) / want < 0.02)
    printf "%s the inlet brings rho U h by t = %g s: %.4g kg, %.4g expected\n",
        (ok ? "PASS" : "FAIL"), t, m, want }' "$vol" \
    | sed 's/^FAIL \(.*\)/FAIL the inlet brings rho U h: \1/'

sameBitsEverywhere "inflow: " "$one" makeCase $endTime $halfTime
