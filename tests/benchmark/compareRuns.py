#!/usr/bin/python3
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""How much two sphFoam runs of the Lobovsky dam break differ, against how
much a run differs from one at another resolution: the RMS difference of
the wall-pressure sensors (sensorsSPH) and of the water-level gauges
(gaugesSPH) on common times, and of the sensors' means over a window.

    compareRuns.py A B C [-H 0.3] [--to 1.0] [--from 0.6]

prints A-B (e.g. single against double precision pairs) and A-C (e.g.
dx = 5 mm against 10 mm), each sensor in Pa and each gauge in units of H,
over 0 <= t <= --to.
"""
import argparse
import os
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("c")
ap.add_argument("-H", type=float, default=0.3)
ap.add_argument("--to", type=float, default=1.0)
ap.add_argument("--from", dest="t0", type=float, default=0.6)
args = ap.parse_args()


def table(case, name, field):
    path = os.path.join(case, "postProcessing", name, "0", field)
    return np.loadtxt(path, comments="#")


def sensors(case):
    return table(case, "sensorsSPH", "p")


def gauges(case):
    # columns: time, then (hB, hL) per gauge: the level hB
    d = table(case, "gaugesSPH", "height.dat")
    return np.column_stack([d[:, 0], d[:, 1::2]])


times = np.linspace(0, args.to, 2001)
window = (times >= args.t0) & (times <= args.to)


def resample(d):
    return np.column_stack(
        [np.interp(times, d[:, 0], d[:, k]) for k in range(1, d.shape[1])])


runs = {c: (resample(sensors(c)), resample(gauges(c)))
        for c in (args.a, args.b, args.c)}


def report(x, y):
    (px, gx), (py, gy) = runs[x], runs[y]
    rmsP = np.sqrt(np.mean((px - py)**2, axis=0))
    dMean = px[window].mean(axis=0) - py[window].mean(axis=0)
    rmsG = np.sqrt(np.mean((gx - gy)**2, axis=0))/args.H
    print(f"{x} - {y}:")
    print("    sensors RMS [Pa]      " + " ".join(f"{v:8.0f}" for v in rmsP))
    print(f"    sensors mean {args.t0}-{args.to} s [Pa] "
          + " ".join(f"{v:8.0f}" for v in dMean))
    print("    gauges RMS / H        " + " ".join(f"{v:8.4f}" for v in rmsG))


report(args.a, args.b)
report(args.a, args.c)
