# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Checks of the function objects on the still-water tank: PASS/FAIL lines."""
import argparse
import re
import postProcessing as pp

ap = argparse.ArgumentParser()
ap.add_argument("sph")
ap.add_argument("vof")
ap.add_argument("--depth", type=float)
ap.add_argument("--width", type=float)
ap.add_argument("--dx", type=float)
ap.add_argument("--thickness", type=float)
ap.add_argument("--rho", type=float, default=1000)
ap.add_argument("--g", type=float, default=9.81)
a = ap.parse_args()
H = a.depth


def report(name, ok, why):
    print(("PASS %s" % name) if ok else ("FAIL %s: %s" % (name, why)))


# sphProbes: wall and interior points against rho g (H - y), air gives 0
times, p = pp.probes(pp.output(a.sph, "sensorsSPH", "p"))
locations = [tuple(map(float, re.findall(r"\(([^()]*)\)", h)[0].split()))
             for h in pp.header(pp.output(a.sph, "sensorsSPH", "p"))
             if h.startswith("# Probe ") and "(" in h]
late = [i for i, t in enumerate(times) if t >= 0.5]
for k, loc in enumerate(locations):
    mean = sum(p[k][i] for i in late) / len(late)
    exact = a.rho * a.g * max(H - loc[1], 0)
    where = "wall" if loc[0] in (0, a.width) else "interior"
    if exact > 0:
        err = mean / exact - 1
        report("sphProbes: p at %s point %s within 2%% of rho g (H - y)"
               " (%+.2f%%)" % (where, loc[:2], 100 * err), abs(err) < 0.02,
               "p = %.1f, rho g (H - y) = %.1f" % (mean, exact))
    else:
        report("sphProbes: p in the air at %s is 0" % (loc[:2],),
               abs(mean) < 1e-9, "p = %g" % mean)
_, U = pp.probes(pp.output(a.sph, "sensorsSPH", "U"))
report("sphProbes writes vectors for U", len(U[0][0]) == 3, "U %s" % U[0][:1])

# Interface height: SPH within dx/2 of H, VOF to the cell
for name, tol in (("gaugesSPH", a.dx / 2), ("gaugesVOF", 1e-3)):
    cols = pp.columns(pp.output(a.sph if "SPH" in name else a.vof, name,
                                "height.dat"))
    hB0, hL0, hB1, hL1 = (c[-1] for c in cols[1:5])
    report("%s: level %.4f m within %g m of H = %g, hL = hB - location"
           % (name, hB0, tol, H), abs(hB0 - H) < tol and abs(hB1 - H) < tol
           and abs(hL1 - (hB1 - 0.1)) < 1e-9 and hL0 == hB0,
           "hB %g %g, hL %g %g" % (hB0, hB1, hL0, hL1))
hs = pp.header(pp.output(a.sph, "gaugesSPH", "height.dat"))
hv = pp.header(pp.output(a.vof, "gaugesVOF", "height.dat"))
report("sphInterfaceHeight and interfaceHeight write the same header",
       hs[1:] == hv[1:], "%s vs %s" % (hs, hv))

# Surge front: the water fills the tank
for name, case, tol in (("frontSPH", a.sph, a.dx), ("frontVOF", a.vof, 1e-9)):
    front = pp.columns(pp.output(case, name, "surgeFront.dat"))[1][-1]
    report("%s: front %.4f at the far wall x = %g" % (name, front, a.width),
           abs(front - a.width) <= tol, "front %g" % front)

# sphToMesh: the integral of alpha.sph is the water volume
log = open(a.sph + "/log.sphFoam").read()
vols = [float(v) for v in re.findall(r"water volume of alpha.sph (\S+)", log)]
exact = a.width * H * a.thickness
err = (vols[-1] / exact - 1) if vols else float("nan")
report("sphToMesh: integral of alpha.sph within 2%% of the water volume"
       " (%+.2f%%)" % (100 * err), bool(vols) and abs(err) < 0.02,
       "volumes %s, water %g" % (vols, exact))

# sphWallForce: hydrostatic forces on the mesh's thickness
w = a.rho * a.g * a.thickness
for name, comp, exact in (("forceLeft", 1, -0.5 * w * H * H),
                          ("forceRight", 1, 0.5 * w * H * H),
                          ("forceBottom", 2, -w * H * a.width)):
    cols = pp.columns(pp.output(a.sph, name, "force.dat"))
    late = [i for i, t in enumerate(cols[0]) if t >= 0.5]
    mean = sum(cols[comp][i] for i in late) / len(late)
    err = mean / exact - 1
    report("sphWallForce %s: %.4g N within 3%% of the hydrostatic %.4g N"
           " (%+.2f%%)" % (name, mean, exact, 100 * err), abs(err) < 0.03,
           "force %g, expected %g" % (mean, exact))
# and its moment about CofR (0 0 0), the left wall's foot: w H^3/6 on the
# left wall (the force at H/3), -w H W^2/2 on the floor (at W/2)
for name, exact in (("forceLeft", w * H ** 3 / 6),
                    ("forceBottom", -0.5 * w * H * a.width ** 2)):
    cols = pp.columns(pp.output(a.sph, name, "moment.dat"))
    late = [i for i, t in enumerate(cols[0]) if t >= 0.5]
    mean = sum(cols[3][i] for i in late) / len(late)
    err = mean / exact - 1
    report("sphWallForce %s: moment %.4g N m within 3%% of the hydrostatic"
           " %.4g N m (%+.2f%%)" % (name, mean, exact, 100 * err),
           abs(err) < 0.03, "moment %g, expected %g" % (mean, exact))
