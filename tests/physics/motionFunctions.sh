#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Every solidBodyMotionFunction of OpenFOAM v1912 that is a function of
# time, and the two ways its motion solvers move part of a mesh, on
# OpenFOAM's own sloshingTank2D (dx = 0.5 m, 1 s, written every 0.5 s)
# with its dynamicMeshDict replaced: rotatingMotion, axisRotationMotion,
# oscillatingLinearMotion, oscillatingRotatingMotion, multiMotion (the
# pair of functions of OpenFOAM's testTubeMixer), tabulated6DoFMotion (a
# table in the format of OpenFOAM's sloshingTank3D6DoF), solidBody on a
# cellZone and multiSolidBodyMotionSolver (the zone holding the tank).
# (linearMotion and SDA: movingWalls.sh.) For each: the boundary particles
# are where OpenFOAM's moveDynamicMesh puts the walls at every write (the
# rigid transformation fitted to its points, to 1e-9 m), and no fluid
# particle leaves the tank. drivenLinearMotion, which adds up a velocity
# another solver writes, stops the run with an error naming it.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 27

# motionCase NAME MOTION: the tank with MOTION (dictionary entries) as its
# constant/dynamicMeshDict; prints its directory
motionCase()
{
    local c
    c="$(sloshingTankCase "motionFunctions_$1" 1 0.5)" || return 1
    cat > "$c/constant/dynamicMeshDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh   dynamicMotionSolverFvMesh;
$2
EOF
    echo "$c"
}

# followsOpenFOAM NAME CASE: sphFoam runs CASE, its walls where OpenFOAM's
# moveDynamicMesh moves them, its water in the tank (3 checks)
followsOpenFOAM()
{
    local name="$1" c="$2" mesh
    if OMP_NUM_THREADS=2 runSolver "$c" && grep -qw "^End" "$c/log.sphFoam"
    then
        pass "$name: sphFoam runs"
    else
        fail "$name: sphFoam runs" "$(grep -A4 "FATAL" "$c/log.sphFoam" | head -n 6)"
        fail "$name: boundary particles where moveDynamicMesh puts the walls" "no run"
        fail "$name: no fluid particle outside the moving tank" "no run"
        return
    fi
    mesh="$(movedMeshCase "$c" "$(basename "$c")Mesh")"
    runChecker "$name: walls" "$testLib/checkMovingWalls.py" rigid \
        "$name: boundary particles where moveDynamicMesh puts the walls" \
        "$c" "$mesh" 1e-9
    runChecker "$name: inside" "$testLib/checkMovingWalls.py" inside \
        "$name: no fluid particle outside the moving tank" "$c" "$mesh" 0
}

c="$(motionCase rotating "motionSolver solidBody;
solidBodyMotionFunction rotatingMotion;
origin (0 0 0); axis (1 0 0); omega 0.4;")" || exit 1
followsOpenFOAM "rotatingMotion" "$c"

c="$(motionCase axisRotation "motionSolver solidBody;
solidBodyMotionFunction axisRotationMotion;
origin (0 0 2); radialVelocity (20 0 0);")" || exit 1
followsOpenFOAM "axisRotationMotion" "$c"

c="$(motionCase oscillatingLinear "motionSolver solidBody;
solidBodyMotionFunction oscillatingLinearMotion;
amplitude (0 1 0.5); omega 2;")" || exit 1
followsOpenFOAM "oscillatingLinearMotion" "$c"

c="$(motionCase oscillatingRotating "motionSolver solidBody;
solidBodyMotionFunction oscillatingRotatingMotion;
origin (0 0 0); amplitude (10 0 0); omega 1.5;")" || exit 1
followsOpenFOAM "oscillatingRotatingMotion" "$c"

c="$(motionCase multi "motionSolver solidBody;
solidBodyMotionFunction multiMotion;
rotatingTable
{
    solidBodyMotionFunction rotatingMotion;
    rotatingMotionCoeffs { origin (0 5 0); axis (1 0 0); omega 0.2; }
}
rotatingBox
{
    solidBodyMotionFunction oscillatingRotatingMotion;
    oscillatingRotatingMotionCoeffs { origin (0 0 0); omega 1.5; amplitude (8 0 0); }
}")" || exit 1
followsOpenFOAM "multiMotion" "$c"

# A table of time, translation and rotation in degrees, as the sloshing
# tanks' gen6DoF writes it
c="$(motionCase tabulated6DoF "motionSolver solidBody;
solidBodyMotionFunction tabulated6DoFMotion;
CofG (0 0 0);
timeDataFileName \"<constant>/6DoF.dat\";")" || exit 1
python3 - "$c/constant/6DoF.dat" <<'EOF'
import math, sys
rows = []
for k in range(41):
    t = 0.05 * k
    rows.append("(%.17g ((%.17g %.17g %.17g) (%.17g %.17g %.17g)))" % (
        t, 0, 2 * math.sin(2 * t), 0.5 * math.sin(3 * t),
        12 * math.sin(1.5 * t), 0, 0))
with open(sys.argv[1], "w") as f:
    f.write("%d\n(\n%s\n)\n" % (len(rows), "\n".join(rows)))
EOF
followsOpenFOAM "tabulated6DoFMotion" "$c"

# tankZone CASE: the cellZone tank, every cell of the mesh (topoSet)
tankZone()
{
    cat > "$1/system/topoSetDict" <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }
actions
(
    {
        name    tank;
        type    cellZoneSet;
        action  new;
        source  boxToCell;
        sourceInfo { box (-10 -30 -20) (10 30 30); }
    }
);
EOF
    (cd "$1" && topoSet > log.topoSet 2>&1)
}
c="$(motionCase zone "motionSolver solidBody;
cellZone tank;
solidBodyMotionFunction rotatingMotion;
origin (0 0 0); axis (1 0 0); omega 0.4;")" || exit 1
tankZone "$c"
followsOpenFOAM "solidBody on a cellZone" "$c"
checkLog "solidBody on a cellZone: the log names the zone" \
    "^Wall motion rotatingMotion of the cellZone tank" "$c/log.sphFoam"

c="$(motionCase multiSolver "motionSolver multiSolidBodyMotionSolver;
multiSolidBodyMotionSolverCoeffs
{
    tank
    {
        solidBodyMotionFunction oscillatingRotatingMotion;
        oscillatingRotatingMotionCoeffs { origin (0 0 0); amplitude (10 0 0); omega 1.5; }
    }
}")" || exit 1
tankZone "$c"
followsOpenFOAM "multiSolidBodyMotionSolver" "$c"
checkLog "multiSolidBodyMotionSolver: the log names the zone" \
    "^Wall motion oscillatingRotatingMotion of the cellZone tank" "$c/log.sphFoam"

# drivenLinearMotion: an error naming it, not a wall left standing
c="$(motionCase driven "motionSolver solidBody;
solidBodyMotionFunction drivenLinearMotion;
CofGvelocity CofGvelocity;")" || exit 1
expectFailure "bad input: drivenLinearMotion" "$c" \
    "solidBodyMotionFunction drivenLinearMotion" "CofGvelocity" \
    "cannot follow it" "dynamicMeshDict"
