/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphRigidBodyDynamics

Description
    motionSolver rigidBodyMotion: OpenFOAM's RBD::rigidBodyMotion built
    from rigidBodyMotionCoeffs (every body, joint, restraint and solver of
    v1912). The bodies with `patches` are moved. Each step is handed over as
    rigidBodyMeshMotion hands it: gravity ramp g inside the model, the
    forces ramp (M, F) with the moment about the origin, `nIter` solves;
    the model solves on the master and scatters its state. A body's pose
    is the septernion of X0^-1 X00, its transform from the initial state to
    the present one.

SourceFiles
    sphRigidBodyDynamics.C

\*---------------------------------------------------------------------------*/

#ifndef sphRigidBodyDynamics_H
#define sphRigidBodyDynamics_H

#include "sphBodyDynamics.H"
#include "Function1.H"

namespace Foam
{

namespace RBD
{
    class rigidBodyMotion;
}

class sphRigidBodyDynamics
:
    public sphBodyDynamics
{
    // Private Data

        const Time& time_;
        dictionary coeffs_;
        autoPtr<RBD::rigidBodyMotion> model_;
        autoPtr<Function1<scalar>> ramp_;
        label nIter_;

        wordList names_;
        labelList ids_;
        List<wordRes> patches_;


    // Private Member Functions

        void makeModel(const dictionary& state);


public:

    sphRigidBodyDynamics(const fvMesh& mesh, const dictionary& coeffs);
    ~sphRigidBodyDynamics();

    const wordList& names() const { return names_; }
    const List<wordRes>& patches() const { return patches_; }
    void solve(const scalar t0, const scalar t1, const vectorField& F,
        const vectorField& M, const vector& g);
    List<sphBodyPose> poses() const;
    word stateName() const { return "rigidBodyMotionState"; }
    void writeState(dictionary& state) const;
    void readState(const dictionary& state);
    string describe(const label b) const;
};

} // End namespace Foam

#endif
