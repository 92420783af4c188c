/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphFloatingBodies

Description
    Bodies that the water moves, from the case's constant/dynamicMeshDict
    as interFoam reads it: motionSolver rigidBodyMotion or
    sixDoFRigidBodyMotion, whose dynamics are OpenFOAM's own
    (sphBodyDynamics), so that one body dictionary drives both solvers.

    Each body with `patches` moves the boundary particles of those wall
    patches. At each step (advance, from t0 to t1):
      - the force of the water on each of the body's boundary particles
        (sphBoundary::forces: pressure and artificial viscosity, the
        reaction of what they exert on the water), summed in the order of
        the particles' ids over every rank, times the mesh's depth in 2D
        (as interFoam's forces on the mesh's thickness), and its moment
        about the origin; in 2D the force in the plane and the moment
        about the empty direction only;
      - the dynamics move the body from t0 to t1 with them;
      - the body's pose and velocity at t1 are kept, those at t0 too: the
        walls are placed at t1, and at times between (the symplectic
        scheme's half step) on the slerp of the two poses with the
        velocities interpolated linearly.
    The water's forces are those of the state at t0 (an explicit coupling,
    as interFoam's: the body moves before the fluid's step).

    The dynamics' state is kept in the run's state at full precision (an
    exact restart) and written as interFoam writes it, in
    <time>/uniform/rigidBodyMotionState or sixDoFRigidBodyMotionState.

SourceFiles
    sphFloatingBodies.C

\*---------------------------------------------------------------------------*/

#ifndef sphFloatingBodies_H
#define sphFloatingBodies_H

#include "sphBodyDynamics.H"

namespace Foam
{

class sphParticles;
class sphSystem;

class sphFloatingBodies
{
public:

    typedef sphBodyPose pose;


private:

    // Private Data

        //- The bodies' dynamics (OpenFOAM's)
        autoPtr<sphBodyDynamics> dynamics_;

        //- The empty direction of a 2D case (-1 in 3D) and the mesh's
        //  depth along it (1 in 3D)
        label emptyDir_;
        scalar depth_;

        //- Of each moving body: its wall patches
        List<labelList> patches_;

        //- The body of each patch, -1 if none; the patches' names
        labelList bodyOfPatch_;
        wordList patchNames_;

        //- Of each body, the ids of its boundary particles in order (every
        //  rank holds all of them: moving walls are shared), and each
        //  boundary particle's place among its body's (by id; -1: none)
        List<labelList> particleIds_;
        labelList slotOf_;

        //- The poses at the start and end of the last step solved
        scalar tBefore_;
        scalar tAfter_;
        List<pose> before_;
        List<pose> after_;

        //- The last force and moment (about the origin) on each body
        vectorField force_;
        vectorField moment_;


public:

    // Constructors

        //- The dynamics' bodies on the mesh's wall patches
        sphFloatingBodies
        (
            autoPtr<sphBodyDynamics>&& dynamics,
            const fvMesh& mesh,
            const dictionary& coeffs,
            const boolList& wallPatches,
            const label emptyDir
        );

        ~sphFloatingBodies();


    // Member Functions

        label size() const { return patches_.size(); }

        //- The moving bodies' names
        const wordList& names() const { return dynamics_->names(); }

        //- The body of patch patchi, -1 if it is not a body's
        label bodyOfPatch(const label patchi) const
        {
            return patchi < bodyOfPatch_.size() ? bodyOfPatch_[patchi] : -1;
        }

        //- The boundary particles of each body, from the seeded set
        void setReference(const sphParticles& boundary);

        //- Solve the bodies from t0 to t1 with the water's forces of the
        //  system's present state (on every rank)
        void advance(const sphSystem& s, const scalar t0, const scalar t1);

        //- Body b's pose at t: at the end of the last step solved, at its
        //  start, or between (a time outside is an error)
        pose at(const label b, const scalar t) const;

        //- The dynamics' state, for an exact restart
        void writeState(dictionary& state) const;
        void readState(const dictionary& state);

        //- Write the state into <time>/uniform as interFoam does
        void write(const objectRegistry& db) const;

        //- The last step's force and moment (about the origin) of the
        //  water on each body
        const vectorField& force() const { return force_; }
        const vectorField& moment() const { return moment_; }

        //- Say what moves
        void report(Ostream& os) const;

        //- Each body's place, velocities and the water's force on it at
        //  t, for the log
        void status(Ostream& os, const scalar t) const;
};

} // End namespace Foam

#endif
