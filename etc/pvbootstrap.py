# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Start a script in pvpython with ParaView's own Python modules first on
the path (pvpython puts the system's vtkmodules, from python3-vtk9, ahead
of PYTHONPATH)."""
import os
import runpy
import sys

sys.path.insert(0, os.environ["SPHFOAM_PARAVIEW_SITE"])
# etc/pvpython passes "--" so that pvpython keeps its hands off the
# script's own options
args = sys.argv[1:]
if args and args[0] == "--":
    args = args[1:]
script = args[0]
sys.argv = args
sys.path.insert(0, os.path.dirname(os.path.abspath(script)))
runpy.run_path(script, run_name="__main__")
