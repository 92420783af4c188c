# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Still water: pressure at wall and interior probes against rho g (H - y)
from a time on, the gap between the fluid and the walls, and the decay of
the kinetic energy. Prints PASS/FAIL lines, or with --report a table.
"""
import argparse
import glob
import math
import os
import foamfields as ff

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--width", type=float, required=True)
ap.add_argument("--depth", type=float, required=True, help="water depth H")
ap.add_argument("--dx", type=float, required=True)
ap.add_argument("--from", dest="t0", type=float, default=0.5)
ap.add_argument("--tol", type=float, default=0.01,
                help="allowed |p/(rho g (H - y)) - 1|")
ap.add_argument("--rho0", type=float, default=1000)
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--label", default="still water",
                help="what the check lines begin with")
a = ap.parse_args()


def report(name, ok, why):
    print(("PASS %s" % name) if ok else ("FAIL %s: %s" % (name, why)))


def readProbes(name):
    """[(location), ...], [(t, [p...]), ...] of a probes file"""
    files = glob.glob(os.path.join(a.case, "postProcessing", name, "*", "p"))
    locations, rows = [], []
    for line in open(files[0]):
        if line.startswith("# Probe"):
            inner = line.split("(", 1)[1].rsplit(")", 1)[0]
            locations.append(tuple(float(v) for v in inner.split()))
        elif not line.startswith("#") and line.strip():
            v = [float(x) for x in line.split()]
            rows.append((v[0], v[1:]))
    return locations, rows


rhogH = a.rho0 * a.g
for name in ("wallProbes", "insideProbes"):
    try:
        locations, rows = readProbes(name)
    except (IndexError, OSError) as e:
        report(a.label + ": " + "%s written" % name, False, str(e))
        continue
    worst, where = 0.0, None
    for k, loc in enumerate(locations):
        exact = rhogH * (a.depth - loc[1])
        for t, p in rows:
            if t >= a.t0 - 1e-9:
                err = p[k] / exact - 1
                if abs(err) > abs(worst):
                    worst, where = err, (loc, t, p[k], exact)
    late = [t for t, _ in rows if t >= a.t0 - 1e-9]
    report(a.label + ": " + "%s within %.0f%% of rho g (H - y) from t = %g s"
           " (worst %+.2f%%)" % (name, 100 * a.tol, a.t0, 100 * worst),
           late and abs(worst) <= a.tol,
           "at %s, t = %s: p = %.1f Pa, rho g (H - y) = %.1f Pa" % where
           if where else "no samples after t = %g" % a.t0)

# Gap between the water and the walls at the last time: the mean position
# of the layer of particles next to each wall against dx/2 from the wall
times = ff.times(a.case)
last = ff.cloud(a.case, times[-1])
pos = last["position"]
x = [r[0] for r in pos]
y = [r[1] for r in pos]
middle = [r for r in pos if 0.2 * a.width < r[0] < 0.8 * a.width]
yMin = min(r[1] for r in middle)
bottomRow = [r[1] for r in middle if r[1] < yMin + 0.5 * a.dx]
low = [r for r in pos if 0.2 * a.depth < r[1] < 0.8 * a.depth]
xMin = min(r[0] for r in low)
xMax = max(r[0] for r in low)
leftRow = [r[0] for r in low if r[0] < xMin + 0.5 * a.dx]
rightRow = [r[0] for r in low if r[0] > xMax - 0.5 * a.dx]
gaps = {
    "bottom": sum(bottomRow) / len(bottomRow) - 0.5 * a.dx,
    "left": sum(leftRow) / len(leftRow) - 0.5 * a.dx,
    "right": a.width - sum(rightRow) / len(rightRow) - 0.5 * a.dx,
}
worstGap = max(gaps.values())
report(a.label + ": " + "no gap to the walls larger than dx/2 (%s)"
       % ", ".join("%s %.2f dx" % (k, v / a.dx) for k, v in gaps.items()),
       worstGap <= 0.5 * a.dx, "largest gap %.2f dx" % (worstGap / a.dx))

# Kinetic energy decays: last quarter of the writes below the first
clouds = [ff.cloud(a.case, t) for t in times[1:]]
energy = [sum(0.5 * m * (u[0]**2 + u[1]**2 + u[2]**2)
              for m, u in zip(c["mass"], c["U"])) for c in clouds]
quarter = max(1, len(energy) // 4)
early = sum(energy[:quarter]) / quarter
late = sum(energy[-quarter:]) / quarter
report(a.label + ": " + "kinetic energy decays (last quarter / first = %.2g)"
       % (late / early if early > 0 else 0), late < early,
       "energies %s" % energy)
