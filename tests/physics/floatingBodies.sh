#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# A body the water moves, through OpenFOAM's own rigid-body dynamics: the
# tutorial floatingBox2D (a box of density 500 kg/m^3, 0.2 x 0.1 m, in a
# tank 1 m wide with water 0.3 m deep, dx = 1 cm), released 2 cm above
# where it floats at rest, heaving on its prismatic joint
# (constant/dynamicMeshDict, rigidBodyMotion as interFoam reads it).
#   - The log names the body; its boundary particles move by the joint's
#     q that OpenFOAM's model writes in uniform/rigidBodyMotionState, to
#     round-off, and the tank's stand still.
#   - No fluid particle is ever inside the box; the mass stays exact;
#     sphBodyMotion writes the body's place and velocity of that state.
#   - Archimedes: over its first whole heave (0.35 to 1.25 s, from one
#     lowest place to the next) its mean draft is within 5 % of the draft
#     at which the water it displaces weighs as much as it does (measured
#     -3.2 % at this dx).
#   - The laws, to 0.1 s: 1 and 2 threads, a restart at 0.05 s (the body's
#     state restored from the run's state) and 2 and 3 ranks give the same
#     particles, boundary particles and state, bit for bit (every rank
#     writes the serial run's uniform/rigidBodyMotionState).
#   - Momentum: the box free in the plane (Px, Py, Rz), released swaying
#     at 0.2 m/s (qDot), to 0.5 s: the change of the water's and the body's
#     momentum is gravity's impulse less that of the water's force on the
#     tank's walls (sphWallForce, every step) within 1 % of the body's
#     largest momentum (measured 0.14 %).
#   - The same box by sixDoFRigidBodyMotion (dynamicMeshDict.sixDoF, to
#     0.3 s) heaves as rigidBodyMotion moves it (within 0.1 mm, the
#     boundary particles too); its laws as above (a restart clears
#     OpenFOAM's static first-update flag, so it continues exactly).
#   - OpenFOAM's own floatingObject (3D, a box that sways and pitches)
#     runs unchanged but for constant/sphProperties (dx = 5 cm, 0.2 s):
#     its boundary particles move rigidly, turned and shifted by the
#     joints' q of OpenFOAM's state (to 1e-12), the mass exact.
#   - The symplectic scheme (the body's half-step pose the slerp of its
#     poses at the step's ends): the particles follow OpenFOAM's q, and
#     the laws above.
#   - Bad input: a body whose patch is not a wall, a body with no patch
#     that matches.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 41

box="0.4 0.27 0.6 0.37"

# floatingCase NAME END: the tutorial meshed, its box cut out (topoSet,
# subsetMesh) and its water set, to END, writing every 0.05 s at full
# precision; prints its directory
floatingCase()
{
    local c="$testRunDir/floatingBodies_$1"
    rm -rf "$c"
    mkdir -p "$testRunDir"
    cp -r "$tutorials/floatingBox2D" "$c"
    (
        cd "$c" || exit 1
        rm -rf 0 log.*
        blockMesh > log.blockMesh 2>&1 \
            && topoSet > log.topoSet 2>&1 \
            && subsetMesh -overwrite c0 -patch floatingObject \
                > log.subsetMesh 2>&1 \
            && cp -r 0.orig 0 \
            && setFields > log.setFields 2>&1
    ) || { echo "floatingCase: $1 failed" 1>&2; return 1; }
    setEntry "$c" system/controlDict endTime "$2"
    setEntry "$c" system/controlDict writePrecision 17
    setEntry "$c" system/controlDict functions/bodySPH/writeControl writeTime
    setEntry "$c" system/controlDict functions/bodySPH/writeInterval 1
    echo "$c"
}

# --- The heave, against OpenFOAM's state and Archimedes
heave="$(floatingCase heave 1.25)" || exit 1
if OMP_NUM_THREADS=2 runSolver "$heave"
then
    pass "floatingBox2D runs to 1.25 s"
else
    fail "floatingBox2D runs to 1.25 s" \
        "$(grep -A4 "FOAM FATAL" "$heave/log.sphFoam" | head -n 6)"
fi
checkLog "the log names the body and its patch" \
    "^Floating body floatingObject \(rigidBodyMotion, 1 degrees of freedom in the model\): the boundary particles of 1\(floatingObject\) move with it" \
    "$heave/log.sphFoam"
runChecker "the body follows OpenFOAM's model" \
    "$testLib/checkFloatingBody.py" follows \
    "the body's boundary particles move by the joint's q of OpenFOAM's state, the tank's stand still" \
    "$heave" y $box 1e-12
runChecker "no water in the body" "$testLib/checkFloatingBody.py" inside \
    "no fluid particle inside the box at any written time (more than dx/4 in)" \
    "$heave" y $box 0.0025
runChecker "Archimedes" "$testLib/checkFloatingBody.py" rest \
    "mean draft over its first whole heave" \
    "$heave" y $box 0.1 0.01 1.0 0.35 1.25 0.05
runChecker "mass" "$testLib/checkMassExact.py" "mass exact at every write" \
    "$heave"
runChecker "sphBodyMotion" "$testLib/checkFloatingBody.py" bodyFile \
    "sphBodyMotion writes the body's place and velocity of OpenFOAM's state" \
    "$heave" postProcessing/bodySPH/0/bodyMotion.dat y 0.32 1e-9

# --- Momentum without loss: the box free in the plane (joints Px, Py,
# Rz), released swaying at 0.2 m/s, to 0.5 s; the water's force on the
# tank's walls every step
free="$(floatingCase momentum 0.5)" || exit 1
setEntry "$free" constant/dynamicMeshDict \
    rigidBodyMotionCoeffs/bodies/floatingObject/joint \
    "{ type composite; joints ( { type Px; } { type Py; } { type Rz; } ); }"
setEntry "$free" constant/dynamicMeshDict rigidBodyMotionCoeffs/qDot \
    "(0.2 0 0)"
setEntry "$free" system/controlDict functions/wallForceSPH \
    "{ type sphWallForce; patches (walls); writeControl timeStep; writeInterval 1; }"
OMP_NUM_THREADS=2 check "the free box runs" runSolver "$free"
runChecker "momentum" "$testLib/checkFloatingBody.py" momentum \
    "water and body change their momentum only by gravity and the tank's walls" \
    "$free" postProcessing/wallForceSPH/0/force.dat \
    postProcessing/bodySPH/0/bodyMotion.dat 0.1 0.01 0.01

# --- The same box by sixDoFRigidBodyMotion (the tutorial's
# dynamicMeshDict.sixDoF: its centre on a line along y, its orientation
# fixed), to 0.3 s: the same heave as rigidBodyMotion's, and the laws
sixDoFCase()
{
    local c
    c="$(floatingCase "sixDoF_$1" "$2")" || return 1
    cp "$c/constant/dynamicMeshDict.sixDoF" "$c/constant/dynamicMeshDict"
    echo "$c"
}
six="$(sixDoFCase heave 0.3)" || exit 1
OMP_NUM_THREADS=2 check "sixDoFRigidBodyMotion runs" runSolver "$six"
runChecker "sixDoF against rigidBodyMotion" "$testLib/checkFloatingBody.py" \
    sameHeave \
    "sixDoFRigidBodyMotion heaves the box as rigidBodyMotion does" \
    "$heave" "$six" y 0.32 1e-4
sixOne="$(sixDoFCase threads1 0.1)" || exit 1
OMP_NUM_THREADS=1 check "sixDoF: 1-thread run" runSolver "$sixOne"
sameBitsEverywhere "sixDoF: " "$sixOne" sixDoFCase 0.1 0.05

# --- OpenFOAM's own floatingObject (3D: a box on a joint that sways
# along y and pitches about y, Py and Ry), unchanged but for
# constant/sphProperties (dx = 5 cm), to 0.2 s
fo="$testRunDir/floatingBodies_floatingObject"
rm -rf "$fo"
cp -r "$WM_PROJECT_DIR/tutorials/multiphase/interFoam/RAS/floatingObject" "$fo"
sed 's/^dx .*/dx              0.05;/' \
    "$tutorials/floatingBox2D/constant/sphProperties" \
    > "$fo/constant/sphProperties"
(
    cd "$fo" || exit 1
    blockMesh > log.blockMesh 2>&1 \
        && topoSet > log.topoSet 2>&1 \
        && subsetMesh -overwrite c0 -patch floatingObject \
            > log.subsetMesh 2>&1 \
        && rm -rf 0 && cp -r 0.orig 0 \
        && setFields > log.setFields 2>&1
) || fail "OpenFOAM's floatingObject meshed" "see $fo"
setEntry "$fo" system/controlDict endTime 0.2
setEntry "$fo" system/controlDict writePrecision 17
if OMP_NUM_THREADS=2 runSolver "$fo"
then
    pass "OpenFOAM's floatingObject runs unchanged to 0.2 s"
else
    fail "OpenFOAM's floatingObject runs unchanged to 0.2 s" \
        "$(grep -A4 "FOAM FATAL" "$fo/log.sphFoam" | head -n 6)"
fi
checkLog "floatingObject: the log names the body, its 2 degrees of freedom" \
    "^Floating body floatingObject \(rigidBodyMotion, 2 degrees of freedom" \
    "$fo/log.sphFoam"
runChecker "floatingObject follows OpenFOAM's model" \
    "$testLib/checkFloatingBody.py" swayPitch \
    "floatingObject: its boundary particles turn about y by q[1] and sway by q[0] of OpenFOAM's state, the tank's stand still" \
    "$fo" 0.35 0.35 0.1 0.65 0.55 0.6 0.5 0.45 0.1 1e-12
runChecker "floatingObject: mass" "$testLib/checkMassExact.py" \
    "floatingObject: mass exact at every write" "$fo"

# --- The laws
lawCase() { floatingCase "$1" "$2"; }
one="$(lawCase threads1 0.1)" || exit 1
OMP_NUM_THREADS=1 check "1-thread run" runSolver "$one"
sameBitsEverywhere "floating box: " "$one" lawCase 0.1 0.05
# Every rank holds the body's state that the serial run has
ranks3="$testRunDir/floatingBodies_ranks3"
sameFiles "floating box: 3 ranks: every rank writes the serial run's body state" \
    "$one/0.1/uniform" "$ranks3/processor0/0.1/uniform" 1 rigidBodyMotionState
sameFiles "floating box: 3 ranks: the last rank too" \
    "$one/0.1/uniform" "$ranks3/processor2/0.1/uniform" 1 rigidBodyMotionState

# --- The symplectic scheme: its half step places the body between its
# poses at the step's ends (their slerp)
symplecticCase()
{
    local c
    c="$(floatingCase "symplectic_$1" "$2")" || return 1
    setEntry "$c" constant/sphProperties timeScheme symplectic
    echo "$c"
}
symOne="$(symplecticCase threads1 0.1)" || exit 1
OMP_NUM_THREADS=1 check "symplectic: 1-thread run" runSolver "$symOne"
runChecker "symplectic: the body follows OpenFOAM's model" \
    "$testLib/checkFloatingBody.py" follows \
    "symplectic: the body's boundary particles move by the joint's q" \
    "$symOne" y $box 1e-12
sameBitsEverywhere "symplectic: " "$symOne" symplecticCase 0.1 0.05

# --- Bad input
# badBody NAME ENTRY VALUE PATTERN...: the case with ENTRY of the body's
# dictionary set to VALUE fails naming PATTERN...
badBody()
{
    local name="$1" entry="$2" value="$3" c
    shift 3
    c="$(floatingCase "bad_${name// /_}" 0.01)" || return 1
    setEntry "$c" constant/dynamicMeshDict \
        "rigidBodyMotionCoeffs/bodies/floatingObject/$entry" "$value"
    expectFailure "bad input: $name" "$c" "$@"
}
badBody "body patch not a wall" patches "(atmosphere)" \
    "Body floatingObject: patch atmosphere is not a wall" "dynamicMeshDict"
badBody "body patch not in the mesh" patches "(hull)" \
    "Body floatingObject: no patch matches patches 1(hull)" "floatingObject"
