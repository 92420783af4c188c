#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Still water 0.4 m deep at dx = 1 cm with density diffusion (fourtakas),
# modified boundaries (mdbc) and the interior kernel gradient correction,
# with the Shepard filter (tests/cases/stillWater/constant/sphProperties):
# every pressure probe, on the walls and inside, within 1 % of
# rho g (H - y) from t = 0.5 s on; no gap between the water and the walls
# larger than dx/2; the kinetic energy decays. The same with the
# lattice-normalised gradient (kernelGradientCorrection lattice), without
# the filter, with mdbc, and with dynamic boundaries and shifting (the
# project's defaults, written out).
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 15

# The case's own models, then the cheaper ones that also keep water at
# rest: the lattice-normalised gradient instead of the interior
# correction, without the filter, with modified or with dynamic
# boundaries and shifting (the defaults)
while read -r name entries <&3
do
    case="$(prepareCase "$SPHFOAM_PROJECT_DIR/tests/cases/stillWater" \
        "$name")" || exit 1
    setEntry "$case" system/controlDict endTime 1.25
    setEntry "$case" system/controlDict writeInterval 0.25
    label="still water (fourtakas, mdbc, interior correction, Shepard)"
    if [ -n "$entries" ]
    then
        echo "$entries" | tr ';' '\n' | while read -r key value
        do
            [ -n "$key" ] || continue
            setEntry "$case" constant/sphProperties "$key" "$value"
        done
        label="still water ($entries)"
    fi
    if ! runSolver "$case"
    then
        fail "$label runs" "$(tail -n 5 "$case/log.sphFoam")"
        continue
    fi
    pass "$label runs"
    runChecker "$label" "$testLib/checkStillWater.py" "$case" \
        --width 0.5 --depth 0.4 --dx 0.01 --from 0.5 --tol 0.01 \
        --label "$label"
done 3<<'CASES'
stillWater
stillWaterLatticeMdbc densityDiffusion fourtakas; boundary mdbc; densityFilter none; kernelGradientCorrection lattice; shiftingCoefficient 0
stillWaterLatticeShift densityDiffusion fourtakas; boundary dbc; densityFilter none; kernelGradientCorrection lattice; shiftingCoefficient 2
CASES
