# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Checks of a run with a floating body that heaves (rigidBodyMotion, one
prismatic joint along AXIS), the body a box X0 < x < X1, Y0 < y < Y1 (the
plane of a 2D case, z empty) at the start.

    checkFloatingBody.py follows NAME CASE AXIS X0 Y0 X1 Y1 TOL
        At every time sphFoam wrote, each boundary particle of the body
        (inside the box at the start) has moved by q along AXIS, q the
        joint's state OpenFOAM's model wrote in <time>/uniform/
        rigidBodyMotionState, within TOL metres; every other boundary
        particle stands still. One PASS/FAIL line.

    checkFloatingBody.py inside NAME CASE AXIS X0 Y0 X1 Y1 MARGIN
        At every time, no fluid particle is inside the body's box where q
        has moved it, farther in than MARGIN. One line.

    checkFloatingBody.py bodyFile NAME CASE FILE AXIS START TOL
        The rows of sphBodyMotion's FILE (below CASE) at the times sphFoam
        wrote: the body origin's place along AXIS is START + q, its
        velocity qDot, of OpenFOAM's state at that time, within TOL; the
        other components of the place and of the rotation stay as they
        started. One line.

    checkFloatingBody.py sameHeave NAME RIGID SIXDOF AXIS START TOL
        The same box moved by rigidBodyMotion in case RIGID and by
        sixDoFRigidBodyMotion (its centre on a line along AXIS, starting
        at START) in case SIXDOF: at every time both wrote, the centre's
        place less START is the rigid body's q within TOL, and the boundary
        particles of the two runs are within TOL of each other. One line.

    checkFloatingBody.py momentum NAME CASE FORCE BODY MASS THICKNESS TOL
        Momentum is exchanged without loss: from the first written time
        that BODY has a row of to each later one, the change of the water's momentum (the
        cloud's mass times U, on the mesh's THICKNESS) and the body's (its
        MASS times the velocity of its frame's origin, its centre of mass,
        from sphBodyMotion's file BODY) equals gravity's impulse on both
        less the impulse of the water's force on the fixed walls
        (sphWallForce's FORCE, every step, trapezoidal), within TOL times
        the body's largest momentum (each of x and y). One line.

    checkFloatingBody.py swayPitch NAME CASE X0 Y0 Z0 X1 Y1 Z1 OX OY OZ TOL
        A 3D body (the box X0..X1, Y0..Y1, Z0..Z1 at the start) on a
        composite joint (Py, Ry) about its frame's origin O, as OpenFOAM's
        floatingObject: at every time, its boundary particles are moved
        rigidly (the least-squares rotation R and shift of them, Kabsch,
        leave no residual above TOL), R turns about y by the joint's q[1]
        and O moves by q[0] along y (both within TOL), and every other
        boundary particle stands still. One line.

    checkFloatingBody.py rest NAME CASE AXIS X0 Y0 X1 Y1 MASS THICKNESS
            WIDTH FROM TO TOL [RHO0]
        Archimedes: the body of MASS (over the mesh's THICKNESS) floats at
        rest where the water it displaces weighs as much, its draft
        d = MASS/(RHO0 X THICKNESS) with X = X1 - X0, in a tank of WIDTH
        holding the fluid particles' volume (their mass over RHO0): its
        bottom at rest L - d below the still level L = (A + X d)/WIDTH, A
        the water's area (the fluid particles' mass over RHO0: a 2D case's
        particles carry their mass per metre of depth). The mean of q over FROM <= t <= TO (trapezoidal,
        whole oscillations) puts its bottom within TOL of that draft
        (relative). One line.
"""

import os
import re
import sys

import numpy as np

import foamfields as ff
from checkMovingWalls import kabsch


def state_values(case, time, key, file="rigidBodyMotionState"):
    """The numbers of entry KEY of a body state file in <time>/uniform (a
    list's size left out)."""
    path = os.path.join(case, time, "uniform", file)
    with open(path) as f:
        for line in f:
            words = line.split(None, 1)
            if len(words) == 2 and words[0] == key:
                value = re.sub(r"^\s*\d+\s*\(", "(", words[1])
                return [float(w) for w in
                        re.sub(r"[();]", " ", value).split()]
    raise ValueError("no %s in %s" % (key, path))


def state_qs(case, time):
    return state_values(case, time, "q")


def state_q(case, time):
    return state_qs(case, time)[0]


def boundary(case, time):
    d = os.path.join(case, time, "uniform", "sphBoundary")
    r = np.array(ff.read_vectors(os.path.join(d, "position")))
    ids = np.array(ff.read_scalars(os.path.join(d, "id")), dtype=int)
    return r[np.argsort(ids)]


def written_times(case):
    return [t for t in ff.times(case)
            if os.path.exists(os.path.join(case, t, "uniform",
                                           "rigidBodyMotionState"))
            and os.path.isdir(os.path.join(case, t, "lagrangian"))]


def box_args(args):
    axis = "xyz".index(args[0])
    x0, y0, x1, y1 = map(float, args[1:5])
    return axis, (x0, y0, x1, y1)


def in_box(r, box, shift, margin=0.0):
    x0, y0, x1, y1 = box
    x, y = r[:, 0] - shift[0], r[:, 1] - shift[1]
    return ((x > x0 + margin) & (x < x1 - margin)
            & (y > y0 + margin) & (y < y1 - margin))


def report_moved(name, times, body, worst, where, tol, unit):
    """The line of a check that the body's particles moved as they should
    at every written time but the first."""
    ok = len(times) > 1 and body.sum() > 0 and worst <= tol
    print("%s %s (%d times, %d of the body's boundary particles, largest "
          "difference %.3g%s at t = %s)"
          % ("PASS" if ok else "FAIL", name, len(times) - 1, body.sum(),
             worst, unit, where))


def follows(name, case, args):
    axis, box = box_args(args)
    tol = float(args[5])
    times = written_times(case)
    b0 = boundary(case, times[0])
    body = in_box(b0, box, (0, 0))
    worst, where = 0.0, None
    for t in times[1:]:
        move = np.zeros(3)
        move[axis] = state_q(case, t)
        err = np.abs(boundary(case, t) - b0 - np.outer(body, move)).max()
        if err > worst:
            worst, where = err, t
    report_moved(name, times, body, worst, where, tol, " m")


def inside(name, case, args):
    axis, box = box_args(args)
    margin = float(args[5])
    worst, n = 0, 0
    for t in written_times(case):
        shift = np.zeros(3)
        shift[axis] = state_q(case, t)
        r = np.array(ff.cloud(case, t)["position"])
        worst = max(worst, int(in_box(r, box, shift, margin).sum()))
        n += 1
    ok = n > 0 and worst == 0
    print("%s %s (at most %d fluid particles inside it at %d times)"
          % ("PASS" if ok else "FAIL", name, worst, n))


def body_file(name, case, args):
    path = os.path.join(case, args[0])
    axis = "xyz".index(args[1])
    start, tol = float(args[2]), float(args[3])
    rows = np.loadtxt(path, comments="#", ndmin=2)
    worst, n = 0.0, 0
    for t in written_times(case)[1:]:
        k = np.flatnonzero(np.abs(rows[:, 0] - float(t)) < 1e-9)
        if len(k) != 1:
            continue
        row = rows[k[0]]
        place, turn, v = row[1:4], row[4:7], row[7:10]
        others = [place[j] - rows[0, 1 + j] for j in range(3) if j != axis]
        errs = [abs(place[axis] - start - state_q(case, t)),
                abs(v[axis] - state_values(case, t, "qDot")[0]),
                np.abs(others).max(), np.abs(turn).max()]
        worst = max(worst, max(errs))
        n += 1
    ok = n > 1 and worst <= tol
    print("%s %s (%d written times in %s, largest difference %.3g)"
          % ("PASS" if ok else "FAIL", name, n, args[0], worst))


def same_heave(name, rigid, args):
    six = args[0]
    axis, start, tol = "xyz".index(args[1]), float(args[2]), float(args[3])
    worstQ, worstB, n = 0.0, 0.0, 0
    for t in written_times(rigid)[1:]:
        if not os.path.isdir(os.path.join(six, t, "uniform")):
            continue
        q6 = state_values(six, t, "centreOfRotation",
                          "sixDoFRigidBodyMotionState")[axis] - start
        worstQ = max(worstQ, abs(q6 - state_q(rigid, t)))
        worstB = max(worstB,
                     np.abs(boundary(rigid, t) - boundary(six, t)).max())
        n += 1
    ok = n > 1 and max(worstQ, worstB) <= tol
    print("%s %s (%d times: heave within %.3g m, boundary particles within "
          "%.3g m)" % ("PASS" if ok else "FAIL", name, n, worstQ, worstB))


def rows_at(rows, t):
    k = np.flatnonzero(np.abs(rows[:, 0] - t) < 1e-9)
    return rows[k[0]] if len(k) == 1 else None


def momentum(name, case, args):
    force = np.loadtxt(os.path.join(case, args[0]), comments="#", ndmin=2)
    body = np.loadtxt(os.path.join(case, args[1]), comments="#", ndmin=2)
    mass, thickness, tol = map(float, args[2:5])
    with open(os.path.join(case, "constant", "g")) as f:
        text = f.read()
    g = np.array(text.split("value")[1].split("(")[1].split(")")[0].split(),
                 float)
    times = written_times(case)
    total0 = None
    worst, scale, n = np.zeros(2), 0.0, 0
    for t in times:
        c = ff.cloud(case, t)
        m = np.array(c["mass"])*thickness
        water = (m[:, None]*np.array(c["U"])).sum(axis=0)
        tv = float(t)
        row = rows_at(body, tv)
        if row is None:
            continue
        pb = mass*row[7:10]
        scale = max(scale, np.abs(pb[:2]).max())
        total = water + pb
        if total0 is None:
            total0, t0, mTotal = total, tv, m.sum() + mass
            continue
        k = (force[:, 0] > t0 - 1e-12) & (force[:, 0] <= tv + 1e-12)
        impulse = np.trapz(force[k, 1:4], force[k, 0], axis=0)
        expect = mTotal*g*(tv - t0) - impulse
        worst = np.maximum(worst, np.abs((total - total0 - expect)[:2]))
        n += 1
    err = worst.max()/scale if scale > 0 else np.inf
    ok = n > 0 and err <= tol
    print("%s %s (%d times: largest imbalance x %.3g, y %.3g N s, %.2g of "
          "the body's largest momentum %.3g N s)"
          % ("PASS" if ok else "FAIL", name, n, worst[0], worst[1], err,
             scale))


def sway_pitch(name, case, args):
    lo, hi = np.array(args[0:3], float), np.array(args[3:6], float)
    origin = np.array(args[6:9], float)
    tol = float(args[9])
    times = written_times(case)
    b0 = boundary(case, times[0])
    body = np.all((b0 > lo - 1e-9) & (b0 < hi + 1e-9), axis=1)
    worst, where = 0.0, None
    for t in times[1:]:
        q = state_qs(case, t)
        b = boundary(case, t)
        r, c = kabsch(b0[body], b[body])
        errs = [
            np.abs(b0[body] @ r.T + c - b[body]).max(),
            abs(abs(np.arctan2(r[0, 2], r[0, 0])) - abs(q[1])),
            np.abs(r @ origin + c - origin - np.array([0, q[0], 0])).max(),
            np.abs(b[~body] - b0[~body]).max()]
        if max(errs) > worst:
            worst, where = max(errs), t
    report_moved(name, times, body, worst, where, tol, "")


def rest(name, case, args):
    axis, box = box_args(args)
    mass, thickness, width, t0, t1, tol = map(float, args[5:11])
    rho0 = float(args[11]) if len(args) > 11 else 1000.0
    times = written_times(case)
    # (a 2D case's particles carry their mass per metre of depth)
    water = np.sum(ff.cloud(case, times[0])["mass"])/rho0
    x0, y0, x1, y1 = box
    draft = mass/(rho0*(x1 - x0)*thickness)
    level = (water + (x1 - x0)*draft)/width
    q_rest = level - draft - y0
    t = np.array([float(x) for x in times])
    q = np.array([state_q(case, x) for x in times])
    m = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
    if m.sum() < 3:
        print("FAIL %s: fewer than 3 writes from %g to %g s" % (name, t0, t1))
        return
    mean = np.trapz(q[m], t[m])/(t[m][-1] - t[m][0])
    measured = level - (y0 + mean)
    err = measured/draft - 1
    ok = abs(err) <= tol
    print("%s %s: draft %.4f m against Archimedes' %.4f m (%+.1f %%, within "
          "%g %%; mean over %g-%g s, heave from %.4f to %.4f m)"
          % ("PASS" if ok else "FAIL", name, measured, draft, 100*err,
             100*tol, t0, t1, q[m].min(), q[m].max()))


def main(argv):
    kind, name, case = argv[1:4]
    {"follows": follows, "inside": inside, "rest": rest,
     "swayPitch": sway_pitch, "bodyFile": body_file,
     "sameHeave": same_heave, "momentum": momentum}[kind](
        name, case, argv[4:])


if __name__ == "__main__":
    main(sys.argv)
