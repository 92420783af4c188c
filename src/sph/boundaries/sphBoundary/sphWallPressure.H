/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphWallPressure

Description
    The pressure of the water on a wall at a point of the wall, measured as
    a transducer measures it: the force on the wall near the point per wall
    area (docs/method.md, section 12). The force is that of the fluid on
    the boundary particles behind the wall (sphBoundary::forces,
    the reaction of what they exert on the fluid, so the pressure summed
    over a wall is the wall force). The point's wall is that of its nearest
    boundary particle, whose offset from its wall point gives the normal n;
    the particles behind that wall (offset along n; corner particles and
    other walls left out) are weighed by w = 1 - s/dx, s the distance of
    their wall point from the point along the wall, and
        p = sum_b w_b F_b.n / sum_first-layer w_b dx^(nDims-1),
    the force per wall area interpolated linearly between the columns of
    boundary particles, in 2D per unit depth as the particles are.

SourceFiles
    sphWallPressure.C

\*---------------------------------------------------------------------------*/

#ifndef sphWallPressure_H
#define sphWallPressure_H

#include "sphSystem.H"

namespace Foam
{
namespace sphWallPressure
{

//- Whether x lies on a wall (within dx/2 of the wall of its nearest
//  boundary particle); if so, p is the water's pressure on it there
bool atWall(const sphSystem& s, const point& x, scalar& p);

}
}

#endif
