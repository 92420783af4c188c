# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Still water in a 2D tank whose right wall is inclined or curved (left
wall x = 0, floor y = 0): the boundary particles behind that wall lie in
layers at (k + 1/2) dx from it, about dx apart along it; every pressure
probe (on the walls and inside) within a tolerance of rho g (H - y) from a
time on; no fluid particle outside the walls at any written time; the
water at rest at the end. The wall is given by its own geometry, not by
anything sphFoam writes:

    --slope X0 DEG   a plane wall from (X0, 0) rising at DEG degrees
    --arc CX CY R Y1 a circular wall around (CX, CY), the water inside it
                     (the part with x > CX), up to y = Y1, and on along its
                     tangent there
    --width W        a 3D tank: the section extruded from z = 0 to W
                     between two more walls (the spacing along the wall
                     is checked in the row of boundary particles nearest
                     z = W/2)
"""
import argparse
import math
import os
import re

import foamfields as ff
import postProcessing as pp

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--depth", type=float, required=True, help="water depth H")
ap.add_argument("--dx", type=float, required=True)
ap.add_argument("--slope", type=float, nargs=2, metavar=("X0", "DEG"))
ap.add_argument("--arc", type=float, nargs=4, metavar=("CX", "CY", "R", "Y1"))
ap.add_argument("--from", dest="t0", type=float, default=0.5)
ap.add_argument("--tol", type=float, default=0.02,
                help="allowed |p/(rho g (H - y)) - 1|")
ap.add_argument("--wallTol", type=float,
                help="allowed error at the wall probes (default: --tol)")
ap.add_argument("--speed", type=float, default=0.01,
                help="allowed largest speed / sqrt(g H) at the end")
ap.add_argument("--layers", type=int, default=3)
ap.add_argument("--width", type=float, help="3D: the tank's extent in z")
ap.add_argument("--rho0", type=float, default=1000)
ap.add_argument("--g", type=float, default=9.81)
a = ap.parse_args()
dx = a.dx


def report(name, ok, why):
    # named by the case, as one script checks several tanks
    name = "%s: %s" % (os.path.basename(os.path.normpath(a.case)), name)
    print(("PASS %s" % name) if ok else ("FAIL %s: %s" % (name, why)))


if a.slope:
    x0, deg = a.slope
    t = (math.cos(math.radians(deg)), math.sin(math.radians(deg)))
    n = (t[1], -t[0])
    length = 0.6 / t[1]
    name = "%g-degree slope" % deg

    def depth(p):
        """Distance behind the wall (negative in the water)"""
        return (p[0] - x0) * n[0] + p[1] * n[1]

    def along(p):
        """Distance along the wall from its foot"""
        return (p[0] - x0) * t[0] + p[1] * t[1]

    def facing(p):
        """Straight behind the wall, away from its ends"""
        return 2 * dx < along(p) < length - 2 * dx
else:
    cx, cy, radius, y1 = a.arc
    name = "arc of radius %g m" % radius
    top = math.acos((cy - y1) / radius)  # the arc's angle at y1
    # The tangent at y1: through (x1, y1), normal n out of the water
    x1 = cx + radius * math.sin(top)
    n = (math.sin(top), -math.cos(top))

    def depth(p):
        if p[1] > y1 + (p[0] - x1) * math.tan(top - math.pi / 2):
            # above the normal at (x1, y1): behind the straight part
            return (p[0] - x1) * n[0] + (p[1] - y1) * n[1]
        if p[0] <= cx:
            return -1.0  # over the floor, left of the arc
        return math.hypot(p[0] - cx, p[1] - cy) - radius

    def along(p):
        return radius * math.atan2(p[0] - cx, cy - p[1])

    def facing(p):
        """Behind the arc, away from its ends"""
        return p[0] > cx and 2 * dx < along(p) < radius * top - 2 * dx

# Boundary particles behind the wall: in layers along its normal, about dx
# apart along it
boundary = ff.boundary_particles(a.case)
behind = [b for b in boundary if facing(b) and 0 < depth(b) < a.layers * dx
          and (not a.width or 0 < b[2] < a.width)]
offLayer = [b for b in behind
            if abs(depth(b) / dx - math.floor(depth(b) / dx) - 0.5) > 0.02]
report("boundary particles behind the %s in layers at (k + 1/2) dx from it"
       " (%d particles)" % (name, len(behind)),
       behind and not offLayer,
       "%d off a layer, e.g. %s at %s dx" % (
           len(offLayer), offLayer[:1],
           [round(depth(b) / dx, 3) for b in offLayer[:1]]))
if a.width:
    # one row across the width: the rows are the lattice's, dx apart
    row = min((abs(b[2] - 0.5 * a.width), b[2]) for b in behind)[1]
    behind = [b for b in behind if abs(b[2] - row) < 0.1 * dx]
first = sorted(along(b) for b in behind if depth(b) < dx)
gaps = [q - p for p, q in zip(first, first[1:])]
report("first layer about dx apart along the %s (%.3f to %.3f dx)"
       % (name, min(gaps) / dx, max(gaps) / dx) if gaps else "no first layer",
       gaps and 0.8 * dx < min(gaps) and max(gaps) < 1.25 * dx,
       "spacing %.3f to %.3f dx" % (min(gaps) / dx, max(gaps) / dx)
       if gaps else "none")

def inside(p):
    """In the tank, walls excluded"""
    return (p[0] > 0 and p[1] > 0 and depth(p) < 0
            and (not a.width or 0 < p[2] < a.width))


inWater = [b for b in boundary if inside(b)]
report("no boundary particle in the water", not inWater,
       "%d, e.g. %s" % (len(inWater), inWater[:2]))

# Pressure at the probes
rhog = a.rho0 * a.g
for probes in ("wallProbes", "insideProbes"):
    path = pp.output(a.case, probes, "p")
    locations = [tuple(float(v) for v in m.split())
                 for m in re.findall(r"# Probe \d+ \(([^()]*)\)",
                                     "\n".join(pp.header(path)))]
    times, values = pp.probes(path)
    tol = a.wallTol if probes == "wallProbes" and a.wallTol else a.tol
    worst, where = 0.0, None
    for k, loc in enumerate(locations):
        exact = rhog * (a.depth - loc[1])
        for ti, p in zip(times, values[k]):
            if ti >= a.t0 - 1e-9 and abs(p / exact - 1) > abs(worst):
                worst, where = p / exact - 1, (loc, ti, p, exact)
    report("%s within %.0f%% of rho g (H - y) from t = %g s (worst %+.2f%%)"
           % (probes, 100 * tol, a.t0, 100 * worst),
           where is not None and abs(worst) <= tol,
           "at %s, t = %s: p = %.1f Pa, rho g (H - y) = %.1f Pa" % where
           if where else "no samples")

# No fluid particle through a wall, at any time; at rest at the end
times = ff.times(a.case)
leaks = []
for time in times:
    for r in ff.cloud(a.case, time)["position"]:
        if not inside(r):
            leaks.append((time, r))
report("no fluid particle outside the walls at the %d written times"
       % len(times), not leaks, "%d, e.g. %s" % (len(leaks), leaks[:2]))
last = ff.cloud(a.case, times[-1])
fastest = max(math.sqrt(sum(c * c for c in u)) for u in last["U"])
scale = math.sqrt(a.g * a.depth)
report("at rest at t = %s: largest speed %.2g sqrt(g H) (below %g)"
       % (times[-1], fastest / scale, a.speed),
       fastest < a.speed * scale, "%.4g m/s" % fastest)
