/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    forPairsWithin(cells, celli, x, r, supp2, visit): the one neighbour walk
    of every particle loop. Visits each particle j of the cells around
    celli (the cell of point x) that lies within the kernel support,
    |x - r_j|^2 < supp2, as visit(j, d, r2) with d = x - r_j, r2 = |d|^2.
    The visiting order is the particle order, fixed by the sort, so sums
    do not depend on the number of threads.

    forBlocksAround(cells, celli, visit): the same neighbours in blocks of
    Lanes consecutive indices, visit(j0, jEnd) for the block j0 to
    j0 + Lanes - 1 of a range that ends before jEnd (the vectorised pair
    loop tests the support and jEnd per lane). forBlocksAround(cells,
    celli, x, reach, visit): the same with each row's range cut to the
    support's x-extent at that row (cellLinkedList::forNeighbourRangesNear),
    so that fewer lanes fall outside the support.

\*---------------------------------------------------------------------------*/

#ifndef sphPairWalk_H
#define sphPairWalk_H

#include "cellLinkedList.H"

namespace Foam
{

template<class Visitor>
inline void forPairsWithin
(
    const cellLinkedList& cells,
    const label celli,
    const point& x,
    const vector* __restrict__ r,
    const scalar supp2,
    Visitor&& visit
)
{
    // Only rows' parts that the support reaches (a little beyond it): the
    // same particles in the same order as the whole rows give
    cells.forNeighbourRangesNear
    (
        celli, x, std::sqrt(supp2)*(1 + 1e-6),
        [&](const label jBegin, const label jEnd)
        {
            for (label j = jBegin; j < jEnd; ++j)
            {
                const vector d = x - r[j];
                const scalar r2 = magSqr(d);
                if (r2 < supp2)
                {
                    visit(j, d, r2);
                }
            }
        }
    );
}


//- The blocks of the whole rows of cells around celli
template<Foam::label Lanes, class Visitor>
inline void forBlocksAround
(
    const cellLinkedList& cells,
    const label celli,
    Visitor&& visit
)
{
    cells.forNeighbourRanges
    (
        celli,
        [&](const label jBegin, const label jEnd)
        {
            for (label j0 = jBegin; j0 < jEnd; j0 += Lanes)
            {
                visit(j0, jEnd);
            }
        }
    );
}


//- The blocks of the rows' parts within reach of x
template<Foam::label Lanes, class Visitor>
inline void forBlocksAround
(
    const cellLinkedList& cells,
    const label celli,
    const point& x,
    const scalar reach,
    Visitor&& visit
)
{
    cells.forNeighbourRangesNear
    (
        celli, x, reach,
        [&](const label jBegin, const label jEnd)
        {
            for (label j0 = jBegin; j0 < jEnd; j0 += Lanes)
            {
                visit(j0, jEnd);
            }
        }
    );
}

} // End namespace Foam

#endif
