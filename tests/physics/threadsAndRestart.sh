#!/bin/bash
# Bit-for-bit reproducibility: 1 and 2 OpenMP threads write identical
# files, and a run restarted from its latest time writes what an
# uninterrupted run writes.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"

endTime=0.1
halfTime=0.05

makeCase()
{
    local case
    case="$(prepareCase "$tutorials/damBreak" "$1")" || return 1
    setEntry "$case" constant/sphProperties dx 0.005
    setEntry "$case" system/controlDict endTime "$2"
    setEntry "$case" system/controlDict writeInterval "$halfTime"
    echo "$case"
}

# sameResults NAME CASE_A CASE_B TIME: every sphFoam file of TIME equal
sameResults()
{
    local name="$1" a="$2/$4" b="$3/$4" f n=0 diffs=""
    if [ ! -d "$a/lagrangian/sphCloud" ] || [ ! -d "$b/lagrangian/sphCloud" ]
    then
        fail "$name" "no cloud at time $4"
        return
    fi
    for f in "$a"/lagrangian/sphCloud/* "$a"/uniform/sphBoundary/* \
        "$a"/uniform/sphState
    do
        f="${f#$a/}"
        n=$((n + 1))
        cmp -s "$a/$f" "$b/$f" || diffs="$diffs $f"
    done
    if [ "$n" -lt 12 ]
    then
        fail "$name" "only $n files to compare in $a"
    elif [ -z "$diffs" ]
    then
        pass "$name ($n files)"
    else
        fail "$name" "files differ:$diffs"
    fi
}

one="$(makeCase threads1 $endTime)" || exit 1
two="$(makeCase threads2 $endTime)" || exit 1
OMP_NUM_THREADS=1 runSolver "$one" || fail "1-thread run" "failed"
OMP_NUM_THREADS=2 runSolver "$two" || fail "2-thread run" "failed"
grep -q "threads *2" "$two/log.sphFoam" \
    || fail "2-thread run uses 2 threads" "$(grep threads "$two/log.sphFoam")"
sameResults "1 and 2 threads give identical files" "$one" "$two" $endTime

# restartRun NAME FORMAT: a run stopped half-way, then continued from its
# latest time; prints the case directory
restartRun()
{
    local case
    case="$(makeCase "$1" $halfTime)" || return 1
    setEntry "$case" system/controlDict writeFormat "$2"
    runSolver "$case" || fail "$1: first half" "failed" 1>&2
    setEntry "$case" system/controlDict startFrom latestTime
    setEntry "$case" system/controlDict endTime $endTime
    runSolver "$case" || fail "$1: second half" "failed" 1>&2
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
runSolver "$binaryRun" || fail "binary run" "failed"
binaryRestart="$(restartRun binaryRestart binary)" || exit 1
if grep -q "format *binary" "$binaryRun/$endTime/lagrangian/sphCloud/U"
then
    sameResults "binary restart equals an uninterrupted run bit for bit" \
        "$binaryRun" "$binaryRestart" $endTime
else
    fail "binary restart equals an uninterrupted run" "cloud not binary"
fi
