# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""A steady open channel (tests/physics/openChannel.sh) from its function
objects' files: over t >= T0 the mean depth of the gauge (postProcessing/
gauge) and the mean discharge out (postProcessing/discharge) within TOL
of h and of U h THICKNESS, and the pressure of each probe (postProcessing/
probes) no noisier over the last half of that span than over its first
(standard deviation at most 1.5 times): three PASS/FAIL lines. With
"drains": one line, PASS if the mean depth is below h (1 - TOL) (the
channel drains).

    checkOpenChannel.py NAME CASE U H THICKNESS T0 TOL [drains]
"""
import os
import statistics
import sys

name, case = sys.argv[1], sys.argv[2]
U, h, thickness, t0, tol = (float(v) for v in sys.argv[3:8])
drains = len(sys.argv) > 8 and sys.argv[8] == "drains"


def rows(path):
    return [[float(v) for v in line.split()] for line in open(path)
            if line.strip() and not line.startswith("#")]


def output(fo, filename):
    return os.path.join(case, "postProcessing", fo, "0", filename)


def after(table, column):
    return [r[column] for r in table if r[0] >= t0]


depths = after(rows(output("gauge", "height.dat")), 1)
depth = statistics.mean(depths)
if drains:
    ok = depth < h * (1 - tol)
    print("%s %s: the channel drains (mean depth %.4f m over t >= %g s, "
          "below %.4f m)" % ("PASS" if ok else "FAIL", name, depth, t0,
                             h * (1 - tol)))
    sys.exit(0)

ok = abs(depth - h) <= tol * h
print("%s %s: the depth half-way stays (mean %.4f m over t >= %g s, %.4f "
      "to %.4f, h = %g m, within %g %%)"
      % ("PASS" if ok else "FAIL", name, depth, t0, min(depths), max(depths),
         h, 100 * tol))

q = statistics.mean(after(rows(output("discharge", "discharge.dat")), 1))
want = U * h * thickness
ok = abs(q - want) <= tol * want
print("%s %s: the discharge out is the inlet's (mean %.4g m^3/s over "
      "t >= %g s, U h = %.4g, within %g %%)"
      % ("PASS" if ok else "FAIL", name, q, t0, want, 100 * tol))

p = rows(output("probes", "p"))
end = p[-1][0]
mid = 0.5 * (t0 + end)
ratios = []
for k in range(1, len(p[0])):
    first = statistics.pstdev([r[k] for r in p if t0 <= r[0] < mid])
    last = statistics.pstdev([r[k] for r in p if r[0] >= mid])
    ratios.append(last / first if first > 0 else float("inf"))
ok = all(r <= 1.5 for r in ratios)
print("%s %s: the pressure at the inlet and the outlet grows no noisier "
      "(spread over the last %g s against the %g s before: %s)"
      % ("PASS" if ok else "FAIL", name, end - mid, mid - t0,
         ", ".join("%.2f" % r for r in ratios)))
