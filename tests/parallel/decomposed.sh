#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# sphFoam -parallel on OpenFOAM's decomposition (decomposePar, mpirun):
# the particles at the end are bit for bit those of the serial run, for 2
# and 3 ranks, the simple and hierarchical methods, with 1 and 2 OpenMP
# threads per rank; through reconstructPar too. Restarts: a parallel run
# from its processor folders, a serial time decomposed and continued in
# parallel, a parallel time reconstructed and continued in serial, each
# equal to the uninterrupted serial run. A decomposition that does not
# match -np stops with OpenFOAM's error on every rank.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 14

endTime=0.1
halfTime=0.05

# makeCase NAME END: the dam break at dx = 5 mm, writing every half-time
# with full precision (reconstructPar and decomposePar then copy every
# bit)
makeCase()
{
    local case
    case="$(prepareCase "$tutorials/damBreak" "$1")" || return 1
    setEntry "$case" constant/sphProperties dx 0.005
    setEntry "$case" system/controlDict endTime "$2"
    setEntry "$case" system/controlDict writeInterval "$halfTime"
    setEntry "$case" system/controlDict writePrecision 17
    echo "$case"
}

# decompose CASE METHOD N [ARGS]: system/decomposeParDict and decomposePar;
# simple and hierarchical split along x, across the water's path
decompose()
{
    local case="$1" method="$2" n="$3"
    shift 3
    cat > "$case/system/decomposeParDict" <<EOF2
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $n;
method          $method;
coeffs          { n ($n 1 1); order xyz; }
EOF2
    decomposePar -case "$case" -force "$@" > "$case/log.decomposePar" 2>&1
}

same()
{
    runChecker "$1" "$testLib/checkSameParticles.py" "$@"
}

serial="$(makeCase serial $endTime)" || exit 1
OMP_NUM_THREADS=1 check "serial run" runSolver "$serial"

# Ranks, methods and threads per rank
while read -r name method n threads
do
    case="$(makeCase "$name" $endTime)" || exit 1
    decompose "$case" "$method" "$n"
    OMP_NUM_THREADS=$threads runParallel "$case" "$n"
    if grep -q "on $n ranks" "$case/log.sphFoam" \
        && grep -qw "^End" "$case/log.sphFoam"
    then
        pass "$name: $n ranks ($method, $threads thread(s) each) run to the end"
    else
        fail "$name: $n ranks run to the end" \
            "$(grep -m1 -A3 'FATAL\|ERROR' "$case/log.sphFoam")"
    fi
    same "$name: particles equal the serial run's" \
        "$serial" "$case" $endTime
done <<EOF2
simple2 simple 2 1
hierarchical3 hierarchical 3 1
simple2Threads2 simple 2 2
EOF2

# reconstructPar gives the serial layout, with the serial run's particles
reconstructPar -case "$testRunDir/hierarchical3" -latestTime \
    > "$testRunDir/hierarchical3/log.reconstructPar" 2>&1
same "reconstructPar: the cloud equals the serial run's" \
    "$serial" "$testRunDir/hierarchical3" $endTime

# A parallel run restarted from its processor folders
restart="$(makeCase parallelRestart $halfTime)" || exit 1
decompose "$restart" simple 2
runParallel "$restart" 2
setEntry "$restart" system/controlDict startFrom latestTime
setEntry "$restart" system/controlDict endTime $endTime
runParallel "$restart" 2
check "parallel restart reads the processor folders" \
    grep -q "Restart from sphCloud at time $halfTime" "$restart/log.sphFoam"
same "parallel restart equals the serial run" "$serial" "$restart" $endTime

# A serial run's latest time decomposed and continued on 3 ranks
toParallel="$(makeCase serialToParallel $halfTime)" || exit 1
runSolver "$toParallel"
decompose "$toParallel" hierarchical 3 -latestTime
setEntry "$toParallel" system/controlDict startFrom latestTime
setEntry "$toParallel" system/controlDict endTime $endTime
runParallel "$toParallel" 3
same "serial time decomposed, continued in parallel, equals the serial run" \
    "$serial" "$toParallel" $endTime

# A parallel run's latest time reconstructed and continued in serial
toSerial="$(makeCase parallelToSerial $halfTime)" || exit 1
decompose "$toSerial" simple 2
runParallel "$toSerial" 2
reconstructPar -case "$toSerial" -latestTime \
    > "$toSerial/log.reconstructPar" 2>&1
rm -rf "$toSerial"/processor*
setEntry "$toSerial" system/controlDict startFrom latestTime
setEntry "$toSerial" system/controlDict endTime $endTime
check "reconstructed time continued in serial" runSolver "$toSerial"
same "parallel time reconstructed, continued in serial, equals the serial run" \
    "$serial" "$toSerial" $endTime

# -np that does not match the decomposition: OpenFOAM's error, every rank
# exits (no hang)
mismatch="$(makeCase mismatch $halfTime)" || exit 1
decompose "$mismatch" simple 2
if runParallel "$mismatch" 3
then
    fail "-np 3 on 2 processor folders fails" "sphFoam succeeded"
elif grep -q "number of processor directories = 2 is not equal to the number of processors = 3" \
    "$mismatch/log.sphFoam"
then
    pass "-np 3 on 2 processor folders fails with OpenFOAM's error"
else
    fail "-np 3 on 2 processor folders fails with OpenFOAM's error" \
        "$(grep -m1 -A2 'FATAL' "$mismatch/log.sphFoam")"
fi
