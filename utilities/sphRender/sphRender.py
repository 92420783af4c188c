# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""sphRender: a picture of the SPH particles of a case with ParaView.

Opens the case with ParaView's OpenFOAM reader (the sphCloud particles, as a
user would) and the boundary particles (VTK/sphBoundary.vtk), colours the
fluid particles by pressure and saves a PNG per time. A 2D case is seen
square on; a 3D case from above and aside (gravity, constant/g, points
down the picture), through faint walls.

With -vof DIR the water surface of the interFoam run in DIR, its
alpha.water = 0.5 iso-surface (a line in a 2D case), is drawn in green
under the particles, from that case's time nearest to each picture's (the
two runs' times must lie within a hundredth of each other):
particlesOverVOF_<field>_<time>.png instead of particles_<field>_<time>.png.

    sphRender [-case DIR] [-vof DIR] [-out DIR] [-field p] TIME [TIME ...]
"""
import argparse
import os
import re
import sys

from paraview.simple import (
    ColorBy, Contour, CreateRenderView, ForceTime, GetColorTransferFunction,
    LegacyVTKReader, OpenFOAMReader, ResetCamera, SaveScreenshot, Show, Text)

#: The VOF surface's colour (RGB) and its opacity in a 3D picture
vofColour = [0.2, 0.8, 0.4]
vofOpacity = 0.5


def gravity(case):
    """The direction of constant/g (0 -1 0 if it cannot be read)."""
    try:
        text = open(os.path.join(case, "constant", "g")).read()
        m = re.search(r"^\s*value\s*\(([^)]*)\)", text, re.M)
        g = [float(v) for v in m.group(1).split()]
        n = sum(v*v for v in g)**0.5
        if len(g) == 3 and n > 0:
            return [v/n for v in g]
    except (OSError, AttributeError, ValueError):
        pass
    return [0.0, -1.0, 0.0]


def view3D(view, bounds, g):
    """Camera above and aside of the box of bounds: from the side of the
    box's longer horizontal span, raised 30 degrees, turned 30 degrees."""
    up = [-v for v in g]
    centre = [0.5*(bounds[2*k] + bounds[2*k + 1]) for k in range(3)]
    span = [bounds[2*k + 1] - bounds[2*k] for k in range(3)]
    horizontal = [k for k in range(3) if abs(up[k]) < 0.9]
    along = max(horizontal, key=lambda k: span[k])
    across = [k for k in horizontal if k != along][0]
    look = [0.0, 0.0, 0.0]
    look[across] = -0.75
    look[along] = -0.43
    look = [look[k] + 0.5*up[k] for k in range(3)]
    size = max(span)
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[k] - 1.8*size*look[k] for k in range(3)]
    view.CameraViewUp = up
    view.CameraViewAngle = 30


def foamFile(case):
    """The case's .foam file for ParaView's OpenFOAM reader (made if
    missing; exits, naming it, if case is not an OpenFOAM case)."""
    if not os.path.isfile(os.path.join(case, "system", "controlDict")):
        sys.exit("sphRender: %s is not an OpenFOAM case (no"
                 " system/controlDict)" % case)
    foam = os.path.join(case, os.path.basename(case) + ".foam")
    if not os.path.exists(foam):
        open(foam, "w").close()
    return foam


def vofReader(case, times):
    """The interFoam run in case, held at its first picture's time; returns
    it and the function that holds it at the VOF time nearest a picture's
    time (exits, naming the case, where none is near or that time holds no
    alpha.water). Read before any view is made, so that a wrong case is
    told without a display."""
    reader = OpenFOAMReader(FileName=foamFile(case))
    reader.MeshRegions = ["internalMesh"]
    reader.CellArrays = ["alpha.water"]
    have = list(reader.TimestepValues or [])
    if not have:
        sys.exit("sphRender: -vof %s: no time to read" % case)

    def vofTime(t):
        nearest = min(have, key=lambda v: abs(v - t))
        if abs(nearest - t) > 0.01:
            sys.exit("sphRender: -vof %s has no time within 0.01 of %g"
                     " (nearest %g)" % (case, t, nearest))
        return nearest

    for t in times:
        vofTime(t)
    # At the VOF time itself, not the view's (the reader would take the
    # time at or before the view's)
    held = ForceTime(Input=reader, IgnorePipelineTime=1)

    def holdAt(t):
        held.ForcedTime = vofTime(t)
        held.UpdatePipeline()
        if "alpha.water" not in held.CellData.keys():
            sys.exit("sphRender: -vof %s has no alpha.water at time %g"
                     % (case, held.ForcedTime))

    holdAt(times[0])
    return held, holdAt


def vofSurface(held, view):
    """The alpha.water = 0.5 iso-surface of the held interFoam run, shown
    in view; returns its representation."""
    surface = Contour(Input=held, ContourBy=["POINTS", "alpha.water"],
                      Isosurfaces=[0.5])
    shown = Show(surface, view)
    ColorBy(shown, None)
    shown.AmbientColor = shown.DiffuseColor = vofColour
    # Lit from the camera, a surface seen at a grazing angle would be
    # nearly black: half of its colour regardless of the light
    shown.Ambient = 0.5
    return shown


def main(argv):
    ap = argparse.ArgumentParser(prog="sphRender", description=__doc__)
    ap.add_argument("-case", default=".")
    ap.add_argument("-vof", default=None)
    ap.add_argument("-out", default="pictures")
    ap.add_argument("-field", default="p")
    ap.add_argument("times", type=float, nargs="+")
    a = ap.parse_args(argv)
    case = os.path.abspath(a.case)
    os.makedirs(a.out, exist_ok=True)

    reader = OpenFOAMReader(FileName=foamFile(case))
    reader.MeshRegions = ["lagrangian/sphCloud"]
    reader.CellArrays = []
    if not reader.TimestepValues:
        sys.exit("sphRender: no times with sphCloud in %s" % case)
    if a.vof:
        vofHeld, vofHoldAt = vofReader(os.path.abspath(a.vof), a.times)

    view = CreateRenderView()
    view.ViewSize = [1200, 600]
    view.OrientationAxesVisibility = 0
    # The reader at the first time before it is shown: shown at its own
    # first time (0, often without particles), the first picture would
    # keep that empty representation
    view.ViewTime = a.times[0]
    reader.UpdatePipeline(a.times[0])
    fluid = Show(reader, view)
    fluid.SetRepresentationType("Points")
    fluid.PointSize = 3
    ColorBy(fluid, ("POINTS", a.field))
    lut = GetColorTransferFunction(a.field)
    boundary_file = os.path.join(case, "VTK", "sphBoundary.vtk")
    bounds = None
    if os.path.exists(boundary_file):
        wallReader = LegacyVTKReader(FileNames=[boundary_file])
        wallReader.UpdatePipeline()
        bounds = wallReader.GetDataInformation().GetBounds()
        walls = Show(wallReader, view)
        walls.SetRepresentationType("Points")
        walls.PointSize = 3
        ColorBy(walls, None)
        walls.AmbientColor = walls.DiffuseColor = [0.3, 0.3, 0.3]
    threeD = bounds is not None and min(
        bounds[2*k + 1] - bounds[2*k] for k in range(3)) > 0
    if threeD:
        # Walls in front would hide the water: faint, the water drawn
        # through them
        walls.Opacity = 0.3
        # The camera follows the tank, not the water: placed once
        view3D(view, bounds, gravity(case))
    fluid.SetScalarBarVisibility(view, True)
    vof = None
    if a.vof:
        vof = vofSurface(vofHeld, view)
        if threeD:
            vof.Opacity = vofOpacity
        else:
            # Seen square on, the one-cell-thick surface is a line: its
            # edges drawn wide, those on the near face in front of the
            # particles
            vof.SetRepresentationType("Wireframe")
            vof.LineWidth = 3
        legend = Text(Text="SPH particles coloured by %s; green: VOF"
                      " alpha.water = 0.5" % a.field)
        legendShown = Show(legend, view)
        legendShown.FontSize = 14
        legendShown.WindowLocation = "Upper Left Corner"

    for t in a.times:
        view.ViewTime = t
        reader.UpdatePipeline(t)
        name = "particles"
        if vof is not None:
            vofHoldAt(t)
            name = "particlesOverVOF"
        fluid.RescaleTransferFunctionToDataRange(False, True)
        if not threeD:
            ResetCamera(view)
        path = os.path.join(a.out, "%s_%s_%g.png" % (name, a.field, t))
        SaveScreenshot(path, view, ImageResolution=[1200, 600])
        print("sphRender: %s" % path)
    del lut


if __name__ == "__main__":
    main(sys.argv[1:])
