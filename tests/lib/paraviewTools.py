# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
"""What the ParaView checkers (run with etc/pvpython) share."""


def report(name, ok, why):
    """One PASS/FAIL line"""
    print(("PASS %s" % name) if ok else ("FAIL %s: %s" % (name, why)))


def leaves(block):
    """The datasets of a (multi-block) data object"""
    if block.IsA("vtkMultiBlockDataSet"):
        for i in range(block.GetNumberOfBlocks()):
            b = block.GetBlock(i)
            if b is not None:
                yield from leaves(b)
    else:
        yield block
