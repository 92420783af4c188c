/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::cellLinkedList

Description
    Cell-linked list for the neighbour search: a uniform grid of cells no
    smaller than the kernel support over a fixed box. build() sorts the
    particles by cell (counting sort, x fastest), and by id within a cell,
    so that the particles of a row of three neighbouring cells are
    contiguous, and the neighbours of a particle are visited as 3 (2D) or
    9 (3D) contiguous ranges. The visiting order depends only on the
    positions and ids, so sums do not depend on the number of threads or
    ranks, nor on the history.

SourceFiles
    cellLinkedList.C

\*---------------------------------------------------------------------------*/

#ifndef cellLinkedList_H
#define cellLinkedList_H

#include "boundBox.H"
#include "labelVector.H"
#include "sphParticles.H"

namespace Foam
{

class cellLinkedList
{
    // Private Data

        point origin_;
        scalar cellSize_;
        labelVector n_;
        label nCells_;

        //- First particle of each cell (size nCells + 1)
        labelList cellStart_;

public:

    // Constructors

        //- Grid over box with cells of at least cellSize; a direction
        //  whose span is zero (the empty direction of a 2D case) has one cell
        cellLinkedList(const boundBox& box, const scalar cellSize);


    // Member Functions

        const labelVector& nCells() const { return n_; }
        const point& origin() const { return origin_; }
        const labelList& cellStart() const { return cellStart_; }

        //- Cell holding p (p must be inside)
        inline label cellIndex(const point& p) const
        {
            label ix = label((p.x() - origin_.x())/cellSize_);
            label iy = label((p.y() - origin_.y())/cellSize_);
            label iz = label((p.z() - origin_.z())/cellSize_);
            ix = ix < 0 ? 0 : (ix >= n_.x() ? n_.x() - 1 : ix);
            iy = iy < 0 ? 0 : (iy >= n_.y() ? n_.y() - 1 : iy);
            iz = iz < 0 ? 0 : (iz >= n_.z() ? n_.z() - 1 : iz);
            return ix + n_.x()*(iy + n_.y()*iz);
        }

        //- Sort the particles by cell and fill cellStart; particles are
        //  reordered unless sort is false (then they must already be sorted)
        void build(sphParticles& particles, const bool sort = true);

        //- Visit the particles of the cells around celli as contiguous
        //  index ranges, visit(jBegin, jEnd): one per row of cells
        template<class Visitor>
        inline void forNeighbourRanges
        (
            const label celli,
            Visitor&& visit
        ) const
        {
            const label nx = n_.x(), ny = n_.y(), nz = n_.z();
            const label cx = celli % nx;
            const label cy = (celli/nx) % ny;
            const label cz = celli/(nx*ny);
            const label x0 = cx > 0 ? cx - 1 : 0;
            const label x1 = cx < nx - 1 ? cx + 1 : cx;
            const label y0 = cy > 0 ? cy - 1 : 0;
            const label y1 = cy < ny - 1 ? cy + 1 : cy;
            const label z0 = cz > 0 ? cz - 1 : 0;
            const label z1 = cz < nz - 1 ? cz + 1 : cz;
            const label* __restrict__ start = cellStart_.cdata();
            for (label z = z0; z <= z1; ++z)
            {
                for (label y = y0; y <= y1; ++y)
                {
                    const label row = nx*(y + ny*z);
                    visit(start[row + x0], start[row + x1 + 1]);
                }
            }
        }

        //- Visit every particle index j in the cells around celli
        template<class Visitor>
        inline void forNeighbours(const label celli, Visitor&& visit) const
        {
            forNeighbourRanges
            (
                celli,
                [&](const label jBegin, const label jEnd)
                {
                    for (label j = jBegin; j < jEnd; ++j)
                    {
                        visit(j);
                    }
                }
            );
        }

        //- Bytes held by the grid
        label byteSize() const { return cellStart_.size()*sizeof(label); }
};

} // End namespace Foam

#endif
