/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    forFluidNeighbours(s, i, supp2, visit): the neighbours of fluid particle
    i within the kernel support, the fluid particles first, then the
    boundary particles, each in particle order (forPairsWithin), as
    visit(P, j, d, r2): P the fluid or the boundary particles, d = r_i - r_j,
    r2 = |d|^2. The walk of the particle loops outside the pair loop
    (kernel sums, gradient correction, SPS stress, density filters).

\*---------------------------------------------------------------------------*/

#ifndef sphFluidNeighbours_H
#define sphFluidNeighbours_H

#include "sphSystem.H"
#include "sphPairWalk.H"

namespace Foam
{

template<class Visitor>
inline void forFluidNeighbours
(
    const sphSystem& s,
    const label i,
    const scalar supp2,
    Visitor&& visit
)
{
    const sphParticles& F = s.fluid;
    const sphParticles& B = s.boundary;
    forPairsWithin
    (
        s.fluidCells, F.cell[i], F.r[i], F.r.cdata(), supp2,
        [&](const label j, const vector& d, const scalar r2)
        {
            visit(F, j, d, r2);
        }
    );
    forPairsWithin
    (
        s.boundaryCells, F.cell[i], F.r[i], B.r.cdata(), supp2,
        [&](const label j, const vector& d, const scalar r2)
        {
            visit(B, j, d, r2);
        }
    );
}

} // End namespace Foam

#endif
