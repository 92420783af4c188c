"""ParaView as the client: run with etc/pvpython. Opens the case with
ParaView's OpenFOAM reader, the .pvd and the .xmf, compares what it reads
with the cloud files, and renders a PNG. Prints PASS/FAIL lines."""
import os
import sys

import numpy as np
from paraview import servermanager as sm
from paraview.simple import (
    ColorBy, CreateRenderView, OpenDataFile, OpenFOAMReader, ResetCamera,
    SaveScreenshot, Show, XDMFReader)
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkIOImage import vtkPNGReader

import foamfields as ff

case, time = sys.argv[1], sys.argv[2]
t = float(time)
cloud = ff.cloud(case, time)
n = len(cloud["position"])
p_cloud = np.array(cloud["p"])
U_cloud = np.array(cloud["U"])


def report(name, ok, why):
    print(("PASS %s" % name) if ok else ("FAIL %s: %s" % (name, why)))


def leaves(block):
    if block.IsA("vtkMultiBlockDataSet"):
        for i in range(block.GetNumberOfBlocks()):
            b = block.GetBlock(i)
            if b is not None:
                yield from leaves(b)
    else:
        yield block


# (1) The case, with ParaView's OpenFOAM reader
foam = os.path.join(case, "case.foam")
open(foam, "w").close()
reader = OpenFOAMReader(FileName=foam)
regions = list(reader.GetProperty("MeshRegions").GetAvailable())
reader.MeshRegions = ["lagrangian/sphCloud"]
reader.CellArrays = []
reader.UpdatePipeline(t)
parts = [b for b in leaves(sm.Fetch(reader)) if b.GetNumberOfPoints() > 0]
got = dsa.WrapDataObject(parts[0]) if parts else None
ok = (got is not None and parts[0].GetNumberOfPoints() == n
      and all(f in got.PointData.keys() for f in ("U", "p", "rho")))
report("ParaView's OpenFOAM reader lists sphCloud and reads %d particles"
       " with U, p, rho" % n, "lagrangian/sphCloud" in regions and ok,
       "regions %s, read %s" % (regions, parts[0].GetNumberOfPoints()
                                if parts else None))
if ok:
    # The reader gives 32-bit floats unless told otherwise
    err = np.max(np.abs(np.array(got.PointData["p"]) - p_cloud)) \
        / max(np.max(np.abs(p_cloud)), 1)
    report("OpenFOAM reader's p equals the cloud's (relative %.1e)" % err,
           err < 1e-6, "differs by %g" % err)


def fluid_part(source):
    source.UpdatePipeline(t)
    data = dsa.WrapDataObject(sm.Fetch(source))
    kind = np.array(data.PointData["type"])
    return data, kind == 0


# (2) The VTK series and (3) the XDMF of the HDF5 file
for label, source in (("pvd", OpenDataFile(os.path.join(case, "VTK",
                                                        "sphFoam.pvd"))),
                      ("xmf", XDMFReader(FileNames=[os.path.join(
                          case, "sphFoam.xmf")]))):
    times = list(source.TimestepValues)
    data, fluid = fluid_part(source)
    p = np.array(data.PointData["p"])[fluid]
    if label == "pvd":
        U = np.array(data.PointData["U"])[fluid]
    else:
        U = np.stack([np.array(data.PointData[c])[fluid]
                      for c in ("Ux", "Uy", "Uz")], axis=1)
    same = (fluid.sum() == n and np.array_equal(p, p_cloud)
            and np.array_equal(U, U_cloud))
    report("ParaView opens the .%s (%d times) and finds the cloud's values"
           " at t = %s" % (label, len(times), time),
           same and t in [round(x, 9) for x in times],
           "%d fluid of %d, times %s" % (fluid.sum(), n, times))

# A picture of the particles coloured by pressure
view = CreateRenderView()
view.ViewSize = [800, 400]
display = Show(OpenDataFile(os.path.join(case, "VTK", "sphFoam.pvd")), view)
display.SetRepresentationType("Points")
ColorBy(display, ("POINTS", "p"))
view.ViewTime = t
ResetCamera(view)
png = os.path.join(case, "particles_p.png")
SaveScreenshot(png, view)
image = vtkPNGReader()
image.SetFileName(png)
image.Update()
pixels = dsa.WrapDataObject(image.GetOutput()).PointData[0]
colours = len(np.unique(np.array(pixels).reshape(-1, np.array(pixels).shape[-1])
                        if np.array(pixels).ndim > 1 else np.array(pixels),
                        axis=0))
report("ParaView renders the particles coloured by p to a PNG (%d colours)"
       % colours, colours > 20, "%d colours in %s" % (colours, png))
