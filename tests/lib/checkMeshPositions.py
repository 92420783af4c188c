# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""The particles' places as OpenFOAM's own tools see them (the lagrangian
`positions` file, which OpenFOAM computes from each particle's cell and
barycentric coordinates) are those of a reference run, matched by origId,
within TOL metres: a reconstructed parallel run against the serial one.
One PASS/FAIL line.

    checkMeshPositions.py NAME CASE_REF CASE TIME [TOL]
"""
import os
import re
import sys

import foamfields as ff

POINT = re.compile(r"^\(\s*(\S+)\s+(\S+)\s+(\S+)\s*\)\s+-?\d+")


def positions(case, time):
    """origId: the point OpenFOAM places the particle at"""
    d = os.path.join(case, time, "lagrangian", "sphCloud")
    points = []
    with open(os.path.join(d, "positions")) as f:
        for line in f:
            m = POINT.match(line)
            if m:
                points.append(tuple(float(v) for v in m.groups()))
    ids = [int(v) for v in ff.read_scalars(os.path.join(d, "origId"))]
    if len(ids) != len(points):
        raise ValueError("%s: %d positions for %d origIds"
                         % (d, len(points), len(ids)))
    return dict(zip(ids, points))


def main(name, ref, case, time, tol=1e-9):
    a, b = positions(ref, time), positions(case, time)
    if set(a) != set(b):
        print("FAIL %s: %d against %d particles" % (name, len(a), len(b)))
        return
    dist = {k: sum((x - y)**2 for x, y in zip(a[k], b[k]))**0.5 for k in a}
    far = [k for k in dist if dist[k] > tol]
    worst = max(dist, key=dist.get)
    if far:
        print("FAIL %s: %d of %d particles more than %g m from the"
              " reference's place (id %d by %.3g m)"
              % (name, len(far), len(a), tol, worst, dist[worst]))
    else:
        print("PASS %s (%d particles, largest distance %.3g m)"
              % (name, len(a), dist[worst]))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4],
         *[float(v) for v in sys.argv[5:]])
