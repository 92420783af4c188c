/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphRigidBodyDynamics.H"
#include "rigidBodyMotion.H"
#include "OneConstant.H"

Foam::sphRigidBodyDynamics::sphRigidBodyDynamics
(
    const fvMesh& mesh,
    const dictionary& coeffs
)
:
    time_(mesh.time()),
    coeffs_(coeffs),
    nIter_(coeffs.getOrDefault<label>("nIter", 1))
{
    makeModel(startState(mesh, stateName(), coeffs_));

    if (coeffs_.found("ramp"))
    {
        ramp_ = Function1<scalar>::New("ramp", coeffs_);
    }
    else
    {
        ramp_.reset(new Function1Types::OneConstant<scalar>("ramp"));
    }

    const dictionary& bodies = coeffs_.subDict("bodies");
    for (const entry& e : bodies)
    {
        if (!e.isDict() || !e.dict().found("patches"))
        {
            continue;
        }
        const label id = model_->bodyID(e.keyword());
        if (id < 0)
        {
            FatalIOErrorInFunction(e.dict())
                << "Body " << e.keyword() << " is merged into another body"
                << " and cannot have patches of its own" << exit(FatalIOError);
        }
        names_.append(e.keyword());
        ids_.append(id);
        patches_.append(e.dict().get<wordRes>("patches"));
    }
}


Foam::sphRigidBodyDynamics::~sphRigidBodyDynamics()
{}


void Foam::sphRigidBodyDynamics::makeModel(const dictionary& state)
{
    model_.reset(new RBD::rigidBodyMotion(time_, coeffs_, state));
}


void Foam::sphRigidBodyDynamics::solve
(
    const scalar t0,
    const scalar t1,
    const vectorField& F,
    const vectorField& M,
    const vector& g
)
{
    const scalar ramp = ramp_->value(t1);
    Field<spatialVector> fx(model_->nBodies(), Zero);
    forAll(ids_, b)
    {
        fx[ids_[b]] = ramp*spatialVector(M[b], F[b]);
    }
    model_->newTime();
    model_->g() = ramp*g;
    for (label iter = 0; iter < nIter_; ++iter)
    {
        model_->solve(t1, t1 - t0, scalarField(model_->nDoF(), Zero), fx);
    }
}


Foam::List<Foam::sphBodyPose> Foam::sphRigidBodyDynamics::poses() const
{
    List<sphBodyPose> P(ids_.size());
    forAll(P, b)
    {
        const label id = ids_[b];
        const spatialTransform X0(model_->X0(id));
        // From the initial state to the present one, as OpenFOAM moves
        // the body's points
        P[b].T = septernion(X0.inv() & model_->X00(id));
        P[b].origin = X0.r();
        const spatialVector v(model_->v(id, Zero));
        P[b].v = v.l();
        P[b].omega = v.w();
    }
    return P;
}


void Foam::sphRigidBodyDynamics::writeState(dictionary& state) const
{
    model_->state().write(state);
}


void Foam::sphRigidBodyDynamics::readState(const dictionary& state)
{
    makeModel(state);
}


Foam::string Foam::sphRigidBodyDynamics::describe(const label b) const
{
    return
        "rigidBodyMotion, " + Foam::name(model_->nDoF())
      + " degrees of freedom in the model";
}


// ************************************************************************* //
