"""Write synthetic SPH and VOF postProcessing records with known answers,
for the tests of sphVofCompare.

    syntheticRuns.py CASE [--shift-probe D] [--vof-start T] [--vof-probes N]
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

# Experiment: nondimensional, with scales 0.5 s and 1000 Pa: the SPH
# pressure record, less 300 Pa
exp = os.path.join(a.case, "experiment")
os.makedirs(exp, exist_ok=True)
with open(os.path.join(exp, "sensor0.dat"), "w") as f:
    f.write("# synthetic\n")
    for k in range(0, len(sph_t), 5):
        f.write("%.8g %.10g\n" % (sph_t[k] / 0.5, (sph_p[0][k] - 300) / 1000))
with open(os.path.join(exp, "mapping"), "w") as f:
    f.write("# kind stem index file tScale valueScale\n"
            "p sensors 0 sensor0.dat 0.5 1000\n")
