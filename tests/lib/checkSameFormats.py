# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""A parallel run wrote the VTK and HDF5 files of a serial run: the same
times in the .pvd series; at each time the parallel .pvtp (joining one
.vtp piece per rank) holds the serial .vtp's particles with every array
bit for bit (matched by type and id), over at least two pieces; the .xmf
text and every dataset and attribute of the .h5part file value for value,
the particles of each step matched by type and id (HDF5 files themselves
carry write times). One PASS/FAIL line.

    checkSameFormats.py NAME SERIAL_CASE PARALLEL_CASE
"""
import filecmp
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPPolyDataReader


def h5Items(path):
    """Every attribute and dataset by name, the datasets of each step in
    the order of type and id"""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            for k, v in obj.attrs.items():
                out["%s@%s" % (name, k)] = np.asarray(v)
            if isinstance(obj, h5py.Group) and "id" in obj:
                order = np.lexsort((obj["id"][()], obj["type"][()]))
                for k, v in obj.items():
                    out["%s/%s" % (name, k)] = v[()][order]
        f.visititems(visit)
    return out


def series(case):
    """(time, file) of the case's .pvd"""
    pvd = ET.parse(os.path.join(case, "VTK", "sphFoam.pvd")).getroot()
    return [(float(d.get("timestep")), d.get("file")) for d in pvd.iter("DataSet")]


def particles(path):
    """The arrays of a .vtp or .pvtp, ordered by type and id"""
    reader = (vtkXMLPPolyDataReader() if path.endswith(".pvtp")
              else vtkXMLPolyDataReader())
    reader.SetFileName(path)
    reader.Update()
    pd = reader.GetOutput()
    pointData = pd.GetPointData()
    arrays = {"Points": vtk_to_numpy(pd.GetPoints().GetData())}
    for i in range(pointData.GetNumberOfArrays()):
        arrays[pointData.GetArrayName(i)] = vtk_to_numpy(pointData.GetArray(i))
    order = np.lexsort((arrays["id"], arrays["type"]))
    return {k: v[order] for k, v in arrays.items()}


def pieces(path):
    root = ET.parse(path).getroot()
    return [p.get("Source") for p in root.iter("Piece")]


def main(name, serial, parallel):
    diffs = []
    a, b = series(serial), series(parallel)
    if [t for t, _ in a] != [t for t, _ in b]:
        diffs.append("the .pvd times")
    nPieces = []
    for (t, fa), (_, fb) in zip(a, b):
        if not fb.endswith(".pvtp"):
            diffs.append("%s is not a .pvtp" % fb)
            continue
        pb = os.path.join(parallel, "VTK", fb)
        nPieces.append(len([s for s in pieces(pb) if os.path.isfile(
            os.path.join(os.path.dirname(pb), s))]))
        pa = particles(os.path.join(serial, "VTK", fa))
        pp = particles(pb)
        if set(pa) != set(pp):
            diffs.append("%s arrays %s" % (fb, sorted(set(pa) ^ set(pp))))
            continue
        diffs += ["%s %s" % (fb, k) for k in sorted(pa)
                  if pa[k].shape != pp[k].shape
                  or not np.array_equal(pa[k], pp[k])]
    if not filecmp.cmp(os.path.join(serial, "sphFoam.xmf"),
                       os.path.join(parallel, "sphFoam.xmf"), shallow=False):
        diffs.append("sphFoam.xmf")
    ha = h5Items(os.path.join(serial, "sphFoam.h5part"))
    hb = h5Items(os.path.join(parallel, "sphFoam.h5part"))
    if set(ha) != set(hb):
        diffs.append("h5part items %s" % sorted(set(ha) ^ set(hb))[:3])
    else:
        diffs += ["h5part " + k for k in sorted(ha)
                  if ha[k].shape != hb[k].shape
                  or not np.array_equal(ha[k], hb[k])]
    if diffs:
        print("FAIL %s: differ: %s" % (name, " ".join(diffs[:6])))
    elif len(a) < 2 or len(ha) < 6 or min(nPieces or [0]) < 2:
        print("FAIL %s: too little to compare (%d times, %s pieces, %d HDF5 "
              "items)" % (name, len(a), nPieces, len(ha)))
    else:
        print("PASS %s (%d times, .pvtp of %d pieces each equal to the "
              ".vtp, %d HDF5 items)" % (name, len(a), min(nPieces), len(ha)))


if __name__ == "__main__":
    main(*sys.argv[1:4])
