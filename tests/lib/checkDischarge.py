# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""A discharge.dat (sphDischarge or discharge) integrated over the run,
sum of Q (t_k - t_k-1) over its rows up to the last time of the
volume.dat of the same run, times RHO0, is the mass that volume.dat says
went out by then, to TOL relative. One PASS/FAIL line.

    checkDischarge.py NAME DISCHARGE_DAT VOLUME_DAT RHO0 TOL
"""
import sys

name, qPath, vPath = sys.argv[1], sys.argv[2], sys.argv[3]
rho0, tol = float(sys.argv[4]), float(sys.argv[5])


def rows(path):
    return [[float(v) for v in line.split()] for line in open(path)
            if line.strip() and not line.startswith("#")]


q, v = rows(qPath), rows(vPath)
end = v[-1][0] if v else 0.0
passed, before = 0.0, 0.0
for r in q:
    if r[0] > end * (1 + 1e-12):
        break
    passed += r[1] * (r[0] - before)
    before = r[0]
passed *= rho0
out = v[-1][4] if v else 0.0
if out > 0 and abs(passed - out) <= tol * out:
    print("PASS %s (%.4g kg through the patch by t = %g, %.4g kg out, %+.1f %%)"
          % (name, passed, before, out, 100 * (passed - out) / out))
else:
    print("FAIL %s: %.6g kg through the patch, %.6g kg out (allowed %g %%)"
          % (name, passed, out, 100 * tol))
