# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Seeding of tests/cases/cylinderTank3D (a snappyHexMesh mesh with a
cylinder of radius R about the vertical axis through (cx, cy) standing in
the water): no fluid particle inside the cylinder or outside the tank,
fluid only where the water was set, a ring of boundary particles inside
the cylinder's wall at every height of the water: PASS/FAIL lines."""
import argparse
import math
import os
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--dx", type=float, default=0.01)
ap.add_argument("--radius", type=float, default=0.05)
ap.add_argument("--axis", type=float, nargs=2, default=(0.12, 0.1))
ap.add_argument("--tank", type=float, nargs=3, default=(0.4, 0.2, 0.25))
ap.add_argument("--water", type=float, nargs=2, default=(0.25, 0.15),
                help="length (x) and depth (z) set by setFields")
ap.add_argument("--time", default="0",
                help="the time of the VTK file (later: only the checks"
                     " that hold after the water has moved)")
ap.add_argument("--still", type=float, metavar="DEPTH",
                help="still water DEPTH deep: at rest at TIME (largest"
                     " speed below 1 %% of sqrt(g DEPTH))")
a = ap.parse_args()


def report(name, ok, why=""):
    # named by the time, as a script checks one case at several
    name = "%s (t = %s)" % (name, a.time)
    print(("PASS %s" % name) if ok else ("FAIL %s: %s" % (name, why)))


vtkDir = os.path.join(a.case, "VTK")
reader = vtk.vtkXMLPolyDataReader()
reader.SetFileName(os.path.join(vtkDir, "sphFoam_%s.vtp" % a.time))
reader.Update()
data = reader.GetOutput()
x = vtk_to_numpy(data.GetPoints().GetData())
kind = vtk_to_numpy(data.GetPointData().GetArray("type"))
fluid, b = x[kind == 0], x[kind == 1]
dx, R = a.dx, a.radius
rf = np.hypot(fluid[:, 0] - a.axis[0], fluid[:, 1] - a.axis[1])
rb = np.hypot(b[:, 0] - a.axis[0], b[:, 1] - a.axis[1])

# Still water must keep off the wall itself: none inside the STL's 48
# facets (their inscribed circle); else none deeper than dx/2
limit, what = ((R * math.cos(math.pi / 48), "its facets") if a.still
               else (R - 0.5*dx, "R - dx/2"))
inside = int((rf < limit).sum())
report("no fluid particle inside the cylinder (%d of %d within %s;"
       " nearest %.4f m from its axis, R = %.3f m)"
       % (inside, len(fluid), what, rf.min(), R), inside == 0)
outside = int(((fluid < 0) | (fluid > np.array(a.tank))).any(axis=1).sum())
report("no fluid particle outside the tank (%d)" % outside, outside == 0)
if a.still:
    speed = np.linalg.norm(
        vtk_to_numpy(data.GetPointData().GetArray("U"))[kind == 0], axis=1)
    scale = math.sqrt(9.81 * a.still)
    report("at rest at t = %s: largest speed %.2g sqrt(g H) (below 0.01)"
           % (a.time, speed.max() / scale), speed.max() < 0.01 * scale,
           "%.4g m/s" % speed.max())
if a.time != "0":
    raise SystemExit(0)
dry = int(((fluid[:, 0] > a.water[0] + dx)
           | (fluid[:, 2] > a.water[1] + dx)).sum())
report("fluid only where the water was set (%d beyond it by more than dx)"
       % dry, dry == 0)
levels = np.unique(np.round((fluid[:, 2] - 0.5*dx)/dx))
ring = 2*math.pi*(R - 0.5*dx)/dx
worst = min(int(((rb < R) & (rb > R - 3*dx)
                 & (np.abs(b[:, 2] - (k + 0.5)*dx) < 0.5*dx)).sum())
            for k in levels)
report("boundary particles line the cylinder at each of the %d water levels"
       " (at least %d per level, a ring of %.0f)" % (len(levels), worst, ring),
       worst >= 0.8*ring)
