#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# The weirOverflow tutorial (OpenFOAM's RAS/weirOverflow, unchanged, with
# constant/sphProperties) run by its Allrun to 4 s: its inlet
# (variableHeightFlowRateInletVelocity, 75 m^3/s) fills the reservoir.
# Both solvers bring the case's flow rate in (the integral of the mass in
# over the run within 2 % of rho Q t^2/2, sphWaterVolume and waterVolume),
# sphFoam's balance holds to the bit, both raise the water upstream alike
# (to 3 %), and the comparison and the weir report are written.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 7

c="$testRunDir/weirOverflow"
rm -rf "$c"
cp -r "$tutorials/weirOverflow" "$c"
(cd "$c" && ./Allclean > /dev/null 2>&1)
check "weirOverflow Allrun (4 s)" bash -c "cd '$c' && ./Allrun 0.5 4 > log.Allrun 2>&1"

# rho Q t per unit time, Q = 75 m^3/s (the mesh is 1 m thick)
for solver in SPH VOF
do
    awk -v name="$solver" '!/^#/ {
        if (n++) I += 0.5 * ($4 + m) * ($1 - t)
        t = $1; m = $4 } END {
        want = 1000 * 75 * t * t / 2
        ok = (I > 0 && (I - want) / want < 0.02 && (want - I) / want < 0.02)
        printf "%s %s: the inlet brings the case flow rate (%.5g kg s over %g s, %.5g expected)\n",
            (ok ? "PASS" : "FAIL"), name, I, t, want }' \
        "$c/postProcessing/volume$solver/0/volume.dat"
done
runChecker "weir balance" "$testLib/checkMassBalance.py" \
    "SPH: inside + out - in = the start, to the bit" \
    "$c/postProcessing/volumeSPH/0/volume.dat" in 1e-13

# The water upstream (x = -10 m) at the end: both solvers alike
paste <(grep -v "^#" "$c/postProcessing/gaugesSPH/0/height.dat" | tail -n 1) \
      <(grep -v "^#" "$c/postProcessing/gaugesVOF/0/height.dat" | tail -n 1) \
    | awk '{ s = $3; v = $10; d = (s - v) / v; if (d < 0) d = -d
        printf "%s both solvers raise the water upstream alike: %.3f m (SPH) and %.3f m (VOF) at t = %s s\n",
            (d < 0.03 ? "PASS" : "FAIL"), s, v, $1 }'

[ -s "$c/comparison/report.md" ] && grep -q "^## discharge" "$c/comparison/report.md" \
    && pass "sphVofCompare compares both solvers (report.md with the discharge)" \
    || fail "sphVofCompare compares both solvers" "no comparison/report.md with a discharge section"
[ -s "$c/weir/report.md" ] && [ -s "$c/weir/weir.png" ] \
    && pass "weirDischarge writes the weir report and plot" \
    || fail "weirDischarge writes the weir report" "no weir/report.md or weir.png"
