#!/usr/bin/env python3
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""The layers of libsph (docs/architecture.md, "The parts, lowest first"):
every source file of src/sph has a layer by its path, and no file includes
a header of a higher layer.

    checkLayers.py TREE      (TREE holds src/sph)

Prints one line per source file without a layer and per upward include,
then "N files, M includes, K upward, U without a layer"; exits 1 if K or U
is not zero.
"""
import os
import re
import sys

# (path pattern relative to src/sph, layer): the first match wins
LAYERS = [
    # 0. data
    (r'^particles/', 0), (r'^equations/', 0), (r'^corrections/', 0),
    (r'^kernels/', 0), (r'^neighbours/(cellLinkedList|sphPairWalk)\.', 0),
    (r'^io/(atomicTextFile|fullPrecision|sphParticleArrays)\.', 0),
    (r'^parallel/fromEveryRank\.', 0), (r'^parameters/sphSettings\.', 0),
    # 1. settings and choices
    (r'^parameters/', 1), (r'^models/sph(Models|PairPolicy)\.H$', 1),
    (r'^models/[^/]+/[A-Za-z]+Model\.', 1),
    (r'^models/momentum/momentumForm\.', 1),
    (r'^boundaries/sphBoundary/sphBoundary\.H$', 1),
    (r'^filters/densityFilterModel\.', 1),
    (r'^timeSchemes/timeSchemeModel\.', 1),
    # 2. state
    (r'^system/', 2),
    # 3. operations on the state
    (r'^interaction/', 3), (r'^boundaries/(?!motion/)', 3),
    (r'^filters/', 3), (r'^timeSchemes/', 3), (r'^models/', 3),
    (r'^neighbours/', 3),
    # 4. the case
    (r'^seeding/', 4), (r'^boundaries/motion/', 4), (r'^parallel/', 4),
    (r'^io/', 4),
    # 5. the step and the run
    (r'^step/', 5), (r'^solver/', 5),
]


def layer(rel):
    for pattern, number in LAYERS:
        if re.search(pattern, rel):
            return number
    return None


def main(tree):
    src = os.path.join(tree, 'src', 'sph')
    files = {}
    for folder, dirs, names in os.walk(src):
        dirs[:] = [d for d in dirs if d not in ('lnInclude', 'Make')]
        for name in names:
            if name.endswith(('.H', '.C')):
                files[name] = os.path.relpath(os.path.join(folder, name), src)
    includes = upward = unplaced = 0
    for rel in sorted(files.values()):
        own = layer(rel)
        if own is None:
            print(f'{rel}: no layer')
            unplaced += 1
            continue
        with open(os.path.join(src, rel)) as source:
            for number, line in enumerate(source, 1):
                m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                if not m or m.group(1) not in files:
                    continue
                includes += 1
                target = files[m.group(1)]
                other = layer(target)
                if other is not None and other > own:
                    print(f'{rel}:{number} (layer {own}) includes {target}'
                          f' (layer {other})')
                    upward += 1
    print(f'{len(files)} files, {includes} includes, {upward} upward,'
          f' {unplaced} without a layer')
    return 1 if upward or unplaced or not files else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else '.'))
