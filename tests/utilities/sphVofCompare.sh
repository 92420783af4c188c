#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# sphVofCompare on synthetic records with known answers (RMS, onset, peak,
# experiment), its errors for runs that do not match, and end to end on a
# coarse, short Lobovsky dam break run by both solvers.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 66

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
    runChecker "sphVofCompare on synthetic records" \
        "$testLib/checkCompareSynthetic.py" "$c/out/summary.csv"
    missing=""
    for f in report.md sensors.csv sensors.png gauges.csv gauges.png
    do
        [ -s "$c/out/$f" ] || missing="$missing $f"
    done
    if [ -z "$missing" ]
    then
        pass "sphVofCompare writes report.md and the CSV and PNG of each measurement"
    else
        fail "sphVofCompare writes its files" "missing:$missing"
    fi
else
    fail "sphVofCompare runs on synthetic records" "$(tail -n 3 "$c/log")"
fi

# A firstPeak line whose band does not hold its median: an error naming
# the mapping's line
if [ -s "$c/experiment/mapping" ]
then
    bad="$testRunDir/compare_badPeak"
    rm -rf "$bad"
    cp -r "$c" "$bad"
    rm -rf "$bad/out"
    sed -i 's/^firstPeak sensors 0 2.8 2.5 3.5 1000$/firstPeak sensors 0 2.8 3 3.5 1000/' \
        "$bad/experiment/mapping"
    if sphVofCompare -case "$bad" -out "$bad/out" -H 0.3 \
        -exp "$bad/experiment/mapping" > "$bad/log" 2>&1
    then
        fail "sphVofCompare: a firstPeak band without its median" "it ran"
    elif grep -q "mapping line [0-9]*: firstPeak needs low <= median <= high" "$bad/log" \
        && ! grep -q Traceback "$bad/log"
    then
        pass "sphVofCompare: a firstPeak band without its median is an error naming the line"
    else
        fail "sphVofCompare: a firstPeak band without its median" "$(tail -n 2 "$bad/log")"
    fi
else
    fail "sphVofCompare: a firstPeak band without its median" "no synthetic mapping"
fi

# A VOF run whose case takes its pressure about pRefValue (a closed tank,
# as OpenFOAM's sloshingTank2D): the same records 1e5 Pa higher, with
# pRefValue 1e5 in its system/fvSolution, give the same summary
if [ -s "$c/out/summary.csv" ]
then
    shifted="$testRunDir/compare_pRef"
    rm -rf "$shifted"
    cp -r "$c" "$shifted"
    rm -rf "$shifted/out"
    mkdir -p "$shifted/system"
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }\nPIMPLE { pRefPoint (0 0 0.15); pRefValue 1e5; }\n' \
        > "$shifted/system/fvSolution"
    /usr/bin/python3 - "$shifted/postProcessing/sensorsVOF/0/p" <<'PYEOF'
import sys
path = sys.argv[1]
out = []
for line in open(path):
    if line.startswith("#") or not line.strip():
        out.append(line)
        continue
    v = line.split()
    out.append(" ".join([v[0]] + ["%.10g" % (float(x) + 1e5) for x in v[1:]])
               + "\n")
open(path, "w").writelines(out)
PYEOF
    if sphVofCompare -case "$shifted" -out "$shifted/out" -H 0.3 \
        -exp "$shifted/experiment/mapping" > "$shifted/log" 2>&1 \
        && grep -q "less 100000 Pa" "$shifted/out/report.md" \
        && /usr/bin/python3 - "$c/out/summary.csv" "$shifted/out/summary.csv" <<'PYEOF'
import csv, math, sys
def rows(path):
    return {(r["measurement"], r["index"], r["quantity"]): r["value"]
            for r in csv.DictReader(open(path))}
a, b = rows(sys.argv[1]), rows(sys.argv[2])
def same(x, y):
    try:
        x, y = float(x), float(y)
    except ValueError:
        return x == y
    return (math.isnan(x) and math.isnan(y)) or abs(x - y) <= 1e-6*max(1, abs(x))
sys.exit(0 if a.keys() == b.keys() and all(same(a[k], b[k]) for k in a) else 1)
PYEOF
    then
        pass "sphVofCompare: VOF pressures read less the case's pRefValue"
    else
        fail "sphVofCompare: VOF pressures read less the case's pRefValue" \
            "$(tail -n 2 "$shifted/log"; diff "$c/out/summary.csv" "$shifted/out/summary.csv" | head -n 4)"
    fi
else
    fail "sphVofCompare: VOF pressures read less the case's pRefValue" "no summary of the known records"
fi

# Three runs: a second SPH run (-sph2) with known answers, as a third series
# in the CSV files, the tables and summary.csv
c="$(synthetic three --sph2 paperScheme)"
if sphVofCompare -case "$c" -sph2 "$c/paperScheme" -out "$c/out" -H 0.3 \
    -front0 0.6 -window 0.7 -exp "$c/experiment/mapping" > "$c/log" 2>&1
then
    pass "sphVofCompare runs with a second SPH run (-sph2)"
    /usr/bin/python3 - "$c/out" <<'PYEOF'
import csv, math, os, sys
out = sys.argv[1]
rows = {(r["measurement"], int(r["index"]), r["quantity"]): float(r["value"])
        for r in csv.DictReader(open(os.path.join(out, "summary.csv")))}
checks = [
    ("second SPH run: RMS against the experiment (100 Pa above)",
     ("sensors", 0, "rms_s2e"), 100, 5e-3),
    ("second SPH run: the same over t <= 0.7 s", ("sensors", 0, "rms_s2e_w"),
     100, 5e-3),
    ("second SPH run: RMS against VOF, constant 40 Pa",
     ("sensors", 1, "rms_s2v"), 40, 1e-9),
    ("second SPH run: RMS against the first SPH run, 200 Pa",
     ("sensors", 0, "rms_ss2"), 200, 1e-9),
    ("first SPH run: RMS against the experiment unchanged (300 Pa)",
     ("sensors", 0, "rms_se"), 300, 5e-3),
    ("second SPH run: impact onset", ("sensors", 0, "sph2_onset"),
     0.5 + 0.01 * 494.3 / 3000, 1e-6),
    ("second SPH run: first peak", ("sensors", 0, "sph2_peak"), 2800, 1e-9),
    ("second SPH run: water level against the experiment, 0.002/sqrt(2) m",
     ("gauges", 0, "rms_s2e"), 0.002 / math.sqrt(2), 1e-3),
    ("second SPH run: water level against VOF, 0.02/sqrt(2) m",
     ("gauges", 0, "rms_s2v"), 0.02 / math.sqrt(2), 1e-3),
    ("second SPH run: front against VOF, 0.1/sqrt(3) m",
     ("front", 0, "rms_s2v"), 0.1 / math.sqrt(3), 1e-3),
]
for name, key, exact, tol in checks:
    value = rows.get(key)
    ok = value is not None and abs(value - exact) <= tol * max(abs(exact), 1)
    print(("PASS sphVofCompare -sph2: %s (%.8g)" % (name, value)) if ok else
          "FAIL sphVofCompare -sph2: %s: %s, expected %.8g"
          % (name, value, exact))


def check(name, ok, why):
    print(("PASS sphVofCompare -sph2: %s" % name) if ok else
          "FAIL sphVofCompare -sph2: %s: %s" % (name, why))


# CSV: the third series beside the others, with the known values
with open(os.path.join(out, "sensors.csv")) as f:
    data = list(csv.DictReader(f))
check("sensors.csv has the columns sph0, sph2_0, vof0, exp0, sph2_1",
      all(k in data[0] for k in ("sph0", "sph2_0", "vof0", "exp0", "sph2_1")),
      "columns %s" % list(data[0]))
check("sensors.csv: sph2_1 is 1040 Pa, sph2_0 200 Pa below sph0",
      all(abs(float(r["sph2_1"]) - 1040) < 1e-6 and
          abs(float(r["sph0"]) - float(r["sph2_0"]) - 200) < 0.01
          for r in data), "other values")
# report.md: the second run's label in the tables, with its numbers
report = open(os.path.join(out, "report.md")).read()
lines = report.splitlines()
# the sensors' RMS table: its header two lines above its row 0
at = [k for k, l in enumerate(lines) if l.startswith("| 0 | 352.4")]
row = [lines[k] for k in at]
head = lines[at[0] - 2] if at else ""
cells = [c.strip() for c in head.strip("|").split("|")]
check("RMS table: a column 'RMS SPH (paper scheme)-exp' holding 100",
      "RMS SPH (paper scheme)-exp" in cells and row and
      [c.strip() for c in row[0].strip("|").split("|")][
          cells.index("RMS SPH (paper scheme)-exp")] == "100",
      "header %s, row %s" % (cells, row))
check("RMS table: the windowed column 'SPH (paper scheme)-exp t<=0.7'",
      "SPH (paper scheme)-exp t<=0.7" in cells, "header %s" % cells)
check("impact table: a row for the second SPH run (peak 2800 Pa)",
      "| 0 | SPH (paper scheme) | 0.5016 | 0.5100 | 2800.0 | 0.95 |"
      in lines, "no such row")
check("overview table: the second SPH run is the closest at sensor 0",
      any(l.startswith("| sensors | 0 | 300 | 100 |") and
          l.endswith("| SPH (paper scheme) |") for l in lines), "no such row")
check("front table: three columns of x",
      "| t [s] | SPH x [m] | SPH (paper scheme) x [m] | VOF x [m] |"
      " Ritter [m] |" in lines and "| 1.000 | 1.8000 | 1.7000 | 1.6000 |"
      " 4.0310 |" in lines, "no such rows")
check("volume balance of the three runs",
      "SPH +0 %, SPH (paper scheme) +0.2 %, VOF -1 %" in report,
      "no such sentence")
check("cost of the three runs, from each case's log",
      "- sphFoam (SPH (paper scheme)): ExecutionTime = 7.75 s  ClockTime = 8 s"
      in lines and "- interFoam (VOF): ExecutionTime = 40.25 s  ClockTime"
      " = 41 s" in lines, "no such lines")
PYEOF
else
    fail "sphVofCompare runs with a second SPH run (-sph2)" \
        "$(tail -n 3 "$c/log")"
fi
# Without -sph2 the same case gives no third series
c2="$c/out2"
if sphVofCompare -case "$c" -out "$c2" -H 0.3 -exp "$c/experiment/mapping" \
    > "$c/log2" 2>&1 && [ "$(head -n 1 "$c2/sensors.csv")" = \
    "time,sph0,vof0,exp0,sph1,vof1" ] && ! grep -q ",rms_s2\|,rms_ss2\|,sph2_" "$c2/summary.csv"
then
    pass "sphVofCompare without -sph2: two series, as before"
else
    fail "sphVofCompare without -sph2" "$(head -n 1 "$c2/sensors.csv")"
fi

# A second SPH run lacking a measurement of the first: a clear error
c="$(synthetic threeMissing --sph2 paperScheme --sph2-drop gaugesSPH)"
if sphVofCompare -case "$c" -sph2 "$c/paperScheme" -out "$c/out" \
    > "$c/log" 2>&1
then
    fail "sphVofCompare -sph2: a missing measurement" "sphVofCompare succeeded"
elif grep -qF "the second SPH run (SPH (paper scheme), \`$c/paperScheme\`) has no measurement gaugesSPH" \
        "$c/log" && ! grep -q Traceback "$c/log"
then
    pass "sphVofCompare -sph2: a missing measurement gives a clear error"
else
    fail "sphVofCompare -sph2: a missing measurement" "$(tail -n 2 "$c/log")"
fi
if sphVofCompare -case "$c" -sph2 "$c/noSuchCase" -out "$c/out" \
    > "$c/log" 2>&1
then
    fail "sphVofCompare -sph2: no such case" "sphVofCompare succeeded"
elif grep -qF "no such case directory" "$c/log" && ! grep -q Traceback "$c/log"
then
    pass "sphVofCompare -sph2: no such case gives a clear error"
else
    fail "sphVofCompare -sph2: no such case" "$(tail -n 2 "$c/log")"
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
    runChecker "lobovskyDamBreak" "$testLib/checkLobovsky.py" "$case"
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
