#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# The waveMakerPiston tutorial's waveGauges on sample lines of known waves
# (OpenFOAM's waveMakerPiston case, its paddle's H = 0.06 m, T = 2 s,
# h = 0.25 m): an incident wave of 0.05 m and a reflected one of 0.01 m in
# the SPH records, the incident wave alone in the VOF records. waveGauges
# must give the period, the incident and reflected heights (Kr = 0.2 and
# 0) and the wave heights of the VOF records.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 5

case="$testRunDir/waveGauges"
rm -rf "$case"
mkdir -p "$case/system" "$case/0.orig"
foamCase="$WM_PROJECT_DIR/tutorials/multiphase/interFoam/laminar/waves/waveMakerPiston"
cp "$foamCase/system/controlDict" "$case/system/"
cp "$foamCase/0.orig/pointDisplacement" "$case/0.orig/"
/usr/bin/python3 "$testLib/syntheticWaves.py" "$case" 0.05 0.01 2 0.25 2 12
if "$tutorials/waveMakerPiston/waveGauges" -case "$case" \
    -out "$case/comparison" > "$case/log.waveGauges" 2>&1
then
    pass "waveGauges runs on the synthetic records"
else
    fail "waveGauges runs" "$(tail -n 5 "$case/log.waveGauges")"
    exit 0
fi
/usr/bin/python3 - "$case/comparison/report.md" <<'PYEOF'
import re, sys
text = open(sys.argv[1]).read()
def rows(prefix):
    return [l.split("|")[1:-1] for l in text.splitlines()
            if l.startswith("| " + prefix)]
def report(name, ok, why):
    print(("PASS %s" % name) if ok else ("FAIL %s: %s" % (name, why)))
heights = rows("SPH")[:6] and [r for r in rows("SPH") if len(r) == 7]
periods = [float(r[5]) for r in heights]
report("waveGauges: the period of every SPH gauge within 1 % of 2 s",
       len(periods) == 6 and all(abs(p / 2 - 1) < 0.01 for p in periods),
       "periods %s" % periods)
pairs = [r for r in rows("SPH") if len(r) == 6]
kr = [float(r[5]) for r in pairs]
hi = [float(r[3]) for r in pairs]
report("waveGauges: Kr of every SPH gauge pair within 0.01 of 0.2",
       len(kr) > 2 and all(abs(k - 0.2) < 0.01 for k in kr), "Kr %s" % kr)
report("waveGauges: incident height of every pair within 2 % of 0.05 m",
       len(hi) > 2 and all(abs(v / 0.05 - 1) < 0.02 for v in hi),
       "H_I %s" % hi)
vof = [r for r in rows("VOF") if len(r) == 7]
hv = [float(r[3]) for r in vof]
kv = [float(r[5]) for r in rows("VOF") if len(r) == 6]
report("waveGauges: VOF wave heights within 2 % of 0.05 m, Kr below 0.01",
       len(hv) == 6 and all(abs(v / 0.05 - 1) < 0.02 for v in hv)
       and kv and all(k < 0.01 for k in kv), "H %s, Kr %s" % (hv, kv))
PYEOF
