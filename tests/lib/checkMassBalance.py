# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""The mass balance of a volume.dat (sphWaterVolume or waterVolume) holds:
at every row the mass inside plus what went out and was lost, less what
came in, is the first row's, to TOL relative (1e-12 unless given), and
some water went OUT (a KIND of "out", "in" or "lost" must be above zero at
the end). One PASS/FAIL line.

    checkMassBalance.py NAME VOLUME_DAT KIND [TOL]
"""
import sys

name, path, kind = sys.argv[1], sys.argv[2], sys.argv[3]
tol = float(sys.argv[4]) if len(sys.argv) > 4 else 1e-12
header = None
rows = []
for line in open(path):
    if line.startswith("# Time"):
        header = line[1:].split()
    elif line.strip() and not line.startswith("#"):
        rows.append([float(v) for v in line.split()])
if header != ["Time", "volume", "mass", "in", "out", "lost"] or not rows:
    print("FAIL %s: %s has header %s and %d rows" % (name, path, header,
                                                     len(rows)))
    sys.exit(0)
col = {k: i for i, k in enumerate(header)}
start = rows[0][col["mass"]] + rows[0][col["out"]] + rows[0][col["lost"]] \
    - rows[0][col["in"]]
worst = max(abs(r[col["mass"]] + r[col["out"]] + r[col["lost"]]
                - r[col["in"]] - start) for r in rows) / start
moved = rows[-1][col[kind]]
final = rows[-1]
if worst <= tol and moved > 0:
    print("PASS %s (%d rows, worst %.2e of %.6g kg; at t = %g: inside %.6g,"
          " in %.6g, out %.6g, lost %.6g)"
          % (name, len(rows), worst, start, final[0], final[col["mass"]],
             final[col["in"]], final[col["out"]], final[col["lost"]]))
else:
    print("FAIL %s: worst imbalance %.3e of %.6g kg (allowed %g), %s %g at"
          " the end" % (name, worst, start, tol, kind, moved))
