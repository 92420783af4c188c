# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Two runs hold the same particles at one time, bit for bit, whatever
their order in the files (a serial run and a reconstructed parallel one):
the fluid cloud's fields matched by origId, and the boundary densities by
id. One PASS/FAIL line.

    checkSameParticles.py NAME CASE_A CASE_B TIME
"""
import os
import sys

import foamfields as ff

FIELDS = ("position", "U", "UPrev", "rho", "rhoPrev", "p", "mass")


def labels(path):
    return [int(v) for v in ff.read_scalars(path)]


def parts(case, time):
    """The case, or its processor folders if the time is only in those"""
    if os.path.isdir(os.path.join(case, time)):
        return [case]
    procs = sorted(p for p in os.listdir(case) if p.startswith("processor"))
    if not procs:
        raise ValueError("%s has no time %s" % (case, time))
    return [os.path.join(case, p) for p in procs]


def fluid(case, time):
    out = {f: {} for f in FIELDS}
    for part in parts(case, time):
        d = os.path.join(part, time, "lagrangian", "sphCloud")
        if not ff.read_vectors(os.path.join(d, "position")):
            continue  # (OpenFOAM writes no origId of an empty cloud)
        ids = labels(os.path.join(d, "origId"))
        c = ff.cloud(part, time)
        for f in FIELDS:
            for k, v in zip(ids, c[f]):
                if k in out[f]:
                    raise ValueError("%s: particle %d twice" % (case, k))
                out[f][k] = v
    return out


def boundary(case, time):
    """Every part holds every boundary particle: they must agree"""
    out = None
    for part in parts(case, time):
        d = os.path.join(part, time, "uniform", "sphBoundary")
        ids = labels(os.path.join(d, "id"))
        b = {f: dict(zip(ids, ff.read_scalars(os.path.join(d, f))))
             for f in ("rho", "rhoPrev")}
        if out is not None and b != out:
            raise ValueError("%s: the boundary particles of %s differ from"
                             " those of the first part" % (case, part))
        out = b
    return out


def differences(a, b, what):
    out = []
    for field in a:
        A, B = a[field], b[field]
        if set(A) != set(B):
            out.append("%s %s: %d against %d particles, %d in one only"
                       % (what, field, len(A), len(B), len(set(A) ^ set(B))))
            continue
        bad = [k for k in A if A[k] != B[k]]
        if bad:
            out.append("%s %s differs for %d of %d particles (e.g. id %d: "
                       "%r against %r)" % (what, field, len(bad), len(A),
                                           bad[0], A[bad[0]], B[bad[0]]))
    return out


def main(name, caseA, caseB, time):
    fa, fb = fluid(caseA, time), fluid(caseB, time)
    diffs = differences(fa, fb, "fluid")
    diffs += differences(boundary(caseA, time), boundary(caseB, time),
                         "boundary")
    if diffs:
        print("FAIL %s: %s" % (name, "; ".join(diffs)))
    else:
        print("PASS %s (%d fluid particles, bit for bit)"
              % (name, len(fa["rho"])))


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    main(*sys.argv[1:5])
