/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphSystem

Description
    The state of a WCSPH run and its physics: fluid and boundary particles,
    kernel, equation of state, gravity, the models and the cell-linked
    lists, the rates' workspace, in parallel the decomposition and with
    moving walls their motion; the CFL time step of Monaghan & Kos. The
    operations of a step on it, in their order, are sphStep's (step/).
    A system is ready once sphStep::start has run.

    The fluid particles are re-sorted by cell every step; the boundary
    particles once if their walls stand still, else every time the walls
    are placed (sphWallMotion).

SourceFiles
    sphSystem.C

\*---------------------------------------------------------------------------*/

#ifndef sphSystem_H
#define sphSystem_H

#include "sphParameters.H"
#include "sphParticles.H"
#include "sphKernel.H"
#include "cellLinkedList.H"
#include "taitEquationOfState.H"
#include "sphRates.H"
#include "tensorField.H"

namespace Foam
{

class sphWallMotion;
class sphInflow;
class sphDecomposition;

class sphSystem
{
public:

    // Public Data

        const sphParameters& params;
        const sphModels& models;
        const label nDims;
        //- The empty direction of a 2D system (-1 in 3D)
        const label emptyDir;
        const vector g;
        const scalar h;
        const taitEquationOfState eos;
        autoPtr<sphKernel> kernel;

        sphParticles fluid;
        sphParticles boundary;

        //- Cells per kernel support along x of the pair loop's cell lists,
        //  by dimension: in 3D 4, with the rows cut to the support's
        //  extent (cellLinkedList), near half the candidates per fluid
        //  particle and a quarter less time per step; in 2D 1, whole rows
        //  (4 with cut rows measured 5-10 % slower there: the work per row
        //  outweighs a third fewer candidates)
        static label pairCellsPerSupport(const label nDims)
        {
            return nDims == 3 ? 4 : 1;
        }

        //- Cell lists of fluid and boundary particles (same grid)
        cellLinkedList fluidCells;
        cellLinkedList boundaryCells;

        //- Inverse renormalisation matrix of each fluid particle (kernel
        //  gradient correction only)
        tensorField Linv;

        //- 1/(B + p) of each fluid particle (with density diffusion)
        scalarField invBp;

        //- The ranks' shares and exchanges of a parallel run (else null)
        sphDecomposition* decomposition;

        //- The walls' motion (null where they stand still), the time the
        //  walls are placed at and their largest speed there
        sphWallMotion* wallMotion;
        //- The inlets (or nullptr), set by the run after construction:
        //  their buffer particles' rates follow the inlet's velocity
        const sphInflow* inflow = nullptr;
        scalar wallTime;
        scalar wallSpeed;

    // Constructors

        //- Take the seeded particles (positions, masses, densities set;
        //  boundary particles with their wall points for mdbc); gridBox
        //  must hold every particle and be collapsed along the empty
        //  direction in 2D; the cells are anchored at gridAnchor if given
        //  (cellLinkedList). The kernel is selected from the settings
        //  unless given. In parallel: the fluid particles this rank
        //  seeded or read, every boundary particle, and the
        //  decomposition (over the same grid) that shares them out.
        sphSystem
        (
            const sphParameters& params,
            const label nDims,
            const vector& g,
            const scalar c0,
            const boundBox& gridBox,
            sphParticles&& fluidParticles,
            sphParticles&& boundaryParticles,
            autoPtr<sphKernel>&& selectedKernel = nullptr,
            sphDecomposition* decomposition = nullptr,
            sphWallMotion* wallMotion = nullptr,
            const scalar startTime = 0,
            const point* gridAnchor = nullptr
        );


    // Member Functions

        //- Sort the fluid particles by cell
        void sortFluid();

        //- Time step from the CFL conditions
        scalar cflDeltaT(const sphRates& rates) const;

        //- Check the fluid's new state: index of the first bad particle
        //  or -1
        label firstBadParticle() const;

        //- Remove fluid particles (sorted indices)
        void removeFluid(const labelUList& lost);
};

} // End namespace Foam

#endif
