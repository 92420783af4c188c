# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Checks of a run whose walls move (constant/dynamicMeshDict).

    checkMovingWalls.py rigid NAME SPHCASE MESHCASE TOL
        At every time sphFoam wrote, its boundary particles
        (uniform/sphBoundary/position) are where OpenFOAM's own motion
        solver puts the mesh: the rigid transformation that takes
        MESHCASE's constant/polyMesh/points to its <time>/polyMesh/points
        (moveDynamicMesh's, fitted by least squares, Kabsch), applied to
        the particles' places at the first time, within TOL metres. One
        PASS/FAIL line.

    checkMovingWalls.py inside NAME SPHCASE MESHCASE MARGIN
        At every time, every fluid particle taken back into the tank's
        frame (the inverse of that transformation) lies inside the mesh's
        bounding polygon of its wall faces' points (2D: the plane normal to
        the empty direction), no farther out than MARGIN. One line.

    checkMovingWalls.py displaced NAME SPHCASE MESHCASE AXIS AT TOL [ALONG|- [FROM]]
        A wall patch moved by its pointDisplacement condition (the plane
        AXIS = AT at rest, e.g. a piston): at every time sphFoam wrote, its
        boundary particles (those behind the plane, within the patch's
        extent in the other directions) have moved by what OpenFOAM's
        moveDynamicMesh moved the patch's points (interpolated along the
        patch at the particle's place: a flap's points move by their
        height; along the axis ALONG if given, else the patch's longer
        one, in 3D the displacement not varying across it: pistons side
        by side), within TOL metres; from the written time FROM on if
        given (a condition that displaces the patch at the first time, where
        moveDynamicMesh has the mesh at rest). One line.

    checkMovingWalls.py above NAME SPHCASE AXIS AT
        A flume's floor, the plane AXIS = AT: at every time sphFoam wrote,
        every fluid particle lies above it (a paddle drawn back must not
        let water out under it). Says how far the water went behind the
        paddle's place at rest (x < 0). One line.

    checkMovingWalls.py absorber NAME SPHCASE PATCH MAX
        An absorbing wall (uniform/sphState, absorbingWalls/PATCH): at every
        time written after the first its displacement X (each paddle's) is
        there and |X| <= MAX metres (still water must not make it drift).
        One line.

    checkMovingWalls.py insideBox NAME SPHCASE MESHCASE MARGIN
        A 3D tank: at every time sphFoam wrote, every fluid particle taken
        back to the tank at rest (the rigid transformation fitted to
        moveDynamicMesh's points) is within MARGIN of the box of the mesh
        at rest. One line.

    checkMovingWalls.py comoving NAME SPHCASE VX VY VZ H TOL
        A tank moving at the uniform velocity V with water that starts at
        V: at every time after the first the water's velocity relative to
        the tank is below TOL sqrt(g H), and the boundary particles have
        moved by V t exactly (to 1e-9 m). One line each.

    checkMovingWalls.py gauges NAME SPHCASE VX VY VZ X Y H TOL
        Two sphInterfaceHeight gauges at (X, Y) in that tank, which sits on
        y = 0 at the start with still water H deep, gravity along -y:
        gaugeFixed (fixed in space) reads hB = H, hL = H - (Y - VY t) and
        the surface at (X, VY t + H); gaugeMoving (fixedLocations false)
        reads hB = H, hL = H - Y and the surface at (X + VX t, VY t + H);
        each within TOL m at every line of its height.dat and position.dat.
        One line each.
"""
import math
import os
import re
import sys

import numpy as np

import foamfields as ff


def points(path):
    return np.array(ff.read_vectors(path))


def mesh_points(case, time):
    d = "constant" if time is None else time
    return points(os.path.join(case, d, "polyMesh", "points"))


def kabsch(a, b):
    """Rotation R and translation t with b = R a + t (least squares)."""
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    h = (a - ca).T @ (b - cb)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T))
    D = np.diag([1.0, 1.0, d])
    r = vt.T @ D @ u.T
    return r, cb - r @ ca


def boundary_positions(case, time):
    return points(os.path.join(case, time, "uniform", "sphBoundary",
                               "position"))


def written_times(case):
    return [t for t in ff.times(case)
            if os.path.exists(os.path.join(case, t, "uniform", "sphBoundary",
                                           "position"))
            or os.path.exists(os.path.join(case, t, "uniform", "sphBoundary",
                                           "position.gz"))]


def rigid(name, sph, meshcase, tol):
    p0 = mesh_points(meshcase, None)
    times = written_times(sph)
    b0 = boundary_positions(sph, times[0])
    worst, where, n = 0.0, None, 0
    for t in times[1:]:
        if not os.path.isdir(os.path.join(meshcase, t, "polyMesh")):
            print("FAIL %s: no moved mesh at time %s in %s" % (name, t,
                                                             meshcase))
            return
        r, c = kabsch(p0, mesh_points(meshcase, t))
        expect = b0 @ r.T + c
        err = np.abs(boundary_positions(sph, t) - expect).max()
        if err > worst:
            worst, where = err, t
        n += 1
    ok = n > 0 and worst <= tol
    print("%s %s (%d times, %d boundary particles, largest difference "
          "%.3g m at t = %s)" % ("PASS" if ok else "FAIL", name, n, len(b0),
                                 worst, where))


def inside(name, sph, meshcase, margin):
    from matplotlib.path import Path
    p0 = mesh_points(meshcase, None)
    lo, hi = p0.min(axis=0), p0.max(axis=0)
    empty = int(np.argmin(hi - lo))
    plane = [k for k in range(3) if k != empty]
    # The outline of the tank: the convex hull of its points in the plane
    # (the tutorial's tank is convex)
    xy = p0[:, plane]
    hull = convex_hull(xy)
    outline = Path(hull)
    times = written_times(sph)
    worst, where, n = 0.0, None, 0
    for t in times:
        r, c = kabsch(p0, mesh_points(meshcase, t)) \
            if t != times[0] else (np.eye(3), np.zeros(3))
        x = np.array(ff.cloud(sph, t)["position"])
        # r is orthogonal: x = r b + c, so b = r^T (x - c)
        q = ((x - c) @ r)[:, plane]
        out = ~outline.contains_points(q)
        if out.any():
            d = distance_outside(q[out], hull)
            if d.max() > worst:
                worst, where = d.max(), t
        n += 1
    ok = worst <= margin and n > 0
    print("%s %s (%d times, farthest out of the tank %.3g m%s)" % (
        "PASS" if ok else "FAIL", name, n, worst,
        "" if where is None else " at t = %s" % where))


def inside_box(name, sph, meshcase, margin):
    """Every fluid particle, taken back to the tank at rest (the rigid
    transformation fitted to the moved mesh's points), within the box of
    the mesh at rest (3D tanks; for a box-shaped tank its very walls)."""
    p0 = mesh_points(meshcase, None)
    lo, hi = p0.min(axis=0), p0.max(axis=0)
    times = written_times(sph)
    worst, where, n = 0.0, None, 0
    for t in times:
        r, c = kabsch(p0, mesh_points(meshcase, t)) \
            if t != times[0] else (np.eye(3), np.zeros(3))
        q = (np.array(ff.cloud(sph, t)["position"]) - c) @ r
        out = np.maximum(lo - q, q - hi).max()
        if out > worst:
            worst, where = out, t
        n += 1
    ok = worst <= margin and n > 0
    print("%s %s (%d times, farthest out of the tank's box %.3g m%s)" % (
        "PASS" if ok else "FAIL", name, n, worst,
        "" if where is None else " at t = %s" % where))


def convex_hull(pts):
    pts = sorted(set(map(tuple, np.round(pts, 12))))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def distance_outside(q, hull):
    d = np.full(len(q), np.inf)
    for a, b in zip(hull, np.roll(hull, -1, axis=0)):
        ab = b - a
        s = np.clip(((q - a) @ ab) / (ab @ ab), 0, 1)
        d = np.minimum(d, np.linalg.norm(q - (a + s[:, None] * ab), axis=1))
    return d


def displaced(name, sph, meshcase, axis, at, tol, along=None, start=None):
    p0 = mesh_points(meshcase, None)
    onPatch = np.abs(p0[:, axis] - at) < 1e-9
    others = [k for k in range(3) if k != axis]
    lo, hi = p0[onPatch].min(axis=0), p0[onPatch].max(axis=0)
    times = written_times(sph)
    b0 = boundary_positions(sph, times[0])
    behind = b0[:, axis] < at
    for k in others:
        span = hi[k] - lo[k]
        if span > 0:
            behind &= (b0[:, k] > lo[k]) & (b0[:, k] < hi[k])
    # The patch's points along it (one side of a 2D mesh's thickness; in
    # 3D the row at the lowest other coordinate, along an axis given, the
    # displacement not varying across it): a particle takes their
    # displacement interpolated at its place
    if along is None:
        along = max(others, key=lambda k: hi[k] - lo[k])
    side = [k for k in others if k != along][0]
    order = np.nonzero(np.abs(p0[onPatch][:, side] - lo[side]) < 1e-9)[0]
    order = order[np.argsort(p0[onPatch][order, along])]
    s_ = p0[onPatch][order, along]
    # From the first time, or from a later one (a condition that displaces
    # the patch at the first time already, where moveDynamicMesh has the
    # mesh at rest)
    first = times.index(start) if start is not None else 0
    if first:
        pStart = mesh_points(meshcase, times[first])[onPatch][order]
    else:
        pStart = p0[onPatch][order]
    bStart = boundary_positions(sph, times[first])[behind]
    worst, where, n, largest = 0.0, None, 0, 0.0
    for t in times[first + 1:]:
        if not os.path.isdir(os.path.join(meshcase, t, "polyMesh")):
            print("FAIL %s: no moved mesh at time %s" % (name, t))
            return
        d = mesh_points(meshcase, t)[onPatch][order] - pStart
        expect = np.stack([np.interp(b0[behind, along], s_, d[:, k])
                           for k in range(3)], axis=1)
        moved = boundary_positions(sph, t)[behind] - bStart
        err = np.abs(moved - expect).max()
        largest = max(largest, np.linalg.norm(d, axis=1).max())
        if err > worst:
            worst, where = err, t
        n += 1
    ok = n > 0 and behind.sum() > 0 and worst <= tol and largest > 0
    print("%s %s (%d particles, %d times, the patch moved up to %.3g m, "
          "largest difference %.3g m at t = %s)"
          % ("PASS" if ok else "FAIL", name, behind.sum(), n, largest, worst,
             where))


def above(name, sph, axis, at):
    times = written_times(sph)
    lowest, back = math.inf, math.inf
    for t in times:
        r = np.array(ff.cloud(sph, t)["position"])
        lowest = min(lowest, r[:, axis].min())
        back = min(back, r[:, 0].min())
    ok = lowest > at and len(times) > 1
    print("%s %s (%d times, lowest particle %.4g m above the floor, the "
          "water %.4g m behind the paddle's place at rest)"
          % ("PASS" if ok else "FAIL", name, len(times), lowest - at,
             max(0.0, -back)))


def absorber(name, sph, patch, largest):
    times = written_times(sph)[1:]
    moves = []
    for t in times:
        text = open(os.path.join(sph, t, "uniform", "sphState")).read()
        m = re.search(r"absorbingWalls\s*\{\s*%s\s*\{[^}]*?\bX\s+([^;]+);"
                      % re.escape(patch), text)
        if not m:
            print("FAIL %s: no absorbingWalls/%s in the state at %s"
                  % (name, patch, t))
            return
        # Each paddle's: a list N(x ...), or one value
        value = m.group(1).strip()
        if "(" in value:
            value = value[value.index("(") + 1:value.rindex(")")]
        moves.append(max(abs(float(x)) for x in value.split()))
    ok = len(moves) > 0 and max(moves) <= largest
    print("%s %s (%d times, largest |X| %.3g m, at most %g)"
          % ("PASS" if ok else "FAIL", name, len(moves),
             max(moves) if moves else float("nan"), largest))


def comoving(name, sph, v, H, tol):
    times = written_times(sph)
    v = np.array(v)
    scale = math.sqrt(9.81 * H)
    worst, where = 0.0, None
    for t in times[1:]:
        u = np.array(ff.cloud(sph, t)["U"])
        rel = np.linalg.norm(u - v, axis=1).max() / scale
        if rel > worst:
            worst, where = rel, t
    ok = worst <= tol and len(times) > 1
    print("%s %s: water at rest in the moving tank (largest |u - V| %.3g "
          "sqrt(g H) at t = %s, %d times)" % ("PASS" if ok else "FAIL", name,
                                              worst, where, len(times) - 1))
    b0 = boundary_positions(sph, times[0])
    moved = 0.0
    for t in times[1:]:
        expect = b0 + float(t) * v
        moved = max(moved, np.abs(boundary_positions(sph, t)
                                  - expect).max())
    ok = moved <= 1e-9
    print("%s %s: boundary particles moved by V t (largest difference "
          "%.3g m)" % ("PASS" if ok else "FAIL", name, moved))


def gauge_table(sph, gauge, name):
    path = os.path.join(sph, "postProcessing", gauge, "0", name)
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(v) for v in
                         line.replace("(", " ").replace(")", " ").split()])
    return np.array(rows)


def gauges(name, sph, v, x, y, H, tol):
    for gauge, fixed in (("gaugeFixed", True), ("gaugeMoving", False)):
        height = gauge_table(sph, gauge, "height.dat")
        position = gauge_table(sph, gauge, "position.dat")
        t = height[:, 0]
        hL = H - (y - v[1] * t) if fixed else H - y + 0 * t
        surface = np.column_stack(
            (x + (0 if fixed else v[0]) * t, v[1] * t + H))
        worst = max(np.abs(height[:, 1] - H).max(),
                    np.abs(height[:, 2] - hL).max(),
                    np.abs(position[:, 1:3] - surface).max())
        ok = worst <= tol and len(t) > 1 and t[-1] > 0
        print("%s %s: %s (%s) reads the still depth where the tank is "
              "(largest difference %.3g m, %d times to %g s)"
              % ("PASS" if ok else "FAIL", name, gauge,
                 "fixed in space" if fixed else "moving with the tank",
                 worst, len(t), t[-1]))


if __name__ == "__main__":
    mode, name = sys.argv[1], sys.argv[2]
    if mode == "rigid":
        rigid(name, sys.argv[3], sys.argv[4], float(sys.argv[5]))
    elif mode == "insideBox":
        inside_box(name, sys.argv[3], sys.argv[4], float(sys.argv[5]))
    elif mode == "inside":
        inside(name, sys.argv[3], sys.argv[4], float(sys.argv[5]))
    elif mode == "displaced":
        extra = sys.argv[8:] + ["-", "-"]
        displaced(name, sys.argv[3], sys.argv[4], int(sys.argv[5]),
                  float(sys.argv[6]), float(sys.argv[7]),
                  None if extra[0] == "-" else int(extra[0]),
                  None if extra[1] == "-" else extra[1])
    elif mode == "above":
        above(name, sys.argv[3], int(sys.argv[4]), float(sys.argv[5]))
    elif mode == "gauges":
        gauges(name, sys.argv[3], [float(a) for a in sys.argv[4:7]],
               float(sys.argv[7]), float(sys.argv[8]), float(sys.argv[9]),
               float(sys.argv[10]))
    elif mode == "absorber":
        absorber(name, sys.argv[3], sys.argv[4], float(sys.argv[5]))
    elif mode == "comoving":
        comoving(name, sys.argv[3], [float(x) for x in sys.argv[4:7]],
                 float(sys.argv[7]), float(sys.argv[8]))
    else:
        sys.exit("unknown mode " + mode)
