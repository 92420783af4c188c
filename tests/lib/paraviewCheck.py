# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""ParaView as the client: run with etc/pvpython. Opens the case with
ParaView's OpenFOAM reader, the .pvd and the .xmf, compares what it reads
with the cloud files, and renders the cloud to a PNG whose colours are
checked against the cloud's pressures. Prints PASS/FAIL lines."""
import os
import sys

import numpy as np
from paraview import servermanager as sm
from paraview.simple import (
    ColorBy, CreateRenderView, GetColorTransferFunction, OpenDataFile,
    OpenFOAMReader, ResetCamera, SaveScreenshot, Show, XDMFReader,
    Xdmf3ReaderS)
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkIOImage import vtkPNGReader

import foamfields as ff
from paraviewTools import leaves, report

case, time = sys.argv[1], sys.argv[2]
t = float(time)
cloud = ff.cloud(case, time)
n = len(cloud["position"])
p_cloud = np.array(cloud["p"])
U_cloud = np.array(cloud["U"])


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
                          case, "sphFoam.xmf")])),
                      ("xmf (Xdmf3 reader)", Xdmf3ReaderS(FileName=[
                          os.path.join(case, "sphFoam.xmf")]))):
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

# A picture of the fluid particles (the OpenFOAM reader's cloud) coloured
# by pressure: the colour scale spans the cloud's p, the lowest and highest
# pressures are drawn in the scale's end colours, at the particles that
# have them
view = CreateRenderView()
view.ViewSize = [800, 400]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
display = Show(reader, view)
display.SetRepresentationType("Points")
display.PointSize = 4
ColorBy(display, ("POINTS", "p"))
view.ViewTime = t
reader.UpdatePipeline(t)
display.RescaleTransferFunctionToDataRange(False, True)
lut = GetColorTransferFunction("p")
lo, hi = lut.RGBPoints[0], lut.RGBPoints[-4]
pmin, pmax = float(p_cloud.min()), float(p_cloud.max())
scale = max(abs(pmin), abs(pmax), 1)
report("colour scale of the picture spans the cloud's p (%.1f to %.1f Pa)"
       % (pmin, pmax), abs(lo - pmin) < 1e-5 * scale
       and abs(hi - pmax) < 1e-5 * scale,
       "scale %g to %g, cloud p %g to %g" % (lo, hi, pmin, pmax))
ResetCamera(view)
png = os.path.join(case, "particles_p.png")
SaveScreenshot(png, view, ImageResolution=[800, 400])
image = vtkPNGReader()
image.SetFileName(png)
image.Update()
w, h, _ = image.GetOutput().GetDimensions()
rgb = np.array(dsa.WrapDataObject(image.GetOutput()).PointData[0])[:, :3]
rgb = rgb.reshape(h, w, 3).astype(float)   # row 0 is the image's bottom
ctf = lut.GetClientSideObject()


def pixels_of(value):
    """Rows of the pixels drawn in the colour of value (within 3 of 255)"""
    c3 = [0.0, 0.0, 0.0]
    ctf.GetColor(value, c3)
    c = 255 * np.array(c3)
    near = np.abs(rgb - c).max(axis=2) <= 3
    return np.nonzero(near)


lowRC, highRC = pixels_of(pmin), pixels_of(pmax)
low, high = lowRC[0], highRC[0]
report("picture shows the lowest and highest p in the scale's end colours"
       " (%d and %d pixels)" % (len(low), len(high)),
       len(low) > 0 and len(high) > 0,
       "%d pixels of the colour of p = %g, %d of p = %g in %s"
       % (len(low), pmin, len(high), pmax, png))
# Where the picture draws the extremes: the drawn pixels (not of the
# background's colour, that of a corner) span
# the cloud's extent (ResetCamera), so a pixel maps to a point of the case;
# the pixels of the highest and of the lowest p must lie at the particles
# that have them (x and y up in the case and in the picture)
xy = np.array(cloud["position"])[:, :2]
background = rgb[0, 0]
drawn = np.nonzero(np.abs(rgb - background).max(axis=2) > 3)
lo_xy, hi_xy = xy.min(axis=0), xy.max(axis=0)
size = hi_xy - lo_xy


def where(rc):
    """The point of the case at the mean pixel of rc (rows, columns)"""
    r0, r1 = drawn[0].min(), drawn[0].max()
    c0, c1 = drawn[1].min(), drawn[1].max()
    return lo_xy + size * np.array([(rc[1].mean() - c0) / max(c1 - c0, 1),
                                    (rc[0].mean() - r0) / max(r1 - r0, 1)])


tolerance = 0.01 * np.hypot(*size)
for name, rc, k in (("highest", highRC, np.argmax(p_cloud)),
                    ("lowest", lowRC, np.argmin(p_cloud))):
    if len(rc[0]) == 0:
        report("picture draws the %s p where the cloud has it" % name, False,
               "no pixel of that colour")
        continue
    at = where(rc)
    report("picture draws the %s p where the cloud has it (%.3f %.3f m,"
           " particle at %.3f %.3f m)" % (name, at[0], at[1], xy[k][0],
                                         xy[k][1]),
           np.hypot(*(at - xy[k])) < tolerance,
           "more than %.3f m apart" % tolerance)
