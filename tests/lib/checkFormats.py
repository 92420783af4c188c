"""Checks of the VTK and HDF5 output against the OpenFOAM cloud."""
import argparse
import os
import xml.etree.ElementTree as ET

import foamfields as ff

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--times", nargs="*", default=[])
ap.add_argument("--label", default="")
ap.add_argument("--killed", action="store_true")
ap.add_argument("--vtk-only", action="store_true")
a = ap.parse_args()
tag = (" (%s)" % a.label) if a.label else ""


def report(name, ok, why):
    print(("PASS %s%s" % (name, tag)) if ok else
          ("FAIL %s%s: %s" % (name, tag, why)))


if a.killed:
    import h5py
    path = os.path.join(a.case, "sphFoam.h5part")
    n, bad = 0, []
    with h5py.File(path, "r") as f:
        for name in f:
            try:
                g = f[name]
                sizes = {len(g[d][()]) for d in g}
                float(g.attrs["TimeValue"])
                if len(sizes) != 1:
                    bad.append(name)
                n += 1
            except Exception as err:    # noqa: BLE001
                bad.append("%s (%s)" % (name, err))
    report("HDF5 file of a killed run: all %d steps readable" % n,
           n >= 5 and not bad, "%d steps, unreadable: %s" % (n, bad))
    log = open(os.path.join(a.case, "log.sphFoam")).read()
    report("the killed run stopped before its end", "End" not in log.split(),
           "the run finished before it was killed")
    xmf = ET.parse(os.path.join(a.case, "sphFoam.xmf"))
    grids = xmf.getroot().findall(".//Grid[@GridType='Uniform']")
    report("XDMF of a killed run is complete XML listing %d steps"
           % len(grids), 0 < len(grids) <= n, "%d grids, %d steps"
           % (len(grids), n))
    raise SystemExit(0)

import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy as np  # noqa: E402

# The VTK series
pvd = ET.parse(os.path.join(a.case, "VTK", "sphFoam.pvd")).getroot()
entries = [(float(d.get("timestep")), d.get("file"))
           for d in pvd.iter("DataSet")]
report("VTK series lists each time once (%s)" % [e[0] for e in entries],
       [round(e[0], 9) for e in entries] == [float(t) for t in a.times],
       "%s" % entries)

if not a.vtk_only:
    import h5py
    h5 = h5py.File(os.path.join(a.case, "sphFoam.h5part"), "r")
    steps = sorted(h5, key=lambda s: int(s.split("#")[1]))
    h5times = [float(h5[s].attrs["TimeValue"]) for s in steps]
    report("HDF5 file holds each time once (%s)" % h5times,
           [round(t, 9) for t in h5times] == [float(t) for t in a.times],
           "%s" % h5times)
    x = h5[steps[-1]]["x"]
    report("HDF5 datasets chunked and compressed (%s)" % x.compression,
           x.chunks is not None and x.compression == "gzip",
           "chunks %s, compression %s" % (x.chunks, x.compression))
    xmf = ET.parse(os.path.join(a.case, "sphFoam.xmf")).getroot()
    grids = xmf.findall(".//Grid[@GridType='Uniform']")
    refs = [d.text.strip() for d in xmf.iter("DataItem")
            if d.text and ":/" in d.text]
    missing = [r for r in refs if r.split(":/")[1].split("/")[0] not in h5
               or r.split("/")[-1] not in h5[r.split(":/")[1].split("/")[0]]]
    report("XDMF describes %d steps, every dataset it names exists"
           % len(grids), len(grids) == len(steps) and not missing,
           "missing %s" % missing[:3])

for (t, vtp), name in zip(entries, a.times):
    cloud = ff.cloud(a.case, name)
    n = len(cloud["position"])
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(a.case, "VTK", vtp))
    r.Update()
    out = r.GetOutput()
    pd = out.GetPointData()
    kind = vtk_to_numpy(pd.GetArray("type"))
    fluid = kind == 0
    pos = vtk_to_numpy(out.GetPoints().GetData())[fluid]
    same = (fluid.sum() == n
            and np.array_equal(pos, np.array(cloud["position"]))
            and np.array_equal(vtk_to_numpy(pd.GetArray("U"))[fluid],
                               np.array(cloud["U"]))
            and np.array_equal(vtk_to_numpy(pd.GetArray("p"))[fluid],
                               np.array(cloud["p"]))
            and np.array_equal(vtk_to_numpy(pd.GetArray("rho"))[fluid],
                               np.array(cloud["rho"])))
    report("VTK at t = %s: %d fluid particles equal to the cloud, %d"
           " boundary" % (name, fluid.sum(), (kind == 1).sum()),
           same and (kind == 1).sum() > 0, "values differ")
    if not a.vtk_only:
        g = h5[steps[a.times.index(name)]]
        f = g["type"][()] == 0
        xyz = np.stack([g["x"][()], g["y"][()], g["z"][()]], axis=1)[f]
        U = np.stack([g["Ux"][()], g["Uy"][()], g["Uz"][()]], axis=1)[f]
        same = (f.sum() == n and np.array_equal(xyz, pos)
                and np.array_equal(U, np.array(cloud["U"]))
                and np.array_equal(g["p"][()][f], np.array(cloud["p"]))
                and np.array_equal(g["rho"][()][f], np.array(cloud["rho"])))
        report("HDF5 at t = %s equal to the cloud" % name, same,
               "values differ")
