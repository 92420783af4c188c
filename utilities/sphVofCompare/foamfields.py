# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""Read OpenFOAM ascii IOFields (lagrangian cloud fields) for the tests."""
import gzip
import os
import re

_VEC = re.compile(r"\(\s*([^()\s]+)\s+([^()\s]+)\s+([^()\s]+)\s*\)")


def _body(path):
    # A case written with writeCompression on has path.gz instead
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        with gzip.open(path + ".gz", "rt") as f:
            text = f.read()
    else:
        with open(path) as f:
            text = f.read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"FoamFile\s*\{[^}]*\}", "", text, flags=re.S)
    return text.strip()


def read_scalars(path):
    text = _body(path)
    m = re.match(r"(\d+)\s*\((.*)\)", text, flags=re.S)
    if not m:
        m = re.match(r"(\d+)\s*\{\s*([^}]*)\}", text, flags=re.S)
        if not m:
            raise ValueError("cannot parse %s" % path)
        return [float(m.group(2))] * int(m.group(1))
    values = [float(v) for v in m.group(2).split()]
    if len(values) != int(m.group(1)):
        raise ValueError("%s: %d values, header says %s"
                         % (path, len(values), m.group(1)))
    return values


def read_vectors(path):
    text = _body(path)
    m = re.match(r"(\d+)\s*\{(.*)\}", text, flags=re.S)
    if m:
        value = tuple(float(x) for x in _VEC.findall(m.group(2))[0])
        return [value] * int(m.group(1))
    m = re.match(r"(\d+)\s*\((.*)\)", text, flags=re.S)
    if not m:
        raise ValueError("cannot parse %s" % path)
    values = [tuple(float(x) for x in v) for v in _VEC.findall(m.group(2))]
    if len(values) != int(m.group(1)):
        raise ValueError("%s: %d vectors, header says %s"
                         % (path, len(values), m.group(1)))
    return values


def cloud(case, time, name="sphCloud"):
    """Fields of a cloud as a dict of lists."""
    d = os.path.join(case, time, "lagrangian", name)
    out = {}
    for field in ("position", "U", "UPrev"):
        out[field] = read_vectors(os.path.join(d, field))
    for field in ("p", "rho", "rhoPrev", "mass"):
        out[field] = read_scalars(os.path.join(d, field))
    # The buffers' particles (inlets, outflow) have a patch of their own
    path = os.path.join(d, "patch")
    if os.path.exists(path):
        out["patch"] = [int(v) for v in read_scalars(path)]
    return out


def boundary_particles(case):
    """Positions of the boundary particles (VTK/sphBoundary.vtk, legacy
    ascii)."""
    with open(os.path.join(case, "VTK", "sphBoundary.vtk")) as f:
        lines = f.read().split("\n")
    n = int(lines[4].split()[1])
    return [tuple(map(float, line.split())) for line in lines[5:5 + n]]


def times(case):
    """Time folders of a case, sorted by value."""
    result = []
    for name in os.listdir(case):
        try:
            result.append((float(name), name))
        except ValueError:
            pass
    return [name for _, name in sorted(result)]


def internal_field(path):
    """Values of a volField's internalField (uniform or nonuniform)."""
    text = _body(path)
    m = re.search(r"internalField\s+uniform\s+([^;]+);", text)
    if m:
        value = m.group(1).strip()
        return ("uniform", tuple(float(x) for x in value.strip("()").split())
                if value.startswith("(") else float(value))
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(",
                  text)
    if not m:
        raise ValueError("%s: no internalField" % path)
    start = m.end()
    n = int(m.group(2))
    if m.group(1) == "scalar":
        values = text[start:].split(None, n)[:n]
        return [float(v) for v in values]
    values = _VEC.findall(text[start:])[:n]
    return [tuple(float(x) for x in v) for v in values]


def _list(path, parse):
    text = _body(path)
    m = re.match(r"(\d+)\s*\(", text)
    if not m:
        raise ValueError("cannot parse %s (binary? use writeFormat ascii)"
                         % path)
    return parse(text[m.end():], int(m.group(1)))


def cell_centres(case):
    """Approximate cell centres (mean of the cells' points) from an ascii
    constant/polyMesh."""
    mesh = os.path.join(case, "constant", "polyMesh")
    points = _list(os.path.join(mesh, "points"), lambda t, n: [
        tuple(float(x) for x in v) for v in _VEC.findall(t)[:n]])
    faces = _list(os.path.join(mesh, "faces"), lambda t, n: [
        [int(x) for x in f.split()] for f in
        re.findall(r"\d+\s*\(([^()]*)\)", t)[:n]])
    owner = _list(os.path.join(mesh, "owner"),
                  lambda t, n: [int(x) for x in t.split(None, n)[:n]])
    neighbour = _list(os.path.join(mesh, "neighbour"),
                      lambda t, n: [int(x) for x in t.split(None, n)[:n]])
    # The last cells may own no face (all their faces lower cells'):
    # count the neighbours too
    ncells = max(max(owner), max(neighbour, default=-1)) + 1
    cell_points = [set() for _ in range(ncells)]
    for f, face in enumerate(faces):
        cell_points[owner[f]].update(face)
        if f < len(neighbour):
            cell_points[neighbour[f]].update(face)
    centres = []
    for pts in cell_points:
        k = len(pts)
        centres.append(tuple(sum(points[p][d] for p in pts) / k
                             for d in range(3)))
    return centres
