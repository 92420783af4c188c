/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphBodyDynamics

Description
    The dynamics of the bodies the water moves: OpenFOAM's own solver of a
    dynamicMeshDict's motionSolver, selected by its name, behind one
    interface (sphFloatingBodies sums the water's forces and places the
    particles; this family moves the bodies):
        rigidBodyMotion         RBD::rigidBodyMotion (sphRigidBodyDynamics)
        sixDoFRigidBodyMotion   sixDoFRigidBodyMotion (sphSixDoFBodyDynamics)
    Called once per step, outside the particle loops.

SourceFiles
    sphBodyDynamics.C

\*---------------------------------------------------------------------------*/

#ifndef sphBodyDynamics_H
#define sphBodyDynamics_H

#include "fvMesh.H"
#include "septernion.H"
#include "wordRes.H"

namespace Foam
{

//- A body's pose and velocity at one time: x -> T x from its initial
//  state; the velocity of a point r of the body v + omega ^ (r - origin)
struct sphBodyPose
{
    septernion T;
    point origin;
    vector v;
    vector omega;

    vector velocity(const point& r) const
    {
        return v + (omega ^ (r - origin));
    }
};


class sphBodyDynamics
{
public:

    virtual ~sphBodyDynamics() = default;

    //- The dynamics of motionSolver `solver` from its coefficients, the
    //  state of <startTime>/uniform/<stateName> if that is there (as
    //  OpenFOAM's mesh motion solvers take it); nullptr for another solver
    static autoPtr<sphBodyDynamics> New
    (
        const word& solver,
        const fvMesh& mesh,
        const dictionary& coeffs
    );

    //- The bodies that have wall patches, and the patches of each
    virtual const wordList& names() const = 0;
    virtual const List<wordRes>& patches() const = 0;

    //- Move the bodies from t0 to t1 by the water's force F and moment M
    //  (about the origin) on each, and gravity g
    virtual void solve
    (
        const scalar t0,
        const scalar t1,
        const vectorField& F,
        const vectorField& M,
        const vector& g
    ) = 0;

    //- Each body's present pose
    virtual List<sphBodyPose> poses() const = 0;

    //- The state: its file's name in uniform/, its entries (at the
    //  stream's precision), and a restart from them
    virtual word stateName() const = 0;
    virtual void writeState(dictionary& state) const = 0;
    virtual void readState(const dictionary& state) = 0;

    //- What the log says of body b, after its name
    virtual string describe(const label b) const = 0;


protected:

    //- The state a run starts from, as OpenFOAM's mesh motion solvers
    //  take it: <startTime>/uniform/<stateName> if that is there, else
    //  the coefficients
    static dictionary startState
    (
        const fvMesh& mesh,
        const word& stateName,
        const dictionary& coeffs
    );
};

} // End namespace Foam

#endif
