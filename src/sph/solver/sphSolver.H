/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphSolver

Description
    A WCSPH run on an OpenFOAM case: reads constant/sphProperties and
    constant/g, seeds the particles from the mesh and the water volume
    fraction (or restarts from the cloud of the start time), and steps in
    time with OpenFOAM's Time, writing at its write times.

    Time step: CFL conditions of Monaghan & Kos, limited by maxDeltaT of
    controlDict if given; controlDict's deltaT bounds the first step. With
    writeControl adjustableRunTime the steps land exactly on write times
    and on endTime, as interFoam does, so both solvers share time folders.

SourceFiles
    sphSolver.C

\*---------------------------------------------------------------------------*/

#ifndef sphSolver_H
#define sphSolver_H

#include "fvMesh.H"
#include "volFieldsFwd.H"
#include "IOdictionary.H"
#include "meshSearch.H"
#include "sphParameters.H"
#include "sphSystem.H"
#include "sphStep.H"
#include "sphDecomposition.H"
#include "sphWallMotion.H"
#include "sphSeeding.H"
#include "clockTime.H"
#include "sphSystemObject.H"
#include "sphOutputFormats.H"
#include "sphParticleCount.H"
#include "sphInflow.H"

namespace Foam
{

class sphSolver
{
    // Private Data

        Time& runTime_;
        const fvMesh& mesh_;
        IOdictionary properties_;
        //- constant/transportProperties, if the case has it (interFoam's)
        autoPtr<IOdictionary> transport_;
        sphParameters params_;
        vector g_;
        label nLayers_;
        autoPtr<sphSeeding> seeding_;
        //- Who owns which particles (parallel runs only)
        autoPtr<sphDecomposition> decomposition_;
        autoPtr<sphWallMotion> wallMotion_;

        //- How far each displaced wall patch goes back, as seeded (by
        //  patch index; written by name in the state for a restart)
        Map<scalar> drawnBack_;
        //- The inlets (null without)
        autoPtr<sphInflow> inflow_;
        autoPtr<sphSystem> system_;
        autoPtr<sphSystemObject> registration_;
        meshSearch search_;
        sphRates rates_;
        sphOutputFormats formats_;

        word cloudName_;

        //- Steps taken since the run began (restarts included)
        label step_;
        //- Origin of the write schedule
        scalar writeOrigin_;
        //- Fluid particles seeded, created and removed
        sphParticleCount count_;

        //- Performance counters of this session
        label stepsThisRun_;
        double loopSeconds_;
        double loopCpuSeconds_;
        //- Wall time of the particles' coming in and going out (the
        //  inlets' buffers, the test of every particle against the domain)
        double inOutSeconds_;

    // Private Member Functions

        static IOdictionary readProperties(const Time& runTime);

        static autoPtr<IOdictionary> readTransport(const Time& runTime);

        //- constant/g, none along the empty direction of a 2D case
        static vector caseGravity(const Time& runTime, const fvMesh& mesh);

        //- Particles of this rank's share, summed over ranks
        static label nParticles(const sphParticles& particles);

        //- What the settings derive (nDims, h, c0, layers, mass), for the
        //  settings table
        void logDerivedSettings
        (
            const sphParticles& boundary,
            const scalar c0
        ) const;

        //- The decomposition (in parallel) and the system of the seeded or
        //  restarted particles, on a grid over the walls' sweep
        void makeSystem
        (
            sphParticles&& fluid,
            sphParticles&& boundary,
            const scalar c0,
            autoPtr<sphKernel>&& kernel
        );

        //- The first time of the case, the one seeding starts from
        scalar firstTimeOfCase() const;

        //- With startFrom latestTime, go back from a latest time that a
        //  killed run left incomplete to the latest complete one
        void passOverIncompleteTime();

        //- The walls' motion and the seeding of the case (the water from
        //  alpha if given, else the walls only). The still walls reach
        //  under the displaced walls as far as these go back by the case's
        //  endTime, or as the state of a run being restarted says.
        void makeSeeding
        (
            const volScalarField* alpha,
            const dictionary* state = nullptr
        );

        //- The water fraction of the start time, checked to hold water
        tmp<volScalarField> readWater() const;

        //- c0 if given, else coefSound times the larger of the dam-break
        //  speed 2 sqrt(g H) and the moving walls' largest speed to
        //  endTime
        scalar soundSpeed(const sphSeeding& S, const scalar gH) const;

        //- Fresh particles from the water of the start time
        void seed
        (
            sphParticles& fluid,
            sphParticles& boundary,
            scalar& c0,
            const sphKernel& kernel
        );

        void restart(sphParticles& fluid, sphParticles& boundary, scalar& c0);

        //- Warn if cells holding water are larger than the kernel support
        void warnCoarseWaterCells(const volScalarField& alpha) const;

        //- The fluid's velocity from U of the start time, if it has one
        void setInitialVelocity(sphParticles& fluid) const;

        //- Stop if the cloud read at a restart does not belong to the
        //  run's state or does not lie in the mesh
        void checkCloud
        (
            const sphParticles& fluid,
            const dictionary& state
        ) const;

        //- Time step for this step (CFL, limits, landing on writes)
        scalar chooseDeltaT(scalar& target) const;

        //- Where a fluid particle at p is in the seeded domain, carried by
        //  the walls' motion: in it (INSIDE or CUT), past an open patch,
        //  or OUTSIDE
        sphDomainMask::state domainState
        (
            const point& p,
            const UList<septernion>& frames
        ) const;

        //- The moving walls: their motion, the grid box that holds their
        //  sweep, and a check that the start does not move them
        void setUpWallMotion(const sphParticles& boundary, boundBox& gridBox);

        //- Remove the fluid particles that left the domain this step:
        //  out through an open patch, or lost through a wall (which stops
        //  the run past maxLostFraction)
        void removeLeavingParticles();

        //- The inlets' buffer particles that crossed into the domain join
        //  the fluid (counted as created)
        void admitInflow();

        //- The inlets of the seeding, their next id from the largest id
        //  seeded (seeding) or from the state (a restart); mass: the
        //  particles', c0: the run's sound speed
        void setUpInflow
        (
            const dictionary* state,
            const scalar mass,
            const scalar c0
        );
        //- Stop, on every rank, if any rank's step made a particle bad
        void checkStep(const label bad) const;

        void write();
        //- Write the chosen formats beside the cloud, given this rank's
        //  fluid particles; returns their wall times, for the log
        string writeFormats
        (
            sphOutputFormats& formats,
            const sphParticles& fluid
        ) const;

        void log(const clockTime& clock) const;

public:

    //- How to start: restart from the cloud of the start time if there is
    //  one (else seed), or always seed afresh
    enum class startMode { restartOrSeed, seed };

    sphSolver
    (
        Time& runTime,
        const fvMesh& mesh,
        const startMode mode = startMode::restartOrSeed
    );

    // Member Functions

        //- Run to endTime (or maxSteps steps, if >= 0)
        void run(const label maxSteps = -1);

        //- Write particle counts, neighbours and speed
        void reportPerformance() const;

        //- Read the particles of the current time (a converter's use)
        void reload();

        //- Write the particles in the given formats
        void writeParticles(sphOutputFormats& formats) const;
};

} // End namespace Foam

#endif
