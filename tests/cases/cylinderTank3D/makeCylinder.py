#!/usr/bin/python3
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
#
# sphFoam test case: writes constant/triSurface/cylinder.stl, a closed
# cylinder of radius 0.05 m about the vertical axis through (0.12, 0.1),
# from below the floor to above the lid (snappyHexMesh cuts it out)
import math, os
r, cx, cy, z0, z1, n = 0.05, 0.12, 0.1, -0.05, 0.3, 48
os.makedirs("constant/triSurface", exist_ok=True)
def facet(f, a, b, c):
    f.write("facet normal 0 0 0\n outer loop\n")
    for p in (a, b, c):
        f.write("  vertex %.9g %.9g %.9g\n" % p)
    f.write(" endloop\nendfacet\n")
with open("constant/triSurface/cylinder.stl", "w") as f:
    f.write("solid cylinder\n")
    ring = [(cx + r*math.cos(2*math.pi*k/n), cy + r*math.sin(2*math.pi*k/n))
            for k in range(n)]
    for k in range(n):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
        facet(f, (x0, y0, z0), (x1, y1, z0), (x1, y1, z1))
        facet(f, (x0, y0, z0), (x1, y1, z1), (x0, y0, z1))
        facet(f, (cx, cy, z0), (x1, y1, z0), (x0, y0, z0))
        facet(f, (cx, cy, z1), (x0, y0, z1), (x1, y1, z1))
    f.write("endsolid cylinder\n")
