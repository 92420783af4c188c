#!/bin/bash
# sphVofCompare on synthetic records with known answers (RMS, onset, peak,
# experiment), its errors for runs that do not match, and end to end on a
# coarse, short Lobovsky dam break run by both solvers.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"

synthetic()
{
    local dir="$testRunDir/compare_$1"
    shift
    rm -rf "$dir"
    mkdir -p "$dir"
    /usr/bin/python3 "$testLib/syntheticRuns.py" "$dir" "$@"
    echo "$dir"
}

c="$(synthetic known)"
if sphVofCompare -case "$c" -out "$c/out" -H 0.3 -exp "$c/experiment/mapping" \
    > "$c/log" 2>&1
then
    pass "sphVofCompare runs on synthetic records"
    /usr/bin/python3 - "$c/out/summary.csv" <<'PYEOF'
import csv, math, sys
rows = {(r["measurement"], int(r["index"]), r["quantity"]): float(r["value"])
        for r in csv.DictReader(open(sys.argv[1]))}
checks = [
    ("RMS of a constant 100 Pa offset", ("sensors", 1, "rms_sv"), 100, 1e-9),
    ("RMS of a sine of amplitude 0.01 m", ("gauges", 0, "rms_sv"),
     0.01 / math.sqrt(2), 1e-3),
    ("RMS against the experiment (300 Pa below)", ("sensors", 0, "rms_se"),
     300, 5e-3),
    ("SPH impact onset at 0.1 rho g H", ("sensors", 0, "sph_onset"),
     0.5 + 0.01 * 294.3 / 3000, 1e-6),
    ("SPH first peak", ("sensors", 0, "sph_peak"), 3000, 1e-9),
    ("SPH first peak time", ("sensors", 0, "sph_peakTime"), 0.51, 1e-9),
    ("VOF impact onset", ("sensors", 0, "vof_onset"),
     0.52 + 0.01 * 294.3 / 2000, 1e-6),
    ("VOF first peak", ("sensors", 0, "vof_peak"), 2000, 1e-9),
    ("experiment impact onset", ("sensors", 0, "exp_onset"),
     0.5 + 0.01 * 594.3 / 3000, 1e-4),
    ("experiment first peak", ("sensors", 0, "exp_peak"), 2700, 1e-9),
]
for name, key, exact, tol in checks:
    value = rows.get(key)
    ok = value is not None and abs(value - exact) <= tol * max(abs(exact), 1)
    print(("PASS sphVofCompare: %s (%.8g)" % (name, value)) if ok else
          "FAIL sphVofCompare: %s: %s, expected %.8g" % (name, value, exact))
PYEOF
    for f in report.md sensors.csv sensors.png gauges.csv gauges.png
    do
        [ -s "$c/out/$f" ] || fail "sphVofCompare writes $f" "missing"
    done
else
    fail "sphVofCompare runs on synthetic records" "$(tail -n 3 "$c/log")"
fi

# Runs that do not match: a clear error, and a failure status
expectCompareError()
{
    local name="$1" dir="$2" pattern="$3"
    if sphVofCompare -case "$dir" -out "$dir/out" > "$dir/log" 2>&1
    then
        fail "$name" "sphVofCompare succeeded"
    elif grep -qF -- "$pattern" "$dir/log" && ! grep -q Traceback "$dir/log"
    then
        pass "$name"
    else
        fail "$name" "$(tail -n 2 "$dir/log")"
    fi
}
expectCompareError "sphVofCompare: probes at different places" \
    "$(synthetic moved --shift-probe 0.01)" "location 0 differs"
expectCompareError "sphVofCompare: different probe lists" \
    "$(synthetic fewer --vof-probes 1)" "has 2 locations, sensorsVOF has 1"
expectCompareError "sphVofCompare: no common times" \
    "$(synthetic late --vof-start 1.0)" "no common times"
c="$(synthetic unpaired)"
rm -rf "$c"/postProcessing/*VOF
expectCompareError "sphVofCompare: nothing to pair" "$c" \
    "no measurement in both runs"

# End to end: the Lobovsky tutorial at dx = 10 mm to t = 0.6 s
case="$testRunDir/lobovskyCoarse"
rm -rf "$case"
cp -r "$tutorials/lobovskyDamBreak" "$case"
"$case/Allclean" > /dev/null
if "$case/Allrun" 0.01 0.6 > "$case/log.Allrun" 2>&1 \
   && [ -s "$case/comparison/report.md" ]
then
    pass "lobovskyDamBreak Allrun at dx = 10 mm: both solvers and the comparison"
    /usr/bin/python3 "$testLib/checkLobovsky.py" "$case"
else
    fail "lobovskyDamBreak Allrun at dx = 10 mm" \
        "$(tail -n 5 "$case"/log.* | tail -n 8)"
fi

# A 3D case it has not seen: the small 3D dam break with both solvers
case3D="$(prepareCase "$SPHFOAM_PROJECT_DIR/tests/cases/damBreak3D" \
    compare3D)" || exit 1
cat >> "$case3D/system/controlDict" <<'DICT'

libs ("libsphFunctionObjects.so");

functions
{
    gaugesSPH { type sphInterfaceHeight; locations ((0.05 0 0.06) (0.2 0 0.03)
        (0.25 0 0.09)); writeControl timeStep; writeInterval 5; }
    gaugesVOF { $gaugesSPH; type interfaceHeight; writeInterval 1; }
    sensorsSPH { type sphProbes; fields (p); probeLocations ((0.3 0.01 0.06));
        writeControl timeStep; writeInterval 5; }
    sensorsVOF { type probes; fields (p); probeLocations ((0.29999 0.01 0.06));
        writeControl timeStep; writeInterval 1; }
    frontSPH { type sphSurgeFront; writeControl timeStep; writeInterval 5; }
    frontVOF { type surgeFront; writeControl timeStep; writeInterval 1; }
}
DICT
if runSolver "$case3D" && interFoam -case "$case3D" > "$case3D/log.interFoam" 2>&1 \
   && sphVofCompare -case "$case3D" -out "$case3D/comparison" -H 0.1 \
        -front0 0.1 -times 0.06 > "$case3D/log.sphVofCompare" 2>&1 \
   && [ -s "$case3D/comparison/freeSurface_0.06.png" ] \
   && grep -q "^gauges,2,rms_sv," "$case3D/comparison/summary.csv"
then
    pass "sphVofCompare on a 3D case: 3 gauges, a probe, the front, a picture"
else
    fail "sphVofCompare on a 3D case" "$(tail -n 3 "$case3D"/log.* | tail -n 6)"
fi
