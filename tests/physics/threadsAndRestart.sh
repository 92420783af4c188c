#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# Bit-for-bit reproducibility: 1 and 2 OpenMP threads write identical
# files, and a run restarted from its latest time writes what an
# uninterrupted run writes; so does a run killed with SIGKILL and then
# restarted from its latest time. Binary clouds are checked against the
# ascii ones, value by value. With every model beside the defaults, a run
# on 2 threads restarted half-way writes what a 1-thread uninterrupted run
# writes.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 29

endTime=0.1
halfTime=0.05

makeCase() { damBreakCase "$1" "$2" "$halfTime"; }

# allKept NAME CASE: mass exact, i.e. every seeded particle (each of fixed
# mass) still there at the end of the run in CASE
allKept()
{
    local seeded last
    seeded="$(sed -n 's/^ *fluid particles \([0-9]*\),.*/\1/p' \
        "$2/log.sphFoam" | head -n 1)"
    last="$(grep "particles = " "$2/log.sphFoam" | tail -n 1)"
    if [ -n "$seeded" ] && [[ "$last" == *"particles = $seeded (lost 0, out 0)"* ]]
    then
        pass "$1: all $seeded particles kept, mass exact"
    else
        fail "$1: all particles kept, mass exact" \
            "seeded '$seeded', last '$last'"
    fi
}

one="$(makeCase threads1 $endTime)" || exit 1
two="$(makeCase threads2 $endTime)" || exit 1
# A wall probe on the floor under the water reads the force on the wall
# from the start (the right wall's are dry until the front arrives)
for c in "$one" "$two"
do
    setEntry "$c" system/controlDict functions/sensorsSPH/probeLocations \
        "((0.05 0 0.0073) (0.584 0.01 0.0073))"
done
OMP_NUM_THREADS=1 check "1-thread run" runSolver "$one"
OMP_NUM_THREADS=2 check "2-thread run" runSolver "$two"
check "2-thread run uses 2 threads" grep -q "threads *2" "$two/log.sphFoam"
sameResults "1 and 2 threads give identical files" "$one" "$two" $endTime
allKept "the defaults" "$one"
floor="$(awk '!/^#/ { v = $2 } END { print v }' \
    "$one/postProcessing/sensorsSPH/0/p" 2> /dev/null)"
if diff -rq "$one/postProcessing" "$two/postProcessing" > /dev/null \
    && awk -v p="$floor" 'BEGIN { exit !(p > 1000) }'
then
    pass "1 and 2 threads write identical function-object files (floor probe $floor Pa)"
else
    fail "1 and 2 threads write identical function-object files" \
        "floor probe '$floor' Pa; $(diff -rq "$one/postProcessing" \
            "$two/postProcessing" | head -n 3)"
fi

# restartRun NAME FORMAT: a run stopped half-way, then continued from its
# latest time; prints the case directory
restartRun()
{
    local case
    case="$(makeCase "$1" $halfTime)" || return 1
    setEntry "$case" system/controlDict writeFormat "$2"
    runSolver "$case" || echo "$1: first half failed" 1>&2
    setEntry "$case" system/controlDict startFrom latestTime
    setEntry "$case" system/controlDict endTime $endTime
    runSolver "$case" || echo "$1: second half failed" 1>&2
    echo "$case"
}

restarted="$(restartRun restart ascii)" || exit 1
if grep -q "Restart from sphCloud at time $halfTime" "$restarted/log.sphFoam"
then
    pass "restart reads the cloud of the latest time"
else
    fail "restart reads the cloud of the latest time" \
        "$(grep -i restart "$restarted/log.sphFoam")"
fi
sameResults "restart equals an uninterrupted run bit for bit" \
    "$two" "$restarted" $endTime

# The same in binary writeFormat
binaryRun="$(makeCase binaryRun $endTime)" || exit 1
setEntry "$binaryRun" system/controlDict writeFormat binary
check "binary run" runSolver "$binaryRun"
binaryRestart="$(restartRun binaryRestart binary)" || exit 1
if grep -q "format *binary" "$binaryRun/$endTime/lagrangian/sphCloud/U"
then
    sameResults "binary restart equals an uninterrupted run bit for bit" \
        "$binaryRun" "$binaryRestart" $endTime
else
    fail "binary restart equals an uninterrupted run" "cloud not binary"
fi

# The binary cloud holds the values of the ascii one (the binary runs give
# the same files as each other, and here the same numbers as ascii)
runChecker "binary cloud" "$testLib/checkSameCloud.py" "$two" "$binaryRun" \
    $endTime


# Killed with SIGKILL during the run (after its write at $halfTime s),
# then restarted with startFrom latestTime: it continues from the last time
# it wrote and ends as the uninterrupted run
killed="$(makeCase killedRestart $endTime)" || exit 1
killAfterWrite "$killed" $halfTime
if grep -qw "^End" "$killed/log.sphFoam.killed"
then
    fail "SIGKILL stops the run before its end" "the run finished first"
else
    pass "SIGKILL stops the run before its end"
fi
setEntry "$killed" system/controlDict startFrom latestTime
runSolver "$killed"
last="$(lastWrite "$killed/log.sphFoam.killed")"
if grep -q "Restart from sphCloud at time $last," "$killed/log.sphFoam"
then
    pass "restart after SIGKILL continues from the last time written ($last)"
else
    fail "restart after SIGKILL continues from the last time written" \
        "last written '$last': $(grep -i -m1 'restart\|FATAL' \
            "$killed/log.sphFoam")"
fi
sameResults "restart after SIGKILL equals an uninterrupted run bit for bit" \
    "$two" "$killed" $endTime

# A latest time that a killed run left without its state (written last)
# is passed over: startFrom latestTime continues from the time before it,
# with a warning, and ends as the uninterrupted run
cut="$(makeCase cutWrite $endTime)" || exit 1
rm -rf "${cut:?}"/[0-9]*
cp -r "$two"/0 "$two"/$halfTime "$two"/$endTime "$cut"/
rm -f "$cut/$endTime/uniform/sphState"
setEntry "$cut" system/controlDict startFrom latestTime
check "restart with an incomplete latest time" runSolver "$cut"
check "the incomplete time is passed over with a warning" \
    grep -q "Time $endTime has no complete sphCloud" "$cut/log.sphFoam"
sameResults "restart from the time before an incomplete one equals an uninterrupted run" \
    "$two" "$cut" $endTime

# OpenFOAM's stopAtWriteNowSignal: the signal makes the run write the
# step it is in and end with status 0; continued, it ends as the
# uninterrupted run (set to run ten times longer, so that the signal comes
# before its end)
signalled="$(makeCase signalled 1)" || exit 1
signalStop "dam break" "$signalled" $halfTime $endTime
sameResults "continued after the signal equals an uninterrupted run bit for bit" \
    "$two" "$signalled" $endTime

# The other models: each line an option set; the 1-thread uninterrupted run
# against the 2-thread run restarted from its latest time
i=0
while read -r entries
do
    i=$((i + 1))
    full="$(makeCase "options${i}Full" $endTime)" || exit 1
    half="$(makeCase "options${i}Restart" $halfTime)" || exit 1
    echo "$entries" | tr ';' '\n' | while read -r key value
    do
        [ -n "$key" ] || continue
        setEntry "$full" constant/sphProperties "$key" "$value"
        setEntry "$half" constant/sphProperties "$key" "$value"
    done
    OMP_NUM_THREADS=1 runSolver "$full" < /dev/null
    missing=""
    while read -r key value
    do
        [ -n "$key" ] || continue
        grep -qE "^ +$key +$value( |$)" "$full/log.sphFoam" \
            || missing="$missing $key"
    done < <(echo "$entries" | tr ';' '\n')
    if [ -z "$missing" ]
    then
        pass "$entries: the log reports every entry"
    else
        fail "$entries: the log reports every entry" "not:$missing"
    fi
    OMP_NUM_THREADS=2 runSolver "$half" < /dev/null
    setEntry "$half" system/controlDict startFrom latestTime
    setEntry "$half" system/controlDict endTime $endTime
    OMP_NUM_THREADS=2 runSolver "$half" < /dev/null
    sameResults "$entries: 2 threads restarted equal 1 thread uninterrupted" \
        "$full" "$half" $endTime
    allKept "$entries" "$full"
done <<'OPTIONS'
densityDiffusion none; densityFilter shepard; kernelGradientCorrection off; shiftingCoefficient 0; wallViscosityFactor 0
boundary mdbc; timeScheme symplectic; kernelGradientCorrection interior; densityFilter mls; shiftingCoefficient 1; shiftingNearWalls off
kernel cubicSpline; viscosity laminar; sps on; densityDiffusion molteni; kernelGradientCorrection on; boundary mdbc; wallViscosityFactor 0.5
OPTIONS
