#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Walls that move as constant/dynamicMeshDict moves the mesh for interFoam
# (OpenFOAM's solidBody motion solver and its motion functions):
# - OpenFOAM's own sloshingTank2D, unchanged but for its length and
#   write interval (dx = 0.5 m, 2 s, writes every 0.5 s): its tank is a
#   patch with movingWallVelocity on U, so a wall; the SDA roll, heave and
#   sway move the boundary particles where moveDynamicMesh moves the mesh
#   (the rigid transformation fitted to its points, to 1e-9 m); no fluid
#   particle leaves the tank; mass exact; 1 and 2 threads, and a restart
#   at 1 s in the middle of the motion, give the same files bit for bit;
#   so do 2 and 3 MPI ranks, the tank moving across their split.
# - Galilean invariance: the hydrostatic tank moving at 0.5 m/s
#   (linearMotion) with its water started at that speed (0/U) stays at
#   rest in the tank (relative speed below 2 % of sqrt(g H)), its wall
#   particles moved by V t; the same with the symplectic scheme and mdbc
#   and the tank moving up and along, where two water gauges read the
#   still depth where the tank is: one fixed in space, one moving with it
#   (fixedLocations false).
# - OpenFOAM's waveMakerPiston (dx = 2 cm, 1 s): the paddle's particles
#   move as moveDynamicMesh moves the paddle's points (its waveMaker
#   condition in 0/pointDisplacement), to 1e-12 m; the floor's layers
#   reach under the paddle drawn back and no particle goes below it; mass
#   exact; its far wall absorbs the waves and stays within dx/4 of its
#   place in the still water of the first second; 1 and 2 threads, a run
#   killed after 0.5 s and restarted, 2 and 3 ranks give the same
#   particles (the absorber's state in them). OpenFOAM's waveMakerFlap (0.5 s):
#   the flap's particles move as moveDynamicMesh moves its points (by
#   their height), to 1e-12 m. A paddle displaced by uniformFixedValue (a
#   sine, forward and then behind its place) and OpenFOAM's
#   waveMakerSolitary: the paddles' particles move as moveDynamicMesh
#   moves their points, to 1e-12 m; so do the four paddles of OpenFOAM's
#   3D waveMakerMultiPaddlePiston (coarser mesh, dx = 4 cm, 0.3 s), with
#   mass exact and no particle below the floor; its far wall absorbs in
#   four paddles and stays within dx/4 of its place in the still water
#   there.
# - Bad input: a motion solver sphFoam cannot follow, a displacement
#   solver without 0/pointDisplacement, a cellZone the mesh has not, an
#   unknown motion function, a waveMaker on a patch that is not a wall, a
#   paddle displaced at the start.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 57

# sloshingCase NAME: OpenFOAM's sloshingTank2D (dx = 0.5 m, 2 s, writes
# every 0.5 s), meshed and set; prints its directory
sloshingCase() { sloshingTankCase "movingWalls_$1" 2 0.5; }

# killedRestart NAME CASE TIME: the case killed after its write at TIME,
# then run on from the last time it wrote to its endTime (the run's first
# endTime stands: the still walls under a displaced one are seeded for it,
# and the sound speed is set for the walls' speed up to it)
killedRestart()
{
    local c="$2"
    OMP_NUM_THREADS=2 killAfterWrite "$c" "$3"
    if grep -qw "^End" "$c/log.sphFoam.killed"
    then
        fail "$1" "the run ended before it was killed"
        return 1
    fi
    setEntry "$c" system/controlDict startFrom latestTime
    OMP_NUM_THREADS=2 runSolver "$c" \
        && grep -q "^Restart from sphCloud at time" "$c/log.sphFoam" \
        || { fail "$1" "second part: $(tail -n 3 "$c/log.sphFoam")"; return 1; }
}

# sameOnRanks NAME MAKECASE PREFIX SERIAL TIME SPLIT [RANKS]: the case
# MAKECASE PREFIX<n> run on n ranks of one thread for each n of RANKS
# ("2 3" unless given; simple, n for N in SPLIT) writes the particles of
# the serial run SERIAL at TIME, bit for bit
sameOnRanks()
{
    local name="$1" make="$2" prefix="$3" serial="$4" time="$5" n par
    for n in ${7:-2 3}
    do
        par="$("$make" "$prefix$n")" || return 1
        cat > "$par/system/decomposeParDict" <<EOF2
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $n;
method          simple;
coeffs          { n ${6//N/$n}; order xyz; }
EOF2
        decomposePar -case "$par" -force > "$par/log.decomposePar" 2>&1
        if OMP_NUM_THREADS=1 runParallel "$par" "$n" \
            && grep -qw "^End" "$par/log.sphFoam"
        then
            runChecker "$name: $n ranks" "$testLib/checkSameParticles.py" \
                "$name: $n ranks give the serial run's particles at $time s" \
                "$serial" "$par" "$time"
        else
            fail "$name: $n ranks give the serial run's particles" \
                "$(grep -A4 "FATAL" "$par/log.sphFoam" | head -n 6)"
        fi
    done
}

# --- OpenFOAM's sloshingTank2D
one="$(sloshingCase threads1)" || exit 1
two="$(sloshingCase threads2)" || exit 1
half="$(sloshingCase restart)" || exit 1
if OMP_NUM_THREADS=1 runSolver "$one"
then
    pass "sloshingTank2D runs (tank of type patch, SDA motion)"
else
    fail "sloshingTank2D runs" "$(grep -A4 "FOAM FATAL" "$one/log.sphFoam" | head -n 6)"
fi
if grep -q "^Wall motion SDA of the mesh (constant/dynamicMeshDict), wall patches 1(walls)" \
    "$one/log.sphFoam"
then
    pass "sloshingTank2D: the log names the motion and the moving walls"
else
    fail "sloshingTank2D: the log names the motion" \
        "$(grep -i "motion" "$one/log.sphFoam" | head -n 3)"
fi

# OpenFOAM's own motion solver moves the mesh of the same case
mesh="$(movedMeshCase "$one" movingWalls_moveDynamicMesh)"
runChecker "sloshingTank2D: particles follow OpenFOAM" \
    "$testLib/checkMovingWalls.py" rigid \
    "sloshingTank2D: boundary particles where OpenFOAM's moveDynamicMesh puts the walls" \
    "$one" "$mesh" 1e-9
runChecker "sloshingTank2D: inside" "$testLib/checkMovingWalls.py" inside \
    "sloshingTank2D: no fluid particle outside the moving tank" \
    "$one" "$mesh" 0
runChecker "sloshingTank2D: mass" "$testLib/checkMassExact.py" \
    "sloshingTank2D: mass exact at every write" "$one"
if grep -q "^Lost " "$one/log.sphFoam"
then
    fail "sloshingTank2D: no particle lost" "$(grep "^Lost " "$one/log.sphFoam" | head -n 2)"
else
    pass "sloshingTank2D: no particle lost"
fi

OMP_NUM_THREADS=2 check "sloshingTank2D on 2 threads" runSolver "$two"
sameResults "sloshingTank2D: 1 and 2 threads give the same files" \
    "$one" "$two" 2 10
# (killed: the sound speed is set at the start for the walls' speed up to
# endTime, which a first half to 1 s would change)
if killedRestart "sloshingTank2D: restart" "$half" 1
then
    sameResults "sloshingTank2D: killed after 1 s and restarted, equals the uninterrupted run" \
        "$one" "$half" 2 10
else
    fail "sloshingTank2D: killed after 1 s and restarted, equals the uninterrupted run" "run failed"
fi

# In parallel: 2 and 3 ranks (the tank moving across the split along y)
# write the serial run's particles, bit for bit
sameOnRanks "sloshingTank2D" sloshingCase ranks "$one" 2 "(1 N 1)"

# --- Galilean invariance: a tank and its water moving at 0.5 m/s
comovingCase()
{
    local c
    c="$(prepareCase "$tutorials/hydrostaticTank" "movingWalls_$1")" || return 1
    cat > "$c/constant/dynamicMeshDict" <<'EOF'
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      dynamicMeshDict;
}
dynamicFvMesh   dynamicMotionSolverFvMesh;
motionSolver    solidBody;
solidBodyMotionFunction linearMotion;
velocity        (0.5 0 0);
EOF
    setEntry "$c" 0/U internalField "uniform (0.5 0 0)"
    setEntry "$c" system/controlDict endTime 1
    echo "$c"
}
comoving="$(comovingCase linear)" || exit 1
if runSolver "$comoving"
then
    pass "moving tank runs"
else
    fail "moving tank runs" "$(grep -A4 "FOAM FATAL" "$comoving/log.sphFoam" | head -n 6)"
fi
runChecker "moving tank" "$testLib/checkMovingWalls.py" comoving \
    "moving tank" "$comoving" 0.5 0 0 0.3 0.02
# The same with the symplectic scheme and mdbc, the tank moving up and
# along at (0.2 0.1 0) m/s; two water gauges at (0.25 0.35): one fixed in
# space (its line cut by the tank where it is), one moving with the tank
comovingMdbc="$(comovingCase symplecticMdbc)" || exit 1
setEntry "$comovingMdbc" constant/sphProperties timeScheme symplectic
setEntry "$comovingMdbc" constant/sphProperties boundary mdbc
setEntry "$comovingMdbc" constant/dynamicMeshDict velocity "(0.2 0.1 0)"
setEntry "$comovingMdbc" 0/U internalField "uniform (0.2 0.1 0)"
cat >> "$comovingMdbc/system/controlDict" <<'EOF'
functions
{
    gaugeFixed
    {
        type            sphInterfaceHeight;
        libs            ("libsphFunctionObjects.so");
        locations       ((0.25 0.35 0.005));
        writeControl    writeTime;
    }
    gaugeMoving
    {
        $gaugeFixed;
        fixedLocations  false;
    }
}
EOF
if runSolver "$comovingMdbc"
then
    pass "moving tank runs (symplectic, mdbc)"
else
    fail "moving tank runs (symplectic, mdbc)" "$(grep -A4 "FOAM FATAL" "$comovingMdbc/log.sphFoam" | head -n 6)"
fi
runChecker "moving tank, symplectic, mdbc" "$testLib/checkMovingWalls.py" \
    comoving "moving tank (symplectic, mdbc)" "$comovingMdbc" 0.2 0.1 0 0.3 0.02
runChecker "water gauges in a moving tank" "$testLib/checkMovingWalls.py" \
    gauges "water gauges in the moving tank" "$comovingMdbc" 0.2 0.1 0 \
    0.25 0.35 0.3 0.01

# --- OpenFOAM's waveMakerPiston: the paddle (a patch with
# movingWallVelocity on U) moves as its waveMaker condition in
# 0/pointDisplacement moves its points, to round-off; the flume's far end
# (waveVelocity with shallowWaterAbsorption in constant/waveProperties) is
# a wall
# pistonCase NAME [CASE]: OpenFOAM's waveMakerPiston (or another of its
# waves tutorials), 1 s at dx = 2 cm, meshed and set; prints its directory
# wavesMovedMesh CASE NAME: a copy of a waves case run through OpenFOAM's
# moveDynamicMesh (its wave models loaded); prints its directory
wavesMovedMesh()
{
    # (the patch's points are set by its condition at each time: large
    # steps of the mesh's own solver put them where small ones do)
    movedMeshCase "$1" "movingWalls_$2" libs "(waveModels)" deltaT 0.05
}

pistonCase()
{
    local c="$testRunDir/movingWalls_$1"
    rm -rf "$c"
    cp -r "$WM_PROJECT_DIR/tutorials/multiphase/interFoam/laminar/waves/${2:-waveMakerPiston}" "$c"
    cp "$tutorials/sloshingTank2D/constant/sphProperties" "$c/constant/"
    setEntry "$c" constant/sphProperties dx 0.02
    setEntry "$c" system/controlDict endTime 1
    setEntry "$c" system/controlDict writeInterval 0.25
    (
        cd "$c" || exit 1
        cp -r 0.orig 0
        blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1
    ) || { echo "pistonCase: $1 failed" 1>&2; return 1; }
    echo "$c"
}
# runsDisplaced NAME CASE PATCH CONDITION: sphFoam runs CASE, its log
# saying that wall PATCH moves as its CONDITION in pointDisplacement does
runsDisplaced()
{
    if runSolver "$2" \
        && grep -q "^Wall patch $3 moves as its $4 condition" "$2/log.sphFoam"
    then
        pass "$1"
    else
        fail "$1" "$(grep -A4 "FATAL" "$2/log.sphFoam" | head -n 6)"
    fi
}
piston="$(pistonCase waveMakerPiston)" || exit 1
OMP_NUM_THREADS=1 runsDisplaced \
    "waveMakerPiston runs, the paddle moved by its waveMaker condition" \
    "$piston" leftwall waveMaker
runChecker "waveMakerPiston: mass" "$testLib/checkMassExact.py" \
    "waveMakerPiston: mass exact at every write" "$piston"
if grep -q "wall patch leftwall goes back up to 0.0166" "$piston/log.sphFoam"
then
    pass "waveMakerPiston: the floor is seeded under the paddle drawn back"
else
    fail "waveMakerPiston: the floor is seeded under the paddle drawn back" \
        "$(grep -m1 "goes back" "$piston/log.sphFoam")"
fi
runChecker "waveMakerPiston: inside" "$testLib/checkMovingWalls.py" above \
    "waveMakerPiston: no fluid particle below the floor" "$piston" 2 0
# The flume's far wall absorbs the waves (waveVelocity with
# shallowWaterAbsorption): in the still water it sees in the first second
# it stays within dx/4 of its place
checkLog "waveMakerPiston: the far wall absorbs the waves" \
    "^Wall patch rightwall absorbs the waves" "$piston/log.sphFoam"
runChecker "waveMakerPiston: absorber" "$testLib/checkMovingWalls.py" \
    absorber "waveMakerPiston: the absorbing wall does not drift in still water" \
    "$piston" rightwall 0.005
# The laws with a displaced wall: 2 threads, a run killed in the middle of
# the paddle's stroke and restarted, 2 and 3 ranks (the flume split along
# it)
pistonTwo="$(pistonCase waveMakerPistonThreads2)" || exit 1
OMP_NUM_THREADS=2 check "waveMakerPiston on 2 threads" runSolver "$pistonTwo"
sameResults "waveMakerPiston: 1 and 2 threads give the same files" \
    "$piston" "$pistonTwo" 1 10
pistonHalf="$(pistonCase waveMakerPistonRestart)" || exit 1
if killedRestart "waveMakerPiston: restart" "$pistonHalf" 0.5
then
    sameResults "waveMakerPiston: killed after 0.5 s and restarted, equals the uninterrupted run" \
        "$piston" "$pistonHalf" 1 10
else
    fail "waveMakerPiston: killed after 0.5 s and restarted, equals the uninterrupted run" "run failed"
fi
sameOnRanks "waveMakerPiston" pistonCase waveMakerPistonRanks "$piston" 1 "(N 1 1)"
pistonMesh="$(wavesMovedMesh "$piston" waveMakerPistonMesh)"
runChecker "waveMakerPiston: paddle" "$testLib/checkMovingWalls.py" \
    displaced "waveMakerPiston: paddle particles moved as moveDynamicMesh moves the paddle" \
    "$piston" "$pistonMesh" 0 0 1e-12

# --- OpenFOAM's waveMakerFlap (0.5 s), its waveMaker made second order:
# the flap's particles move as moveDynamicMesh moves its points, by their
# height
flap="$(pistonCase waveMakerFlap waveMakerFlap)" || exit 1
setEntry "$flap" system/controlDict endTime 0.5
setEntry "$flap" 0/pointDisplacement boundaryField/leftwall/secondOrder true
runsDisplaced "waveMakerFlap (second order) runs, the flap moved by its waveMaker condition" \
    "$flap" leftwall waveMaker
flapMesh="$(wavesMovedMesh "$flap" waveMakerFlapMesh)"
runChecker "waveMakerFlap: flap" "$testLib/checkMovingWalls.py" \
    displaced "waveMakerFlap: flap particles moved as moveDynamicMesh moves the flap" \
    "$flap" "$flapMesh" 0 0 1e-12
runChecker "waveMakerFlap: inside" "$testLib/checkMovingWalls.py" above \
    "waveMakerFlap: no fluid particle below the floor" "$flap" 2 0

# --- A paddle displaced by uniformFixedValue (OpenFOAM's sine Function1,
# forward and then drawn back behind its place: 0.75 s) and OpenFOAM's
# waveMakerSolitary (0.75 s): the paddles' particles move as
# moveDynamicMesh moves their points (the solitary paddle from 0.25 s on:
# its condition has it 1.6e-4 m out at the first time already, where
# moveDynamicMesh has the mesh at rest)
sine="$(pistonCase waveMakerPistonSine)" || exit 1
setEntry "$sine" system/controlDict endTime 0.75
sinePaddle="{ type uniformFixedValue; uniformValue sine; uniformValueCoeffs { frequency 1; amplitude 0.03; scale (1 0 0); level (0 0 0); } value uniform (0 0 0); }"
setEntry "$sine" 0/pointDisplacement boundaryField/leftwall "$sinePaddle"
runsDisplaced "uniformFixedValue paddle runs, moved by its condition" \
    "$sine" leftwall uniformFixedValue
sineMesh="$(wavesMovedMesh "$sine" waveMakerPistonSineMesh)"
runChecker "uniformFixedValue paddle" "$testLib/checkMovingWalls.py" \
    displaced "uniformFixedValue paddle: its particles moved as moveDynamicMesh moves it" \
    "$sine" "$sineMesh" 0 0 1e-12
runChecker "uniformFixedValue paddle: inside" "$testLib/checkMovingWalls.py" \
    above "uniformFixedValue paddle: no fluid particle below the floor" \
    "$sine" 2 0
# Stopped by OpenFOAM's signal in the middle of the stroke and continued
# on 2 threads, it ends as the run on one
sineCase()
{
    local c
    c="$(pistonCase "$1")" || return 1
    setEntry "$c" system/controlDict endTime 0.75
    setEntry "$c" 0/pointDisplacement boundaryField/leftwall "$sinePaddle"
    echo "$c"
}
sineSignalled="$(sineCase waveMakerPistonSineSignalled)" || exit 1
if signalStop "uniformFixedValue paddle" "$sineSignalled" 0.25 0.75
then
    sameResults "uniformFixedValue paddle: signalled, continued on 2 threads, equals the run on 1" \
        "$sine" "$sineSignalled" 0.75 10
else
    fail "uniformFixedValue paddle: signalled, continued on 2 threads, equals the run on 1" "run failed"
fi

solitary="$(pistonCase waveMakerSolitary waveMakerSolitary)" || exit 1
setEntry "$solitary" system/controlDict endTime 0.75
runsDisplaced \
    "waveMakerSolitary runs, the paddle moved by its waveMaker condition" \
    "$solitary" inlet waveMaker
solitaryMesh="$(wavesMovedMesh "$solitary" waveMakerSolitaryMesh)"
runChecker "waveMakerSolitary: paddle" "$testLib/checkMovingWalls.py" \
    displaced "waveMakerSolitary: paddle particles moved as moveDynamicMesh moves the paddle" \
    "$solitary" "$solitaryMesh" 0 0 1e-12 - 0.25
solitaryCase()
{
    local c
    c="$(pistonCase "$1" waveMakerSolitary)" || return 1
    setEntry "$c" system/controlDict endTime 0.75
    echo "$c"
}
sameOnRanks "waveMakerSolitary" solitaryCase waveMakerSolitaryRanks \
    "$solitary" 0.75 "(N 1 1)" 2

# --- OpenFOAM's waveMakerMultiPaddlePiston (3D: four pistons side by side
# making waves at 45 degrees, the far wall absorbing them in four paddles
# too), its mesh coarsened to 50 x 8 x 35 cells a block, 0.3 s at
# dx = 4 cm: each paddle's particles move as moveDynamicMesh moves its
# points (along y, across the paddles); the far wall's paddles stay
# within dx/4 of their place in the still water there
multiPaddleCase()
{
    local c="$testRunDir/movingWalls_$1"
    rm -rf "$c"
    cp -r "$WM_PROJECT_DIR/tutorials/multiphase/interFoam/laminar/waves/waveMakerMultiPaddlePiston" "$c"
    cp "$tutorials/sloshingTank2D/constant/sphProperties" "$c/constant/"
    setEntry "$c" constant/sphProperties dx 0.04
    setEntry "$c" system/controlDict endTime 0.3
    setEntry "$c" system/controlDict writeInterval 0.15
    sed -i 's/(100 16 140)/(50 8 35)/' "$c/system/blockMeshDict"
    (
        cd "$c" || exit 1
        cp -r 0.orig 0
        blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1
    ) || { echo "multiPaddleCase: $1 failed" 1>&2; return 1; }
    echo "$c"
}
multi="$(multiPaddleCase waveMakerMultiPaddlePiston)" || exit 1
OMP_NUM_THREADS=2 runsDisplaced \
    "waveMakerMultiPaddlePiston (3D) runs, the paddles moved by their waveMaker condition" \
    "$multi" leftwall waveMaker
multiMesh="$(wavesMovedMesh "$multi" waveMakerMultiPaddlePistonMesh)"
runChecker "waveMakerMultiPaddlePiston: paddles" "$testLib/checkMovingWalls.py" \
    displaced "waveMakerMultiPaddlePiston: paddle particles moved as moveDynamicMesh moves the paddles" \
    "$multi" "$multiMesh" 0 0 1e-12 1
runChecker "waveMakerMultiPaddlePiston: mass" "$testLib/checkMassExact.py" \
    "waveMakerMultiPaddlePiston: mass exact at every write" "$multi"
runChecker "waveMakerMultiPaddlePiston: inside" "$testLib/checkMovingWalls.py" \
    above "waveMakerMultiPaddlePiston: no fluid particle below the floor" \
    "$multi" 2 0
checkLog "waveMakerMultiPaddlePiston: the far wall absorbs in four paddles" \
    "in 4 paddles side by side along it" "$multi/log.sphFoam"
runChecker "waveMakerMultiPaddlePiston: absorber" "$testLib/checkMovingWalls.py" \
    absorber "waveMakerMultiPaddlePiston: the absorbing wall's paddles do not drift in still water" \
    "$multi" rightwall 0.01
# The laws in 3D: 2 ranks of one thread (the flume split across the
# paddles) and a run killed after 0.15 s and restarted give the 2-thread
# run's particles
sameOnRanks "waveMakerMultiPaddlePiston" multiPaddleCase \
    waveMakerMultiPaddlePistonRanks "$multi" 0.3 "(1 N 1)" 2
multiHalf="$(multiPaddleCase waveMakerMultiPaddlePistonRestart)" || exit 1
if killedRestart "waveMakerMultiPaddlePiston: restart" "$multiHalf" 0.15
then
    sameResults "waveMakerMultiPaddlePiston: killed after 0.15 s and restarted, equals the uninterrupted run" \
        "$multi" "$multiHalf" 0.3 10
else
    fail "waveMakerMultiPaddlePiston: killed after 0.15 s and restarted, equals the uninterrupted run" "run failed"
fi

# --- Bad input
badMotion()
{
    local name="$1" entry="$2" value="$3" c
    shift 3
    c="$testRunDir/movingWalls_bad_${name// /_}"
    rm -rf "$c"
    cp -r "$comoving" "$c"
    rm -rf "$c"/[1-9]* "$c"/0.[0-9]*
    setEntry "$c" constant/dynamicMeshDict "$entry" "$value"
    expectFailure "bad input: $name" "$c" "$@"
}
badMotion "motion solver sphFoam cannot follow" motionSolver \
    velocityLaplacian "motionSolver velocityLaplacian" \
    "dynamicMeshDict" "solidBody" "displacementLaplacian"
badMotion "displacement solver without pointDisplacement" motionSolver \
    displacementLaplacian "pointDisplacement" "which the case does not have"
badMotion "cellZone not in the mesh" cellZone tank \
    "cellZone tank is not in the mesh" "dynamicMeshDict"
badMotion "unknown motion function" solidBodyMotionFunction wobble \
    "Unknown solidBodyMotionFunction type wobble" "linearMotion" "SDA"
# badDisplacement NAME FILE ENTRY VALUE PATTERN...: the waveMakerPiston
# case with ENTRY of FILE set to VALUE fails naming PATTERN...
badDisplacement()
{
    local name="$1" file="$2" entry="$3" value="$4" c
    shift 4
    c="$testRunDir/movingWalls_bad_${name// /_}"
    rm -rf "$c"
    cp -r "$piston" "$c"
    rm -rf "$c"/[1-9]* "$c"/0.[0-9]* "$c/0/lagrangian" "$c/0/uniform"
    setEntry "$c" "$file" "$entry" "$value"
    expectFailure "bad input: $name" "$c" "$@"
}
badDisplacement "waveMaker on a patch that is not a wall" 0/U \
    boundaryField/leftwall "{ type zeroGradient; }" \
    "waveMaker on patch leftwall" "pointDisplacement" "which is not a wall"
badDisplacement "paddle displaced at the start" 0/pointDisplacement \
    boundaryField/leftwall \
    "{ type uniformFixedValue; uniformValue constant (0.1 0 0); value uniform (0 0 0); }" \
    "moves the walls by up to 0.1 m at the start time 0" "dynamicMeshDict"
