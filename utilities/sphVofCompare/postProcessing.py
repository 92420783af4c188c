# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Read the files of OpenFOAM probes and of the project's function objects."""
import math
import os
import re


def _time_folders(path):
    """[(start time, file)]: the file in each start-time folder of its
    function object (postProcessing/<name>/<startTime>/<file>), in time
    order; a restarted run writes its rows into a folder of its own."""
    folder, filename = os.path.split(path)
    base, start = os.path.split(folder)
    try:
        float(start)
    except ValueError:
        return [(-math.inf, path)]
    found = []
    for d in os.listdir(base):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(base, d, filename)):
            found.append((t, os.path.join(base, d, filename)))
    return sorted(found) or [(-math.inf, path)]


def _rows(path):
    """Data lines, time first; over several start-time folders each one's
    rows up to the start of the next (the restart's rows supersede the
    rest of a run that went on after writing the time restarted from)."""
    parts = _time_folders(path)
    rows = []
    for k, (_, part) in enumerate(parts):
        until = parts[k + 1][0] if k + 1 < len(parts) else math.inf
        with open(part) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                if float(line.split(None, 1)[0]) > until*(1 + 1e-12) + 1e-300:
                    break
                rows.append(line)
    return rows


def probes(path):
    """(times, values[probe][sample]) of an OpenFOAM probes file; vectors as
    tuples."""
    times, values = [], None
    for line in _rows(path):
        t, rest = line.split(None, 1)
        vecs = re.findall(r"\(([^()]*)\)", rest)
        if vecs:
            row = [tuple(float(x) for x in v.split()) for v in vecs]
        else:
            row = [float(x) for x in rest.split()]
        if values is None:
            values = [[] for _ in row]
        for i, v in enumerate(row):
            values[i].append(v)
        times.append(float(t))
    return times, values


def columns(path):
    """Columns of a whitespace-separated data file (comments skipped)."""
    cols = None
    for line in _rows(path):
        row = [float(x) for x in re.sub(r"[()]", " ", line).split()]
        if cols is None:
            cols = [[] for _ in row]
        for i, v in enumerate(row):
            cols[i].append(v)
    return cols or []


def header(path):
    with open(path) as f:
        return [line.rstrip("\n") for line in f if line.startswith("#")]


def output(case, name, filename):
    """postProcessing/<name>/<first time folder>/<filename>"""
    base = os.path.join(case, "postProcessing", name)
    first = sorted(os.listdir(base), key=float)[0]
    return os.path.join(base, first, filename)
