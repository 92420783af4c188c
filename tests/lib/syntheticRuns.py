# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Write synthetic SPH and VOF postProcessing records with known answers,
for the tests of sphVofCompare.

    syntheticRuns.py CASE [--shift-probe D] [--vof-start T] [--vof-probes N]
                     [--sph2 DIR] [--sph2-drop NAME]

--sph2 DIR also writes a second SPH run into CASE/DIR (the same function
object names as the first): pressure 200 Pa below the first SPH run's
(probe 1: 1040 Pa), water level 0.2 + 0.02 sin, front 0.6 + 1.1 t, volume
growing by 0.2 %/s; --sph2-drop NAME leaves its measurement NAME out.
"""
import argparse
import math
import os

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--shift-probe", type=float, default=0.0,
                help="move the VOF probe 0 by this distance [m]")
ap.add_argument("--vof-start", type=float, default=0.0,
                help="first time of the VOF records [s]")
ap.add_argument("--vof-probes", type=int, default=2)
ap.add_argument("--sph2", help="write a second SPH run into CASE/SPH2")
ap.add_argument("--sph2-drop", action="append", default=[],
                help="leave this measurement out of the second SPH run")
a = ap.parse_args()


def pulse(t, t0, rise, peak, decay):
    """0 before t0, a linear rise to peak over rise, then exponential decay"""
    if t < t0:
        return 0.0
    if t < t0 + rise:
        return peak * (t - t0) / rise
    return peak * math.exp(-(t - t0 - rise) / decay)


def write_probes(path, locations, times, values):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        for i, loc in enumerate(locations):
            f.write("# Probe %d (%g %g %g)\n" % ((i,) + loc))
        f.write("#       Probe" + "".join(" %12d" % i for i in
                                          range(len(locations))) + "\n")
        f.write("#        Time\n")
        for k, t in enumerate(times):
            f.write("%.8g" % t + "".join(" %.10g" % v[k] for v in values)
                    + "\n")


def write_columns(path, head, times, cols):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(head)
        for k, t in enumerate(times):
            f.write("%.8g" % t + "".join("\t%.10g" % c[k] for c in cols)
                    + "\n")


dt = 1e-4
sph_t = [k * dt for k in range(10001)]                      # 0 to 1 s
vof_t = [t for t in sph_t if t >= a.vof_start - 1e-12]
locs = [(1.61, 0.003, 0.0025), (1.61, 0.015, 0.0025), (1.61, 0.03, 0.0025)]
vof_locs = [locs[0]] + locs[1:a.vof_probes]
vof_locs[0] = (locs[0][0], locs[0][1] + a.shift_probe, locs[0][2])

# Pressure: SPH impact at 0.5 s peaking at 3000 Pa after 10 ms; VOF the same
# pulse 20 ms later and 2000 Pa; probe 1 of each a constant offset of 100 Pa
sph_p = [[pulse(t, 0.5, 0.01, 3000, 0.05) for t in sph_t],
         [1000.0 + 100 for t in sph_t]]
vof_p = [[pulse(t, 0.52, 0.01, 2000, 0.05) for t in vof_t],
         [1000.0 for t in vof_t]][:a.vof_probes]
pp = os.path.join(a.case, "postProcessing")
write_probes(os.path.join(pp, "sensorsSPH", "0", "p"), locs[:2], sph_t,
             sph_p)
write_probes(os.path.join(pp, "sensorsVOF", "0", "p"), vof_locs, vof_t,
             vof_p)

# Water levels: SPH 0.2 + 0.01 sin, VOF 0.2: RMS 0.01/sqrt(2)
head = ("# Interface height (synthetic)\n# Location 0 (0.3 0 0.0025)\n"
        "# Time\thB0\thL0\n")
w = 2 * math.pi * 5
h_sph = [0.2 + 0.01 * math.sin(w * t) for t in sph_t]
write_columns(os.path.join(pp, "gaugesSPH", "0", "height.dat"), head, sph_t,
              [h_sph, h_sph])
write_columns(os.path.join(pp, "gaugesVOF", "0", "height.dat"), head, vof_t,
              [[0.2] * len(vof_t)] * 2)

# Front: SPH x = 0.6 + 1.2 t, VOF 0.6 + 1.0 t: RMS 0.2 t over 0 to 1 s
head = "# Surge front (synthetic)\n# Time\tx\n"
write_columns(os.path.join(pp, "frontSPH", "0", "surgeFront.dat"), head,
              sph_t, [[0.6 + 1.2 * t for t in sph_t]])
write_columns(os.path.join(pp, "frontVOF", "0", "surgeFront.dat"), head,
              vof_t, [[0.6 + 1.0 * t for t in vof_t]])

# Volume: SPH constant, VOF losing 1 %/s
head = "# Water volume (synthetic)\n# Time\tvolume\tmass\n"
write_columns(os.path.join(pp, "volumeSPH", "0", "volume.dat"), head, sph_t,
              [[0.18] * len(sph_t), [180.0] * len(sph_t)])
write_columns(os.path.join(pp, "volumeVOF", "0", "volume.dat"), head, vof_t,
              [[0.18 * (1 - 0.01 * t) for t in vof_t],
               [180 * (1 - 0.01 * t) for t in vof_t]])

# The solvers' logs: the cost of each run
for name, clock in (("log.sphFoam", "ExecutionTime = 12.5 s  ClockTime = 13 s"),
                    ("log.interFoam",
                     "ExecutionTime = 40.25 s  ClockTime = 41 s")):
    with open(os.path.join(a.case, name), "w") as f:
        f.write("synthetic\n%s\n\nEnd\n" % clock)

# A second SPH run of the same case, with other settings
if a.sph2:
    case2 = os.path.join(a.case, a.sph2)
    pp2 = os.path.join(case2, "postProcessing")
    os.makedirs(pp2, exist_ok=True)
    if "sensorsSPH" not in a.sph2_drop:
        write_probes(os.path.join(pp2, "sensorsSPH", "0", "p"), locs[:2],
                     sph_t, [[v - 200 for v in sph_p[0]],
                             [1000.0 + 40 for t in sph_t]])
    if "gaugesSPH" not in a.sph2_drop:
        head = ("# Interface height (synthetic)\n# Location 0 (0.3 0 0.0025)"
                "\n# Time\thB0\thL0\n")
        h2 = [0.2 + 0.02 * math.sin(w * t) for t in sph_t]
        write_columns(os.path.join(pp2, "gaugesSPH", "0", "height.dat"),
                      head, sph_t, [h2, h2])
    if "frontSPH" not in a.sph2_drop:
        write_columns(os.path.join(pp2, "frontSPH", "0", "surgeFront.dat"),
                      "# Surge front (synthetic)\n# Time\tx\n", sph_t,
                      [[0.6 + 1.1 * t for t in sph_t]])
    if "volumeSPH" not in a.sph2_drop:
        write_columns(os.path.join(pp2, "volumeSPH", "0", "volume.dat"),
                      "# Water volume (synthetic)\n# Time\tvolume\tmass\n",
                      sph_t, [[0.18 * (1 + 0.002 * t) for t in sph_t],
                              [180 * (1 + 0.002 * t) for t in sph_t]])
    with open(os.path.join(case2, "log.sphFoam"), "w") as f:
        f.write("synthetic\nExecutionTime = 7.75 s  ClockTime = 8 s\n\n"
                "End\n")

# Experiment: nondimensional, with scales 0.5 s and 1000 Pa: the SPH
# pressure record, less 300 Pa
exp = os.path.join(a.case, "experiment")
os.makedirs(exp, exist_ok=True)
with open(os.path.join(exp, "sensor0.dat"), "w") as f:
    f.write("# synthetic\n")
    for k in range(0, len(sph_t), 5):
        f.write("%.8g %.10g\n" % (sph_t[k] / 0.5, (sph_p[0][k] - 300) / 1000))
# and the water level at gauge 0, 0.2 + 0.018 sin, with scales 0.5 s, 0.1 m
with open(os.path.join(exp, "gauge0.dat"), "w") as f:
    f.write("# synthetic\n")
    for k in range(0, len(sph_t), 2):
        f.write("%.8g %.10g\n" % (sph_t[k] / 0.5, (0.2 + 0.018 * math.sin(
            w * sph_t[k])) / 0.1))
with open(os.path.join(exp, "mapping"), "w") as f:
    f.write("# kind stem index file tScale valueScale\n"
            "p sensors 0 sensor0.dat 0.5 1000\n"
            "height gauges 0 gauge0.dat 0.5 0.1\n"
            "# the first peak over repetitions: median 2800 Pa, 95 % within"
            " 2500-3500 Pa\n"
            "firstPeak sensors 0 2.8 2.5 3.5 1000\n")
