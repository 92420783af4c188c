/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphDecomposition

Description
    Which rank owns which particles in a parallel run, and the exchanges
    of particles between ranks through OpenFOAM's Pstream.

    Ownership goes by the cells of the neighbour grid: each grid cell
    belongs to the rank whose part of the decomposed mesh holds most of
    its seeding lattice points (cells outside the mesh, behind the walls,
    to the rank of a neighbouring cell). Every rank knows every cell's
    owner, so a particle's owner is a function of its position alone.

    Each rank holds its own particles and, as halo particles, copies of
    the particles of the other ranks' cells within haloLayers cells of its
    own. The neighbour sums of a particle run over the same particles in
    the same order as in serial (cellLinkedList sorts by cell and id), so
    its rates are bit for bit those of the serial run. Fluid particles
    are handed over and the halos rebuilt at every exchange. Boundary
    particles of still walls stay on the ranks that need them, and only
    their densities are refreshed from their owners; where the walls move,
    every rank holds every boundary particle (in the same order: sorted
    by cell and id), each is owned by the rank of its cell at the time,
    and the densities are shared by a sum over the ranks of each owner's
    value and the others' zeros (exact).

    haloLayers: 2 (the rates of the first halo layer, and what is derived
    from neighbours, such as the kernel gradient correction and the SPS
    stress, are then right on it), more where the ghost nodes of the
    modified dynamic boundaries reach further.

SourceFiles
    sphDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef sphDecomposition_H
#define sphDecomposition_H

#include "cellLinkedList.H"
#include "sphParticles.H"
#include "meshSearch.H"
#include "septernion.H"
#include "taitEquationOfState.H"

namespace Foam
{

class sphSeeding;

class sphDecomposition
{
    // Private Data

        //- The neighbour grid (its geometry only)
        cellLinkedList grid_;

        label haloLayers_;

        //- Rank owning each grid cell
        labelList cellOwner_;

        //- For each cell of this rank: the other ranks that hold its
        //  particles as halos (empty for the other cells)
        labelListList haloRanks_;

        //- 1 for the cells of this rank and those within haloLayers
        List<char> needed_;

        //- Boundary halo refresh: local indices sent to / received from
        //  each rank, in the (sorted) boundary order
        labelListList boundarySend_;
        labelListList boundaryRecv_;

        //- What the exchanges cost this rank: wall time and bytes sent
        mutable double exchangeSeconds_;
        mutable double bytesSent_;


    // Private Member Functions

        void assignCells(const sphSeeding& seeding);

        void findHaloRanks();


public:

    // Constructors

        //- From the seeding (its lattice ranks), the grid of the
        //  neighbour search and the halo depth in cells
        sphDecomposition
        (
            const sphSeeding& seeding,
            const boundBox& gridBox,
            const scalar cellSize,
            const label haloLayers,
            const point* gridAnchor = nullptr
        );


    // Member Functions

        label haloLayers() const { return haloLayers_; }

        //- Wall time this rank spent in the exchanges, and the bytes it
        //  sent, since the start
        double exchangeSeconds() const { return exchangeSeconds_; }
        double bytesSent() const { return bytesSent_; }

        //- Rank owning position p
        label owner(const point& p) const
        {
            return cellOwner_[grid_.cellIndex(p)];
        }

        //- Rank owning each grid cell
        const labelList& cellOwner() const { return cellOwner_; }

        //- Keep the boundary particles this rank owns or holds as halos
        //  (from all of them), halo flags set
        void selectBoundary(sphParticles& boundary) const;

        //- After the boundary particles are sorted: what is sent to and
        //  received from each rank when their densities are refreshed
        void setBoundaryExchange(const sphParticles& boundary);

        //- Densities of the halo boundary particles from their owners
        void refreshBoundary(sphParticles& boundary) const;

        //- Moving walls: the halo flags of every boundary particle from
        //  its position (each rank holds them all)
        void setBoundaryOwners(sphParticles& boundary) const;

        //- Moving walls: every rank takes each boundary particle's
        //  densities from its owner
        void shareBoundary(sphParticles& boundary) const;

        //- Drop the fluid halos, hand the particles that left this rank's
        //  cells to their owners, and take the halos afresh (unsorted)
        void exchangeFluid(sphParticles& fluid) const;

        //- This rank's particles only (copies)
        static sphParticles owned(const sphParticles& particles);

        //- Before the cloud is written: hand each of this rank's particles
        //  (no halos) whose place, taken by toMesh if given, is outside
        //  this rank's part of the mesh to the lowest rank whose part
        //  holds it, so that its cell and barycentric coordinates are a
        //  cell of the part that writes it (reconstructPar and OpenFOAM's
        //  readers place it right). Arrivals go after the particles kept,
        //  their pressure from eos; a place no part holds stays here
        static void handToMeshParts
        (
            sphParticles& fluid,
            const meshSearch& search,
            const septernion* toMesh,
            const taitEquationOfState& eos
        );
};


} // End namespace Foam

#endif
