#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# OpenFOAM's own function objects on an sphFoam run: OpenFOAM v1912's
# laminar/damBreak as it is (its sampleSets of alpha.water along two
# gauges, every step), with constant/sphProperties added and OpenFOAM's
# probes of p and p_rgh in the water. The fields they read are computed
# from the particles (sphMeshFields): no warning in the log, the gauges
# wet and dry where the water is, the level at the first gauge the
# particles' own, p_rgh = rho g H in the still column at the start; on 3
# ranks the same files as in serial.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 9

# One thread per rank: 3 ranks of 2 threads on 2 cores make every OpenMP
# barrier wait for a descheduled thread (200 s instead of 2)
export OMP_NUM_THREADS=1

source="$WM_PROJECT_DIR/tutorials/multiphase/interFoam/laminar/damBreak/damBreak"
case="$testRunDir/openfoamDamBreak"
rm -rf "$case" "$case.parallel"
cp -r "$source" "$case"
cat > "$case/constant/sphProperties" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object sphProperties; }
dx 0.01;
DICT
setEntry "$case" system/controlDict endTime 0.1
setEntry "$case" system/controlDict functions/probesP \
    "{ type probes; libs (sampling); writeControl timeStep; writeInterval 1; fields (p p_rgh); probeLocations ((0.05 0.05 0.0073)); }"
# A column of the water fraction at the first gauge, at write times
setEntry "$case" system/controlDict functions/levelColumn \
    "{ type sets; libs (sampling); writeControl writeTime; setFormat raw; interpolationScheme cell; fields (alpha.water); sets (column { type uniform; axis y; start (0.02 0.0025 0.0073); end (0.02 0.3975 0.0073); nPoints 80; }); }"
(cd "$case" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1)
cp -r "$case" "$case.parallel"

check "sphFoam runs OpenFOAM's damBreak with its sampleSets" runSolver "$case"
nWarnings=$(grep -c "Warning" "$case/log.sphFoam")
if [ "$nWarnings" -eq 0 ]
then
    pass "the log holds no warning"
else
    fail "the log holds no warning" \
        "$nWarnings, e.g. $(grep -m1 -A3 Warning "$case/log.sphFoam" | tr '\n' ' ')"
fi
runChecker "OpenFOAM's sets and probes" "$testLib/checkFoamSampling.py" \
    "$case" 0.292 0.01 0.1

decompose "$case.parallel" simple 3
runParallel "$case.parallel" 3
last="$(cd "$case/postProcessing/sampleSets" && ls | sort -g | tail -n 1)"
sameFiles "3 ranks: OpenFOAM's probes and the column write the serial run's files" \
    "$case" "$case.parallel" 3 \
    postProcessing/probesP/0/p postProcessing/probesP/0/p_rgh \
    postProcessing/levelColumn/0.1/column_alpha.water.xy
for gauge in gauge_1 gauge_2
do
    runChecker "3 ranks: $gauge" "$testLib/checkFoamSampling.py" --same \
        "3 ranks: sampleSets $gauge holds the serial run's values at t = $last" \
        "$case" "$case.parallel" \
        "postProcessing/sampleSets/$last/${gauge}_alpha.water.vtk"
done
