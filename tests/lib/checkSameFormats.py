# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Two runs wrote the same VTK and HDF5 files: the VTK series and every
.vtp byte for byte, the .xmf text, and every dataset and attribute of the
.h5part file value for value (HDF5 files themselves carry write times).
One PASS/FAIL line.

    checkSameFormats.py NAME CASE_A CASE_B
"""
import filecmp
import os
import sys

import h5py
import numpy as np


def h5Items(path):
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            for k, v in obj.attrs.items():
                out["%s@%s" % (name, k)] = np.asarray(v)
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()]
        f.visititems(visit)
    return out


def main(name, a, b):
    diffs = []
    vtk = sorted(os.listdir(os.path.join(a, "VTK")))
    for f in vtk:
        if not f.startswith("sphFoam"):
            continue
        if not filecmp.cmp(os.path.join(a, "VTK", f),
                           os.path.join(b, "VTK", f), shallow=False):
            diffs.append("VTK/" + f)
    if not filecmp.cmp(os.path.join(a, "sphFoam.xmf"),
                       os.path.join(b, "sphFoam.xmf"), shallow=False):
        diffs.append("sphFoam.xmf")
    ha = h5Items(os.path.join(a, "sphFoam.h5part"))
    hb = h5Items(os.path.join(b, "sphFoam.h5part"))
    if set(ha) != set(hb):
        diffs.append("h5part items %s" % sorted(set(ha) ^ set(hb))[:3])
    else:
        diffs += ["h5part " + k for k in sorted(ha)
                  if ha[k].shape != hb[k].shape
                  or not np.array_equal(ha[k], hb[k])]
    nVtp = len([f for f in vtk if f.endswith(".vtp")])
    if diffs:
        print("FAIL %s: differ: %s" % (name, " ".join(diffs[:6])))
    elif nVtp < 2 or len(ha) < 6:
        print("FAIL %s: too little to compare (%d .vtp, %d HDF5 items)"
              % (name, nVtp, len(ha)))
    else:
        print("PASS %s (%d .vtp files and the .pvd byte for byte, %d HDF5 "
              "items)" % (name, nVtp, len(ha)))


if __name__ == "__main__":
    main(*sys.argv[1:4])
