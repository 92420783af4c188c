# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Write the sample lines of a wave flume with known waves, for the test of
the waveMakerPiston tutorial's waveGauges.

    syntheticWaves.py CASE HI HR T DEPTH RAMP END

The case gets OpenFOAM's waveMakerPiston's system/controlDict and
0.orig/pointDisplacement (copied by the caller) and here the records of
its sample lines s1..s7 (x = 0.5, 1, 1.5, 2, 2.5, 3, 4 m) every 0.1 s in
postProcessing/lineSPH and postProcessing/line: a column of water of
depth DEPTH + eta(x, t) (alpha 1 below, 0 above, one sample between),
eta = HI/2 cos(w t - k x) + HR/2 cos(w t + k x) for t >= RAMP + x/c_g
(linear dispersion), zero before; the VOF records with HR = 0.
"""
import math
import os
import sys

case = sys.argv[1]
HI, HR, T, h, ramp, end = (float(v) for v in sys.argv[2:8])
g = 9.81
w = 2 * math.pi / T
k = w * w / g
for _ in range(200):
    k = w * w / (g * math.tanh(k * h))
cg = 0.5 * w / k * (1 + 2 * k * h / math.sinh(2 * k * h))
xs = [0.5, 1, 1.5, 2, 2.5, 3, 4]
n = 1001
for folder, hr in (("lineSPH", HR), ("line", 0.0)):
    for step in range(int(round(end / 0.1)) + 1):
        t = 0.1 * step
        name = "%g" % round(t, 6)
        d = os.path.join(case, "postProcessing", folder, name)
        os.makedirs(d, exist_ok=True)
        for j, x in enumerate(xs):
            eta = 0.0
            if t >= ramp + x / cg:
                eta = (HI / 2 * math.cos(w * t - k * x)
                       + hr / 2 * math.cos(w * t + k * x))
            top = h + eta
            with open(os.path.join(d, "s%d_alpha.water.xy" % (j + 1)),
                      "w") as f:
                for i in range(n):
                    z = 0.7 * i / (n - 1)
                    dz = 0.7 / (n - 1)
                    a = min(1.0, max(0.0, (top - z) / dz + 0.5))
                    f.write("%.6g \t%.6g\n" % (z, a))
