# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""OpenFOAM's own sets and probes on the fields sphFoam computes from the
particles, in OpenFOAM's laminar/damBreak (water column H high, 0.1461 m
wide): its sampleSets write at every step, gauge_1 (x = 0.02 m, in the
column) wet and gauge_2 (x = 0.2 m, beyond it) dry at the first step; the
level that a column of alpha.water at x = 0.02 m gives at time T is the
particles' own there (within 1.5 dx); OpenFOAM's probe of p_rgh in the
still column at the first step is rho g H (within 5 %), p the
hydrostatic pressure at its depth.

    checkFoamSampling.py CASE H DX T
    checkFoamSampling.py --same NAME CASE_A CASE_B FILE

With --same, the vtk sets file FILE holds the same value at each point in
both cases (OpenFOAM's face sets of a decomposed case may hold a point
twice, at a processor face: the points are compared as a set).
"""
import os
import sys

import foamfields as ff

RHO, G = 1000.0, 9.81


def report(name, ok, detail):
    print("%s %s%s" % ("PASS" if ok else "FAIL", name,
                       (" (%s)" if ok else ": %s") % detail))


def vtkValues(path):
    """The point values of an OpenFOAM sets file in vtk format"""
    lines = open(path).read().split("\n")
    k = next(i for i, l in enumerate(lines) if l.startswith("alpha.water"))
    return [float(v) for v in " ".join(lines[k + 1:]).split()]


def vtkPoints(path):
    """{point: value} of an OpenFOAM sets file in vtk format"""
    lines = open(path).read().split("\n")
    n = int(next(l for l in lines if l.startswith("POINTS")).split()[1])
    k = next(i for i, l in enumerate(lines) if l.startswith("POINTS"))
    points = [tuple(l.split()) for l in lines[k + 1:k + 1 + n]]
    return dict(zip(points, vtkValues(path)))


def same(name, a, b, f):
    A, B = vtkPoints(os.path.join(a, f)), vtkPoints(os.path.join(b, f))
    report(name, A == B, "%d points" % len(A) if A == B else
           "%d against %d points, %d differ"
           % (len(A), len(B), sum(A.get(k) != v for k, v in B.items())))


def probe(path):
    rows = [l.split() for l in open(path) if l.strip() and l[0] != "#"]
    return [(float(r[0]), float(r[1])) for r in rows]


def main(case, H, dx, T):
    H, dx, T = float(H), float(dx), float(T)
    sets = os.path.join(case, "postProcessing", "sampleSets")
    times = sorted(os.listdir(sets), key=float)
    log = open(os.path.join(case, "log.sphFoam")).read()
    steps = int(log.rsplit("step = ", 1)[1].split()[0])
    report("sampleSets wrote at every step", len(times) >= steps,
           "%d times, %d steps" % (len(times), steps))
    first = os.path.join(sets, times[0])
    wet = vtkValues(os.path.join(first, "gauge_1_alpha.water.vtk"))
    dry = vtkValues(os.path.join(first, "gauge_2_alpha.water.vtk"))
    report("sampleSets at t = %s: gauge_1 in the water, gauge_2 dry"
           % times[0], min(wet) > 0.9 and max(dry) < 0.05,
           "alpha.water %.3f to %.3f and %.3f to %.3f"
           % (min(wet), max(wet), min(dry), max(dry)))

    column = os.path.join(case, "postProcessing", "levelColumn", "%g" % T,
                          "column_alpha.water.xy")
    rows = [[float(v) for v in l.split()] for l in open(column)
            if l.strip()]
    level = sum(a for _, a in rows)*(rows[1][0] - rows[0][0])
    cloud = ff.cloud(case, "%g" % T)
    top = max(r[1] for r in cloud["position"] if abs(r[0] - 0.02) < dx)
    report("the level from alpha.water at x = 0.02 m, t = %g, is the"
           " particles'" % T, abs(level - (top + 0.5*dx)) < 1.5*dx,
           "%.4f m, the particles' top + dx/2 %.4f m"
           % (level, top + 0.5*dx))

    t0, pRgh = probe(os.path.join(case, "postProcessing", "probesP", "0",
                                  "p_rgh"))[0]
    _, p = probe(os.path.join(case, "postProcessing", "probesP", "0",
                              "p"))[0]
    ok = abs(pRgh/(RHO*G*H) - 1) < 0.05 \
        and abs(p/(RHO*G*(H - 0.05)) - 1) < 0.05
    report("OpenFOAM's probes at t = %g: p_rgh = rho g H, p = rho g"
           " (H - y)" % t0, ok, "p_rgh %.0f Pa for %.0f, p %.0f Pa for %.0f"
           % (pRgh, RHO*G*H, p, RHO*G*(H - 0.05)))


if __name__ == "__main__":
    if sys.argv[1] == "--same":
        same(*sys.argv[2:])
    else:
        main(*sys.argv[1:])
