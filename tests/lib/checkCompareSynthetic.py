# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Checks of sphVofCompare's summary.csv for the synthetic records of
syntheticRuns.py, whose answers are known: PASS/FAIL lines."""
import csv
import math
import sys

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
    ("the experiment's median first peak over its repetitions",
     ("sensors", 0, "exp_peakMedian"), 2800, 1e-9),
]
for name, key, exact, tol in checks:
    value = rows.get(key)
    ok = value is not None and abs(value - exact) <= tol * max(abs(exact), 1)
    print(("PASS sphVofCompare: %s (%.8g)" % (name, value)) if ok else
          "FAIL sphVofCompare: %s: %s, expected %.8g" % (name, value, exact))

# The report places each run's first peak against the repetitions' band
report = open(sys.argv[1].replace("summary.csv", "report.md")).read()
for label, peak, verdict in (("sph", 3000, "yes"), ("vof", 2000, "below")):
    line = "| 0 | %s | %.1f | 2800.0 | 2500.0-3500.0 | %.2f | %s |" % (
        label, peak, peak / 2800.0, verdict)
    print(("PASS sphVofCompare: the %s first peak against the experiment's"
           " band reads '%s'" % (label, verdict)) if line in report else
          "FAIL sphVofCompare: no line '%s' in report.md" % line)
