"""Read OpenFOAM ascii IOFields (lagrangian cloud fields) for the tests."""
import os
import re

_VEC = re.compile(r"\(\s*([^()\s]+)\s+([^()\s]+)\s+([^()\s]+)\s*\)")


def _body(path):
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
    return out


def times(case):
    """Time folders of a case, sorted by value."""
    result = []
    for name in os.listdir(case):
        try:
            result.append((float(name), name))
        except ValueError:
            pass
    return [name for _, name in sorted(result)]
