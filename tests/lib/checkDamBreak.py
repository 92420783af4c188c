"""Checks of a dam break run: prints PASS/FAIL lines."""
import math
import sys
import foamfields as ff

case = sys.argv[1]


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
       all(s >= 0 for s in steps) and fronts[-1] > fronts[0] + 0.2,
       "front positions %s" % fronts)
