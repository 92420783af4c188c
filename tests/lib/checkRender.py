# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Checks of sphRender's pictures (1200 x 600, the particles coloured by p
over grey walls, a colour bar on the right): each picture has that size,
shows the walls' grey, and shows coloured particles in its left half, away
from the colour bar. Prints one PASS/FAIL line per picture.

    checkRender.py [--3d] [--vof] PICTURE...

--3d: a 3D case's picture, whose walls are faint (not the walls' grey):
coloured particles left of the colour bar, over at least a tenth of the
picture's height. --vof: a picture made with sphRender -vof, which also
shows the VOF surface in green (a colour the particles' cool-to-warm map
does not have) over at least a tenth of the picture's width."""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def report(name, ok, why):
    print(("PASS %s" % name) if ok else ("FAIL %s: %s" % (name, why)))


threeD = "--3d" in sys.argv[1:]
vof = "--vof" in sys.argv[1:]
for path in [a for a in sys.argv[1:] if a not in ("--3d", "--vof")]:
    name = "sphRender picture %s" % os.path.basename(path)
    if not os.path.isfile(path):
        report(name, False, "no file %s" % path)
        continue
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    w, h, _ = r.GetOutput().GetDimensions()
    rgb = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3]
    rgb = rgb.reshape(h, w, 3).astype(int)
    if vof:
        green = (rgb[:, :, 1] > rgb[:, :, 0] + 40) \
            & (rgb[:, :, 1] > rgb[:, :, 2] + 20)
        columns = np.nonzero(green.any(axis=0))[0]
        wide = columns.max() - columns.min() + 1 if columns.size else 0
        report("%s: the VOF surface in green (%d pixels over %d columns)"
               % (name, green.sum(), wide),
               green.sum() > 500 and wide > w/10,
               "%d green pixels over %d columns" % (green.sum(), wide))
    if threeD:
        # Coloured: the channels differ by more than 60 (the background
        # differs by 28), left of the colour bar
        part = rgb[:, : 1000]
        mask = (part.max(axis=2) - part.min(axis=2)) > 60
        rows = np.nonzero(mask.any(axis=1))[0]
        tall = rows.max() - rows.min() + 1 if rows.size else 0
        report("%s: 1200 x 600, coloured particles (%d pixels) over %d"
               " rows" % (name, mask.sum(), tall),
               (w, h) == (1200, 600) and mask.sum() > 2000 and tall > h/10,
               "size %d x %d, %d coloured pixels over %d rows"
               % (w, h, mask.sum(), tall))
        continue
    grey = (np.abs(rgb - 77).max(axis=2) <= 3).sum()
    left = rgb[:, : w // 2]
    # Coloured: far from grey (the channels differ by more than 40)
    coloured = ((left.max(axis=2) - left.min(axis=2)) > 40).sum()
    report("%s: 1200 x 600, grey walls (%d pixels), coloured particles in"
           " its left half (%d pixels)" % (name, grey, coloured),
           (w, h) == (1200, 600) and grey > 500 and coloured > 2000,
           "size %d x %d, %d grey, %d coloured pixels" % (w, h, grey,
                                                         coloured))
