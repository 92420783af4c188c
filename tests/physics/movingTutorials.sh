#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# OpenFOAM v1912's own interFoam tutorials whose tanks move, run by sphFoam
# as their Allrun makes them (m4, blockMesh, snappyHexMesh, setFields),
# with only constant/sphProperties added and a shorter endTime:
# sloshingTank2D3DoF (SDA, dx = 0.5 m, 1 s), sloshingTank3D (SDA, 3D,
# dx = 1 m, 0.5 s) and sloshingTank3D6DoF (its 6DoF.dat table, 0.5 s).
# For each: the run ends, the wall particles are where OpenFOAM's
# moveDynamicMesh puts the walls at every write (to 1e-9 m), no fluid
# particle leaves the tank (its box at rest, taken where the tank is),
# mass exact. At dx = 1 m the 3D tanks' chamfers (inclined plane walls
# meeting the end walls) let a few particles into their layers: there the
# checks are that none is farther than dx/2 out of the tank's box and at
# most 0.1 % are lost (the run's own limit, maxLostFraction, is 1 %;
# docs/validation.md). (sloshingTank3D3DoF is sloshingTank3D with other SDA
# coefficients; sloshingCylinder and testTubeMixer take minutes at the
# coarsest dx they can be run at: docs/validation.md says how they ran.)
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 12

foamTutorials="$WM_PROJECT_DIR/tutorials/multiphase/interFoam/laminar"

# tutorialCase NAME DX END WRITE: OpenFOAM's tutorial NAME with the
# sloshingTank2D tutorial's sphProperties at DX, to END writing every
# WRITE seconds, made as its Allrun makes it; prints its directory
tutorialCase()
{
    local c="$testRunDir/movingTutorials_$1"
    rm -rf "$c"
    cp -r "$foamTutorials/$1" "$c"
    cp "$tutorials/sloshingTank2D/constant/sphProperties" "$c/constant/"
    setEntry "$c" constant/sphProperties dx "$2"
    setEntry "$c" system/controlDict endTime "$3"
    setEntry "$c" system/controlDict writeInterval "$4"
    (
        cd "$c" || exit 1
        if [ -f system/blockMeshDict.m4 ]
        then
            m4 system/blockMeshDict.m4 > system/blockMeshDict
        fi
        blockMesh > log.blockMesh 2>&1 || exit 1
        if [ -f system/snappyHexMeshDict ]
        then
            snappyHexMesh -overwrite > log.snappyHexMesh 2>&1 || exit 1
        fi
        cp 0/alpha.water.orig 0/alpha.water
        setFields > log.setFields 2>&1 || exit 1
    ) || { echo "tutorialCase: $1 failed" 1>&2; return 1; }
    echo "$c"
}

# runsAsOpenFOAM NAME DX END WRITE [MARGIN]: the four checks on tutorial
# NAME; with MARGIN, no particle farther than MARGIN out of the tank and at
# most 0.1 % lost instead of none out and mass exact
runsAsOpenFOAM()
{
    local name="$1" margin="${5:-0}" c mesh seeded lost
    if ! c="$(tutorialCase "$1" "$2" "$3" "$4")"
    then
        for check in "runs" "walls where moveDynamicMesh puts them" \
            "no fluid particle out of the tank" "mass exact"
        do
            fail "$name: $check" "the case could not be made"
        done
        return
    fi
    if OMP_NUM_THREADS=2 runSolver "$c" && grep -qw "^End" "$c/log.sphFoam"
    then
        pass "$name: runs ($(grep -m1 "^Particles:" "$c/log.sphFoam"))"
    else
        fail "$name: runs" "$(grep -A4 "FATAL" "$c/log.sphFoam" | head -n 6)"
    fi
    mesh="$(movedMeshCase "$c" "movingTutorials_$1Mesh")"
    runChecker "$name: walls" "$testLib/checkMovingWalls.py" rigid \
        "$name: walls where moveDynamicMesh puts them" "$c" "$mesh" 1e-9
    runChecker "$name: inside" "$testLib/checkMovingWalls.py" insideBox \
        "$name: no fluid particle out of the tank" "$c" "$mesh" "$margin"
    if [ "$margin" = 0 ]
    then
        runChecker "$name: mass" "$testLib/checkMassExact.py" \
            "$name: mass exact" "$c"
        return
    fi
    seeded="$(sed -n 's/^ *fluid particles \([0-9]*\),.*/\1/p' "$c/log.sphFoam" | head -n 1)"
    lost="$(grep "particles = " "$c/log.sphFoam" | tail -n 1 | sed -n 's/.*(lost \([0-9]*\),.*/\1/p')"
    if [ -n "$seeded" ] && [ -n "$lost" ] && [ $((1000*lost)) -le "$seeded" ]
    then
        pass "$name: $lost of $seeded particles lost, at most 0.1 %"
    else
        fail "$name: at most 0.1 % of the particles lost" "lost '$lost' of '$seeded'"
    fi
}

runsAsOpenFOAM sloshingTank2D3DoF 0.5 1 0.5
runsAsOpenFOAM sloshingTank3D 1 0.5 0.25 0.5
runsAsOpenFOAM sloshingTank3D6DoF 1 0.5 0.25 0.5
