# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""ParaView as the client of a parallel run (run with etc/pvpython):
ParaView's OpenFOAM reader reads the decomposed case's cloud, and the
.pvd (of .pvtp files joining the ranks' pieces) and the .xmf (parallel
HDF5, ParaView's default Xdmf3 reader) give the same particles with the
cloud's pressures. Prints PASS/FAIL lines.

    paraviewParallelCheck.py CASE TIME
"""
import os
import sys

import numpy as np
from paraview import servermanager as sm
from paraview.simple import OpenDataFile, OpenFOAMReader, Xdmf3ReaderS
from vtkmodules.numpy_interface import dataset_adapter as dsa

import foamfields as ff
from paraviewTools import leaves, report

case, time = sys.argv[1], sys.argv[2]
t = float(time)
procs = sorted(d for d in os.listdir(case) if d.startswith("processor"))
ids, ps = [], []
for d in procs:
    part = os.path.join(case, d)
    origId = os.path.join(part, time, "lagrangian", "sphCloud", "origId")
    if os.path.isfile(origId):
        ids += [int(v) for v in ff.read_scalars(origId)]
        ps += list(ff.cloud(part, time)["p"])
order = np.argsort(ids)
ids, ps = np.array(ids)[order], np.array(ps)[order]


foam = os.path.join(case, "case.foam")
open(foam, "w").close()
reader = OpenFOAMReader(FileName=foam)
reader.CaseType = "Decomposed Case"
reader.MeshRegions = ["lagrangian/sphCloud"]
reader.CellArrays = []
reader.UpdatePipeline(t)
n = sum(b.GetNumberOfPoints() for b in leaves(sm.Fetch(reader)))
report("ParaView's OpenFOAM reader reads the decomposed cloud (%d particles"
       " over %d processor folders)" % (n, len(procs)),
       n == len(ids) and n > 0 and len(procs) > 1,
       "read %d, the clouds hold %d" % (n, len(ids)))

for label, source in (
        ("pvd of .pvtp pieces", OpenDataFile(os.path.join(case, "VTK",
                                                          "sphFoam.pvd"))),
        ("xmf of parallel HDF5 (Xdmf3 reader)",
         Xdmf3ReaderS(FileName=[os.path.join(case, "sphFoam.xmf")]))):
    source.UpdatePipeline(t)
    data = dsa.WrapDataObject(sm.Fetch(source))
    fluid = np.array(data.PointData["type"]) == 0
    got = np.array(data.PointData["id"])[fluid]
    p = np.array(data.PointData["p"])[fluid][np.argsort(got)]
    same = np.array_equal(np.sort(got), ids) and np.array_equal(p, ps)
    report("ParaView opens the %s: every fluid particle with the cloud's p"
           " at t = %s" % (label, time), same and len(ids) > 0,
           "%d fluid particles read, the clouds hold %d" % (fluid.sum(),
                                                             len(ids)))
