/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSixDoFBodyDynamics.H"
#include "sixDoFRigidBodyMotion.H"

Foam::sphSixDoFBodyDynamics::sphSixDoFBodyDynamics
(
    const fvMesh& mesh,
    const dictionary& coeffs
)
:
    time_(mesh.time()),
    coeffs_(coeffs),
    deltaT0_(-1)
{
    coeffs_.set("report", false);
    motion_.reset
    (
        new sixDoFRigidBodyMotion
        (
            coeffs_, startState(mesh, stateName(), coeffs_), time_
        )
    );
    patches_.append(coeffs_.get<wordRes>("patches"));
    // The body has no name of its own: its first patch's
    names_.append(patches_[0].size() ? word(patches_[0][0]) : word("body"));
}


Foam::sphSixDoFBodyDynamics::~sphSixDoFBodyDynamics()
{}


void Foam::sphSixDoFBodyDynamics::solve
(
    const scalar t0,
    const scalar t1,
    const vectorField& F,
    const vectorField& M,
    const vector& g
)
{
    const scalar dt = t1 - t0;
    const sixDoFRigidBodyMotion& m = motion_();
    const scalar mass = m.mass();
    // About the centre of rotation
    const vector tau = M[0] - (m.centreOfRotation() ^ F[0]);
    motion_->newTime();
    motion_->update
    (
        true,
        F[0] + mass*g,
        tau + mass*(m.momentArm() ^ g),
        dt,
        deltaT0_ > 0 ? deltaT0_ : dt
    );
    deltaT0_ = dt;
}


Foam::List<Foam::sphBodyPose> Foam::sphSixDoFBodyDynamics::poses() const
{
    const sixDoFRigidBodyMotion& m = motion_();
    // x -> R x + a, R's columns the images of the axes
    const point a(m.transform(point::zero));
    tensor R;
    for (direction k = 0; k < 3; ++k)
    {
        vector e(Zero);
        e[k] = 1;
        R.col(k, m.transform(e) - a);
    }
    List<sphBodyPose> P(1);
    P[0].T = septernion(-(R.T() & a), quaternion(R));
    P[0].origin = m.centreOfRotation();
    P[0].v = m.velocity(P[0].origin);
    P[0].omega = m.omega();
    return P;
}


void Foam::sphSixDoFBodyDynamics::writeState(dictionary& state) const
{
    motion_->state().write(state);
    state.add("deltaT0", deltaT0_);
}


void Foam::sphSixDoFBodyDynamics::readState(const dictionary& state)
{
    motion_.reset(new sixDoFRigidBodyMotion(coeffs_, state, time_));
    deltaT0_ = state.get<scalar>("deltaT0");
    // The uninterrupted run relaxes every update after its first: so
    // does this one (OpenFOAM's flag is static; a copy's update clears it)
    sixDoFRigidBodyMotion first(coeffs_, state, time_);
    first.update(true, Zero, Zero, deltaT0_, deltaT0_);
}


Foam::string Foam::sphSixDoFBodyDynamics::describe(const label) const
{
    return "sixDoFRigidBodyMotion, mass " + Foam::name(motion_->mass()) + " kg";
}


// ************************************************************************* //
