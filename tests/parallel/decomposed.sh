#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# sphFoam -parallel on OpenFOAM's decomposition (decomposePar, mpirun):
# the particles at the end are bit for bit those of the serial run (which
# is the 1-rank case: OpenFOAM runs no parallel job on one rank), for 2 and
# 3 ranks, the simple, hierarchical and scotch methods, with 1 and 2
# OpenMP threads per rank, and with each option set beside the defaults;
# so are the function objects' files and the VTK and HDF5 files; through
# reconstructPar too, where OpenFOAM's own positions (from each particle's
# cell and barycentric coordinates) are the serial run's. Restarts: a parallel run from its processor folders
# (with the defaults and with each option set),
# a serial time decomposed and continued in parallel, a parallel time
# reconstructed and continued in serial, each equal to the uninterrupted
# serial run; so is a run stopped by OpenFOAM's stopAtWriteNowSignal and
# continued; so is a run killed with SIGKILL, restarted from uneven
# processor folders and from a time one rank did not finish. VTK: one
# piece per rank joined by a .pvtp; HDF5 written by every rank; ParaView
# reads the decomposed case, the .pvd and the .xmf. Bad input stops every rank with a
# clear error: a decomposition that does not match -np (OpenFOAM's), a
# processor folder without its cloud, a cloud outside its mesh.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 38

endTime=0.1
halfTime=0.05
# One thread per rank unless said: more threads than cores in all makes
# every OpenMP barrier wait for a descheduled thread
export OMP_NUM_THREADS=1

# makeCase NAME END: the dam break at dx = 5 mm, writing every half-time
# with full precision (reconstructPar and decomposePar then copy every
# bit)
makeCase()
{
    local case
    case="$(damBreakCase "$1" "$2" "$halfTime")" || return 1
    setEntry "$case" system/controlDict writePrecision 17
    # The force on the walls beside the tutorial's probes, gauges, front
    # and volume: every sampling kind of the function objects
    setEntry "$case" system/controlDict functions/wallForceSPH \
        "{ type sphWallForce; libs (\"libsphFunctionObjects.so\"); patches (lowerWall rightWall); writeControl timeStep; writeInterval 20; }"
    echo "$case"
}

# sameFunctionObjects NAME CASE: the function objects' files equal the
# serial run's
sameFunctionObjects()
{
    sameFiles "$1" "$serial" "$2" 6 \
        $(cd "$serial" && find postProcessing -type f | sort)
}

same()
{
    runChecker "$1" "$testLib/checkSameParticles.py" "$@"
}

# continueTo CASE N: on from its latest time to the end, on N ranks
continueTo()
{
    setEntry "$1" system/controlDict startFrom latestTime
    setEntry "$1" system/controlDict endTime $endTime
    runParallel "$1" "$2"
}

serial="$(makeCase serial $endTime)" || exit 1
check "serial run" runSolver "$serial"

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
    sameFunctionObjects "$name: function objects write the serial run's files" \
        "$case"
done <<EOF2
simple2 simple 2 1
hierarchical3 hierarchical 3 1
scotch2Threads2 scotch 2 2
EOF2

# The other models, each option set on 3 ranks against its serial run,
# and on 2 ranks restarted half-way
i=0
while read -r entries
do
    i=$((i + 1))
    one="$(makeCase "options${i}Serial" $endTime)" || exit 1
    three="$(makeCase "options${i}Parallel" $endTime)" || exit 1
    halfway="$(makeCase "options${i}ParallelRestart" $halfTime)" || exit 1
    for c in "$one" "$three" "$halfway"
    do
        echo "$entries" >> "$c/constant/sphProperties"
    done
    runSolver "$one"
    decompose "$three" hierarchical 3
    runParallel "$three" 3
    same "$entries: 3 ranks equal serial" "$one" "$three" $endTime
    decompose "$halfway" simple 2
    runParallel "$halfway" 2
    continueTo "$halfway" 2
    same "$entries: 2 ranks restarted equal serial" "$one" "$halfway" $endTime
done <<EOF2
densityDiffusion none; densityFilter shepard; kernelGradientCorrection off; shiftingCoefficient 0; wallViscosityFactor 0;
boundary mdbc; timeScheme symplectic; kernelGradientCorrection interior; densityFilter mls; shiftingCoefficient 1; shiftingNearWalls off;
kernel cubicSpline; viscosity laminar; sps on; densityDiffusion molteni; kernelGradientCorrection on; boundary mdbc; wallViscosityFactor 0.5;
EOF2

# reconstructPar gives the serial layout, with the serial run's particles
reconstructPar -case "$testRunDir/hierarchical3" -latestTime \
    > "$testRunDir/hierarchical3/log.reconstructPar" 2>&1
same "reconstructPar: the cloud equals the serial run's" \
    "$serial" "$testRunDir/hierarchical3" $endTime
# Each particle written by the rank whose part of the mesh holds it: the
# places OpenFOAM computes from the cells and barycentric coordinates
runChecker "reconstructPar: positions" "$testLib/checkMeshPositions.py" \
    "reconstructPar: OpenFOAM's positions are the serial run's" \
    "$serial" "$testRunDir/hierarchical3" $endTime

# VTK: a piece per rank and a .pvtp joining them, holding the serial
# run's particles; HDF5: one file, as in serial. Split along x, rank 1
# has no fluid particles at the first writes (an empty share to write)
formatsSerial="$(makeCase formatsSerial $endTime)" || exit 1
formatsParallel="$(makeCase formatsParallel $endTime)" || exit 1
for c in "$formatsSerial" "$formatsParallel"
do
    echo "writeFormats (foam vtk hdf5);" >> "$c/constant/sphProperties"
done
runSolver "$formatsSerial"
decompose "$formatsParallel" simple 2
runParallel "$formatsParallel" 2
runChecker "VTK and HDF5 files on 2 ranks" "$testLib/checkSameFormats.py" \
    "VTK and HDF5 files on 2 ranks equal the serial run's" \
    "$formatsSerial" "$formatsParallel"
runChecker "ParaView on the parallel run" \
    --with "$SPHFOAM_PROJECT_DIR/etc/pvpython" \
    "$testLib/paraviewParallelCheck.py" "$formatsParallel" $endTime

# A parallel run restarted from its processor folders
restart="$(makeCase parallelRestart $halfTime)" || exit 1
decompose "$restart" simple 2
runParallel "$restart" 2
continueTo "$restart" 2
check "parallel restart reads the processor folders" \
    grep -q "Restart from sphCloud at time $halfTime" "$restart/log.sphFoam"
same "parallel restart equals the serial run" "$serial" "$restart" $endTime

# A serial run's latest time decomposed and continued on 3 ranks
toParallel="$(makeCase serialToParallel $halfTime)" || exit 1
runSolver "$toParallel"
decompose "$toParallel" hierarchical 3 -latestTime
continueTo "$toParallel" 3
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

# OpenFOAM's stopAtWriteNowSignal sent to mpirun (which passes SIGUSR1 on
# to the ranks): the ranks agree on the step, write it and end with
# status 0; continued, the run ends as the serial one (set to run ten
# times longer, so that the signal comes before its end)
signalled="$(makeCase signalled 1)" || exit 1
cat >> "$signalled/system/controlDict" <<'EOF2'
OptimisationSwitches
{
    stopAtWriteNowSignal 10;
}
EOF2
decompose "$signalled" simple 2
runParallel "$signalled" 2 &
runner=$!
waitForWrite "$signalled" $halfTime
pkill -USR1 -f "^mpirun .*-case $signalled " 2> /dev/null
wait $runner
rc=$?
stopped="$(lastWrite "$signalled/log.sphFoam")"
if [ "$rc" -eq 0 ] && grep -qw "^End" "$signalled/log.sphFoam" \
    && [ "$stopped" != "$halfTime" ] && [ -n "$stopped" ] \
    && awk -v t="$stopped" -v e=$endTime 'BEGIN { exit !(t < e) }'
then
    pass "stopAtWriteNowSignal on 2 ranks: written at time $stopped, status 0"
else
    fail "stopAtWriteNowSignal on 2 ranks: written at the signal, status 0" \
        "status $rc, last write '$stopped'"
fi
continueTo "$signalled" 2
same "continued after the signal equals the serial run" \
    "$serial" "$signalled" $endTime

# expectParallelFailure NAME CASE N PATTERN: sphFoam on N ranks fails (not
# by the time limit: every rank exits) and the log holds the pattern
expectParallelFailure()
{
    local rc
    runParallel "$2" "$3"
    rc=$?
    if [ "$rc" -eq 0 ]
    then
        fail "$1" "sphFoam succeeded"
    elif [ "$rc" -eq 124 ]
    then
        fail "$1" "the ranks hung until the time limit"
    elif grep -qF -- "$4" "$2/log.sphFoam"
    then
        pass "$1"
    else
        fail "$1" "$(grep -m1 -A4 'FATAL' "$2/log.sphFoam" | tr '\n' ' ')"
    fi
}

# -np that does not match the decomposition: OpenFOAM's error, every rank
# exits (no hang)
mismatch="$(makeCase mismatch $halfTime)" || exit 1
decompose "$mismatch" simple 2
expectParallelFailure "-np 3 on 2 processor folders fails with OpenFOAM's error" \
    "$mismatch" 3 \
    "number of processor directories = 2 is not equal to the number of processors = 3"
# A processor folder missing: an error that names it
rm -r "$mismatch/processor1"
expectParallelFailure "a missing processor folder is refused, named" \
    "$mismatch" 2 "has no folder processor1:"

# A processor folder whose time has lost its cloud: refused (the count of
# particles over the ranks is not the state's), on every rank; so is a
# cloud that does not match the mesh (one particle moved 10 m away)
noCloud="$(makeCase noCloud $halfTime)" || exit 1
decompose "$noCloud" simple 2
runParallel "$noCloud" 2
setEntry "$noCloud" system/controlDict startFrom latestTime
setEntry "$noCloud" system/controlDict endTime $endTime
outside="$testRunDir/outsideMesh"
rm -rf "$outside"
cp -r "$noCloud" "$outside"
rm -r "$noCloud/processor0/$halfTime/lagrangian"
expectParallelFailure "a processor folder without its cloud is refused" \
    "$noCloud" 2 "the run's state expects"
/usr/bin/python3 - "$outside/processor0/$halfTime/lagrangian/sphCloud/position" <<'EOF2'
import re, sys
path = sys.argv[1]
text = open(path).read()
text = re.sub(r"\n\(([-0-9.e+]+) ",
              lambda m: "\n(%r " % (float(m.group(1)) + 10), text, count=1)
open(path, "w").write(text)
EOF2
expectParallelFailure "a cloud outside its mesh is refused" \
    "$outside" 2 "does not match the mesh"

# Killed (SIGKILL on every rank) after the write at $endTime, with rank 1
# killed before it made that time (its folder removed): the ranks' latest
# times differ, which OpenFOAM refuses ("Start time is not the same for all
# processors"); sphFoam sets rank 0's later time aside, with a warning,
# and continues from $halfTime to the serial run's particles. Then the
# latest time on one rank without its state (written last): passed over
# as well
killed="$(makeCase killedParallel 1)" || exit 1
decompose "$killed" simple 2
runParallel "$killed" 2 &
runner=$!
waitForWrite "$killed" $endTime
pkill -9 -f "sphFoam -case $killed -parallel" 2> /dev/null
wait $runner
cp "$killed/log.sphFoam" "$killed/log.sphFoam.killed"
if grep -qw "^End" "$killed/log.sphFoam.killed"
then
    fail "SIGKILL stops the parallel run before its end" "it finished first"
else
    pass "SIGKILL stops the parallel run before its end"
fi
# Whatever rank 1 wrote after $halfTime, as if it had been killed first
for t in $(ls "$killed/processor1")
do
    if awk -v t="$t" -v h=$halfTime 'BEGIN { exit !(t + 0 > h + 0) }' \
        && [ "$t" != constant ]
    then
        rm -r "$killed/processor1/$t"
    fi
done
continueTo "$killed" 2
if grep -q "Restart from sphCloud at time $halfTime," "$killed/log.sphFoam" \
    && grep -q "renamed to $endTime.incomplete" "$killed/log.sphFoam" \
    && [ -d "$killed/processor0/$endTime.incomplete" ]
then
    pass "uneven latest times: set aside with a warning, restart from $halfTime"
else
    fail "uneven latest times: set aside with a warning, restart from $halfTime" \
        "$(grep -m1 -A3 'Restart\|FATAL\|Warning' "$killed/log.sphFoam" \
            | tr '\n' ' ')"
fi
same "restart after SIGKILL and uneven times equals the serial run" \
    "$serial" "$killed" $endTime
rm "$killed/processor1/$endTime/uniform/sphState"
continueTo "$killed" 2
check "a latest time one rank did not finish is passed over" \
    grep -q "Restart from sphCloud at time $halfTime," "$killed/log.sphFoam"
same "restart from the time before equals the serial run" \
    "$serial" "$killed" $endTime
