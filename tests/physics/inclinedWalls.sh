#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Walls that are not along the seeding lattice, in 2D: still water 0.4 m
# deep at dx = 1 cm (the still-water test's physics: fourtakas, mdbc,
# interior kernel gradient correction, Shepard) in a tank whose right wall
# is a 30-degree slope, and in one whose right wall is a circular arc
# (blockMesh arc edges) turning into its tangent, for 1 s (the arc 2 s: at 1
# s its water still moves at 1.3 % of sqrt(g H); in 3D 0.5 s). The boundary
# particles behind that wall lie in layers along its normal, dx apart along
# it; the fluid next to it is packed before the run; every probe, on the
# inclined and curved walls too, within 2 % of rho g (H - y) from t = 0.5 s
# (4 % on the arc); no particle leaks; the mass stays exact; the water stays
# at rest (below 1 % of sqrt(g H)). The slope tank in 3D (0.1 m wide, dx = 2
# cm): the slope a plane of surface particles, the same checks where the
# water above a probe is at least 10 dx deep, from t = 0.3 s (it settles
# sooner at its coarser dx: the probes are within 1.6 % from then on, as
# they are from 0.5 s in a run to 1 s). Laws on the slope, to 0.1 s: 1
# and 2 threads, a restart and 2 MPI ranks give the same particles bit for
# bit; in 3D the same to 0.04 s.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 39

# tankCase NAME VERTICES EDGES BLOCKS WALLPROBES INSIDEPROBES END
# [BOUNDARY]: the still-water case with its mesh and probes replaced;
# prints its directory
tankCase()
{
    local src="$testRunDir/$1.source" case
    rm -rf "$src"
    mkdir -p "$testRunDir"
    cp -r "$SPHFOAM_PROJECT_DIR/tests/cases/stillWater" "$src"
    setEntry "$src" system/blockMeshDict vertices "$2"
    setEntry "$src" system/blockMeshDict edges "$3"
    setEntry "$src" system/blockMeshDict blocks "$4"
    [ -z "$8" ] || setEntry "$src" system/blockMeshDict boundary "$8"
    setEntry "$src" system/setFieldsDict regions \
        "(boxToCell { box (0 0 -1) (2 0.4 1); fieldValues (volScalarFieldValue alpha.water 1); })"
    setEntry "$src" system/controlDict functions/wallProbes/probeLocations "$5"
    setEntry "$src" system/controlDict functions/insideProbes/probeLocations "$6"
    setEntry "$src" system/controlDict endTime "$7"
    case="$(prepareCase "$src" "$1")" || return 1
    rm -rf "$src"
    echo "$case"
}

slopeVertices="((0 0 0) (0.3 0 0) (1.339230485 0.6 0) (0 0.6 0)
    (0 0 0.01) (0.3 0 0.01) (1.339230485 0.6 0.01) (0 0.6 0.01))"
# Left wall, floor, slope at y = 0.1, 0.2, 0.3 (x = 0.3 + y sqrt 3)
slopeWallProbes="((0 0.1 0.005) (0 0.3 0.005) (0.1 0 0.005) (0.2 0 0.005)
    (0.473205 0.1 0.005) (0.646410 0.2 0.005) (0.819615 0.3 0.005))"
insideProbes="((0.25 0.05 0.005) (0.25 0.2 0.005) (0.25 0.3 0.005)
    (0.5 0.2 0.005) (0.6 0.3 0.005))"

slopeBlocks="(hex (0 1 2 3 4 5 6 7) (72 60 1) simpleGrading (1 1 1))"

# A circle around (0.3, 0.6) of radius 0.6 from the floor's end up to
# y = 0.3 (60 degrees round), then its tangent up to y = 0.6: two blocks,
# so that the rows of cells above y = 0.3 are level and setFields puts a
# level surface at y = 0.4; probes on the arc at y = 0.1 and 0.2, at the
# joint and on the straight part at y = 0.35
arcVertices="((0 0 0) (0.3 0 0) (0.819615242 0.3 0) (0 0.3 0)
    (0 0 0.01) (0.3 0 0.01) (0.819615242 0.3 0.01) (0 0.3 0.01)
    (0.992820323 0.6 0) (0 0.6 0) (0.992820323 0.6 0.01) (0 0.6 0.01))"
arcEdges="(arc 1 2 (0.6 0.080384758 0) arc 5 6 (0.6 0.080384758 0.01))"
arcBlocks="(hex (0 1 2 3 4 5 6 7) (60 30 1) simpleGrading (1 1 1)
    hex (3 2 8 9 7 6 10 11) (60 30 1) simpleGrading (1 1 1))"
arcWallProbes="((0 0.1 0.005) (0 0.3 0.005) (0.1 0 0.005) (0.2 0 0.005)
    (0.631662 0.1 0.005) (0.747214 0.2 0.005) (0.819615 0.3 0.005)
    (0.848483 0.35 0.005))"
arcBoundary="(walls { type wall; faces ((0 4 7 3) (3 7 11 9) (0 1 5 4)
        (1 2 6 5) (2 8 10 6)); }
    atmosphere { type patch; faces ((9 11 10 8)); }
    frontAndBack { type empty; faces ((0 3 2 1) (3 9 8 2) (4 5 6 7)
        (7 6 10 11)); })"

# stillTank NAME GEOMETRY...: run to its end and check it
stillTank()
{
    local name="$1" case="$2"
    shift 2
    if ! runSolver "$case"
    then
        fail "$name runs" "$(tail -n 5 "$case/log.sphFoam")"
        return
    fi
    pass "$name runs"
    # Every particle is inside at t = 0: each is written in the cell that
    # holds it (the cell search walks the skewed cells along the wall)
    if grep -q "^Writing sphCloud at time 0: .*just outside" "$case/log.sphFoam"
    then
        fail "$name: every particle written in its own cell at t = 0" \
            "$(grep "^Writing sphCloud at time 0:" "$case/log.sphFoam")"
    else
        pass "$name: every particle written in its own cell at t = 0"
    fi
    if grep -q "^Boundary particles along inclined or curved walls: [1-9]" \
            "$case/log.sphFoam" \
        && grep -q "^Packed [1-9][0-9]* fluid particles" "$case/log.sphFoam"
    then
        pass "$name: boundary particles along the wall, fluid packed ($(
            grep -o "h |grad C| from .*" "$case/log.sphFoam"))"
    else
        fail "$name: boundary particles along the wall, fluid packed" \
            "$(grep -i "along\|packed" "$case/log.sphFoam")"
    fi
    runChecker "$name" "$testLib/checkInclinedTank.py" "$case" \
        --depth 0.4 --from 0.5 --tol 0.02 "$@"
    runChecker "$name: mass" "$testLib/checkMassExact.py" \
        "$name: mass exact at every write" "$case"
}

slope="$(tankCase slopeTank "$slopeVertices" "()" "$slopeBlocks" \
    "$slopeWallProbes" "$insideProbes" 1)" || exit 1
stillTank "slope tank" "$slope" --dx 0.01 --slope 0.3 30
arc="$(tankCase arcTank "$arcVertices" "$arcEdges" "$arcBlocks" \
    "$arcWallProbes" "$insideProbes" 2 "$arcBoundary")" || exit 1
# The arc's wall probes within 4 %: where the packed fluid meets the
# lattice it rearranges for seconds (below 1 % of sqrt(g H) by 2 s)
stillTank "curved tank" "$arc" --dx 0.01 --arc 0.3 0.6 0.6 0.3 --wallTol 0.04

# The slope tank in 3D: its section extruded 0.1 m between two more walls,
# at dx = 2 cm (the slope a plane of surface particles whose rows along z
# are the lattice's); probes mid-width, where the water above is at least
# 10 dx deep (nearer the surface the error of the coarse free surface is
# the same inside the water as on the walls)
slope3DVertices="((0 0 0) (0.3 0 0) (1.339230485 0.6 0) (0 0.6 0)
    (0 0 0.1) (0.3 0 0.1) (1.339230485 0.6 0.1) (0 0.6 0.1))"
slope3DBoundary="(walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4)
        (0 3 2 1) (4 5 6 7)); }
    atmosphere { type patch; faces ((3 7 6 2)); })"
slope3DWallProbes="((0 0.1 0.05) (0 0.2 0.05) (0.1 0 0.05) (0.2 0 0.05)
    (0.386603 0.05 0.05) (0.473205 0.1 0.05) (0.646410 0.2 0.05))"
slope3DInsideProbes="((0.25 0.05 0.05) (0.25 0.2 0.05) (0.45 0.15 0.05)
    (0.5 0.2 0.05))"
slope3DBlocks="(hex (0 1 2 3 4 5 6 7) (36 30 5) simpleGrading (1 1 1))"
slope3D="$(tankCase slopeTank3D "$slope3DVertices" "()" "$slope3DBlocks" \
    "$slope3DWallProbes" "$slope3DInsideProbes" 0.5 "$slope3DBoundary")" \
    || exit 1
setEntry "$slope3D" constant/sphProperties dx 0.02
stillTank "3D slope tank" "$slope3D" --dx 0.02 --layers 4 --width 0.1 \
    --slope 0.3 30 --from 0.3

# The laws, with surface particles and packing: threads, restart, ranks.
# lawCase NAME END INTERVAL [3D]: the slope tank (in 3D with a fourth
# argument) to END, written every INTERVAL
lawCase()
{
    local case
    if [ -n "$4" ]
    then
        case="$(tankCase "$1" "$slope3DVertices" "()" "$slope3DBlocks" \
            "$slope3DWallProbes" "$slope3DInsideProbes" "$2" \
            "$slope3DBoundary")" || return 1
        setEntry "$case" constant/sphProperties dx 0.02
    else
        case="$(tankCase "$1" "$slopeVertices" "()" "$slopeBlocks" \
            "$slopeWallProbes" "$insideProbes" "$2")" || return 1
    fi
    setEntry "$case" system/controlDict writeInterval "$3"
    setEntry "$case" system/controlDict writePrecision 17
    echo "$case"
}
# sameAt NAME CASE1 CASE2 TIME: the restart files at TIME the same
sameAt()
{
    sameFiles "$1" "$2/$4" "$3/$4" 10 \
        $(cd "$2/$4" && ls -d lagrangian/sphCloud/* uniform/sphBoundary/* \
            uniform/sphState)
}
# laws NAME END INTERVAL [3D]: 1 and 2 threads give the same files, a
# restart at INTERVAL the uninterrupted run's, 2 ranks (split across the
# slope) the same particles
laws()
{
    local tag="slope$4" serial two restarted ranks
    serial="$(lawCase "${tag}Threads1" "$2" "$3" $4)" || return 1
    two="$(lawCase "${tag}Threads2" "$2" "$3" $4)" || return 1
    OMP_NUM_THREADS=1 runSolver "$serial"
    OMP_NUM_THREADS=2 runSolver "$two"
    sameAt "$1: 1 and 2 threads give identical files" "$serial" "$two" "$2"
    restarted="$(lawCase "${tag}Restart" "$3" "$3" $4)" || return 1
    runSolver "$restarted"
    setEntry "$restarted" system/controlDict startFrom latestTime
    setEntry "$restarted" system/controlDict endTime "$2"
    runSolver "$restarted"
    sameAt "$1: a restart at $3 s equals the uninterrupted run" \
        "$serial" "$restarted" "$2"
    ranks="$(lawCase "${tag}Ranks2" "$2" "$3" $4)" || return 1
    decompose "$ranks" simple 2
    OMP_NUM_THREADS=1 runParallel "$ranks" 2
    runChecker "$1 on 2 ranks" "$testLib/checkSameParticles.py" \
        "$1: 2 ranks (split across the slope) equal the serial run" \
        "$serial" "$ranks" "$2"
}
laws "slope tank" 0.1 0.05 || exit 1

# The 3D slope's plane (each rank gathers every rank's wall faces, so its
# surface particles are the serial run's), to 0.04 s
laws "3D slope tank" 0.04 0.02 3D || exit 1
