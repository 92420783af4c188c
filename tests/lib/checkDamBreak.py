"""Checks of a dam break run: prints PASS/FAIL lines."""
import argparse
import math
import foamfields as ff

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--tank", type=float, nargs=6,
                metavar=("X0", "X1", "Y0", "Y1", "Z0", "Z1"),
                help="walls that must hold the water (check skipped if not"
                     " given)")
ap.add_argument("--tol", type=float, default=0.0)
ap.add_argument("--advance", type=float, default=0.2,
                help="least advance of the front over the run [m]")
a = ap.parse_args()
case = a.case


def report(name, ok, why):
    print(("PASS %s" % name) if ok else ("FAIL %s: %s" % (name, why)))


times = ff.times(case)
clouds = [ff.cloud(case, t) for t in times]

masses = [sum(c["mass"]) for c in clouds]
report("damBreak: total mass conserved exactly (%.6g)" % masses[0],
       all(m == masses[0] for m in masses), "masses %s" % masses)

finite = all(math.isfinite(v) for c in clouds for field in ("p", "rho")
             for v in c[field])
report("damBreak: written fields are finite", finite, "NaN or inf found")

fronts = [max(r[0] for r in c["position"]) for c in clouds]
steps = [b - a for a, b in zip(fronts, fronts[1:])]
report("damBreak: front advances monotonically (%s)"
       % " ".join("%.3f" % f for f in fronts),
       all(s >= 0 for s in steps) and fronts[-1] > fronts[0] + a.advance,
       "front positions %s" % fronts)

if a.tank:
    x0, x1, y0, y1, z0, z1 = a.tank
    t = a.tol
    out = [r for c in clouds for r in c["position"]
           if not (x0 - t <= r[0] <= x1 + t and y0 - t <= r[1]
                   and z0 - t <= r[2] <= z1 + t)]
    report("damBreak: no particle through the walls", not out,
           "%d positions beyond the walls, e.g. %s" % (len(out), out[:3]))
