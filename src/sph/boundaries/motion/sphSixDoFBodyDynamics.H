/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphSixDoFBodyDynamics

Description
    motionSolver sixDoFRigidBodyMotion: OpenFOAM's sixDoFRigidBodyMotion
    built from sixDoFRigidBodyMotionCoeffs (its constraints, restraints and
    solvers), one body whose wall patches are `patches`. Each step is
    handed over as sixDoFRigidBodyMotionSolver hands it: the force plus
    m g, the moment about the centre of rotation plus m (momentArm ^ g),
    the step and the one before it. Its `report` is left out (it would
    print the body's status at every step of the SPH run).
    OpenFOAM relaxes the acceleration (accelerationRelaxation) at every
    update but the first of the process (a static flag): a restart clears
    that flag with an update of a copy of the body, so that it continues
    as the uninterrupted run does.

SourceFiles
    sphSixDoFBodyDynamics.C

\*---------------------------------------------------------------------------*/

#ifndef sphSixDoFBodyDynamics_H
#define sphSixDoFBodyDynamics_H

#include "sphBodyDynamics.H"

namespace Foam
{

class sixDoFRigidBodyMotion;

class sphSixDoFBodyDynamics
:
    public sphBodyDynamics
{
    // Private Data

        const Time& time_;
        dictionary coeffs_;
        autoPtr<sixDoFRigidBodyMotion> motion_;
        //- The step before (for the solvers that take it; none at first)
        scalar deltaT0_;

        wordList names_;
        List<wordRes> patches_;


public:

    sphSixDoFBodyDynamics(const fvMesh& mesh, const dictionary& coeffs);
    ~sphSixDoFBodyDynamics();

    const wordList& names() const { return names_; }
    const List<wordRes>& patches() const { return patches_; }
    void solve(const scalar t0, const scalar t1, const vectorField& F,
        const vectorField& M, const vector& g);
    List<sphBodyPose> poses() const;
    word stateName() const { return "sixDoFRigidBodyMotionState"; }
    void writeState(dictionary& state) const;
    void readState(const dictionary& state);
    string describe(const label b) const;
};

} // End namespace Foam

#endif
