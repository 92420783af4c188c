/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphFloatingBodies.H"
#include "sphSystem.H"
#include "sphBoundary.H"
#include "fullPrecision.H"
#include "IOdictionary.H"
#include "sphMeshDepth.H"

Foam::sphFloatingBodies::sphFloatingBodies
(
    autoPtr<sphBodyDynamics>&& dynamics,
    const fvMesh& mesh,
    const dictionary& coeffs,
    const boolList& wallPatches,
    const label emptyDir
)
:
    dynamics_(std::move(dynamics)),
    emptyDir_(emptyDir),
    depth_(sphMeshDepth(mesh)),
    tBefore_(mesh.time().value()),
    tAfter_(mesh.time().value())
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    patchNames_ = patches.names();
    bodyOfPatch_.setSize(patches.size(), -1);
    const wordList& names = dynamics_->names();
    forAll(names, b)
    {
        const wordRes& wanted = dynamics_->patches()[b];
        const labelList found(patches.patchSet(wanted).sortedToc());
        if (found.empty())
        {
            FatalIOErrorInFunction(coeffs)
                << "Body " << names[b] << ": no patch matches patches "
                << flatOutput(wanted) << ". The mesh's patches: "
                << flatOutput(patches.names()) << exit(FatalIOError);
        }
        for (const label patchi : found)
        {
            if (!wallPatches[patchi])
            {
                FatalIOErrorInFunction(coeffs)
                    << "Body " << names[b] << ": patch "
                    << patches[patchi].name() << " is not a wall (type wall,"
                    << " or a wall condition on U): only walls have boundary"
                    << " particles to move" << exit(FatalIOError);
            }
            if (bodyOfPatch_[patchi] >= 0)
            {
                FatalIOErrorInFunction(coeffs)
                    << "Patch " << patches[patchi].name() << " belongs to"
                    << " bodies " << names[bodyOfPatch_[patchi]] << " and "
                    << names[b] << exit(FatalIOError);
            }
            bodyOfPatch_[patchi] = b;
        }
        patches_.append(found);
    }
    if (patches_.empty())
    {
        FatalIOErrorInFunction(coeffs)
            << "No body has patches: sphFoam moves the boundary particles of"
            << " a body's wall patches" << exit(FatalIOError);
    }
    particleIds_.setSize(size());
    force_.setSize(size(), Zero);
    moment_.setSize(size(), Zero);
    before_ = dynamics_->poses();
    after_ = before_;
}


Foam::sphFloatingBodies::~sphFloatingBodies()
{}


void Foam::sphFloatingBodies::setReference(const sphParticles& boundary)
{
    List<DynamicList<label>> ids(size());
    forAll(boundary.id, i)
    {
        const label b = bodyOfPatch(boundary.patch[i]);
        if (b >= 0)
        {
            ids[b].append(boundary.id[i]);
        }
    }
    slotOf_.setSize(boundary.size() ? max(boundary.id) + 1 : 0);
    slotOf_ = -1;
    forAll(ids, b)
    {
        particleIds_[b] = ids[b];
        Foam::sort(particleIds_[b]);
        forAll(particleIds_[b], k)
        {
            slotOf_[particleIds_[b][k]] = k;
        }
    }
}


void Foam::sphFloatingBodies::advance
(
    const sphSystem& s,
    const scalar t0,
    const scalar t1
)
{
    const sphParticles& B = s.boundary;
    const label nB = size();

    // The water's force on each of this rank's body particles (one rank
    // owns each), by slot; the others' slots zero, so the sum over ranks
    // is every particle's own force, bit for bit (a sum over the body's
    // particles only: sphSampling's sumByCell gathers every grid cell,
    // too much for every step). Their places are every rank's
    DynamicList<label> mine;
    List<vectorField> fSlot(nB), rSlot(nB);
    forAll(fSlot, b)
    {
        fSlot[b].setSize(particleIds_[b].size(), Zero);
        rSlot[b].setSize(particleIds_[b].size(), Zero);
    }
    forAll(B.id, i)
    {
        const label b = bodyOfPatch(B.patch[i]);
        if (b >= 0)
        {
            rSlot[b][slotOf_[B.id[i]]] = B.r[i];
            if (!(B.halo.size() && B.halo[i]))
            {
                mine.append(i);
            }
        }
    }
    vectorField f;
    s.models.boundary->forces(s, mine, f);
    forAll(mine, k)
    {
        const label i = mine[k];
        fSlot[bodyOfPatch(B.patch[i])][slotOf_[B.id[i]]] = f[k];
    }

    forAll(fSlot, b)
    {
        reduce(fSlot[b], sumOp<vectorField>());
        vector F(Zero), M(Zero);
        forAll(fSlot[b], k)
        {
            F += fSlot[b][k];
            M += rSlot[b][k] ^ fSlot[b][k];
        }
        F *= depth_;
        M *= depth_;
        if (emptyDir_ >= 0)
        {
            // In the plane, turning about the empty direction only
            F[emptyDir_] = 0;
            const scalar turn = M[emptyDir_];
            M = Zero;
            M[emptyDir_] = turn;
        }
        force_[b] = F;
        moment_[b] = M;
    }
    dynamics_->solve(t0, t1, force_, moment_, s.g);

    before_ = after_;
    tBefore_ = t0;
    after_ = dynamics_->poses();
    tAfter_ = t1;
}


Foam::sphFloatingBodies::pose Foam::sphFloatingBodies::at
(
    const label b,
    const scalar t
) const
{
    const scalar tol = 1e-12*max(scalar(1), mag(tAfter_));
    if (mag(t - tAfter_) <= tol)
    {
        return after_[b];
    }
    if (mag(t - tBefore_) <= tol)
    {
        return before_[b];
    }
    if (t < tBefore_ || t > tAfter_)
    {
        FatalErrorInFunction
            << "Floating body " << names()[b] << " is asked for time " << t
            << ", outside its last step from " << tBefore_ << " to "
            << tAfter_ << exit(FatalError);
    }
    const scalar w = (t - tBefore_)/(tAfter_ - tBefore_);
    const pose& p0 = before_[b];
    const pose& p1 = after_[b];
    return pose
    {
        slerp(p0.T, p1.T, w),
        (1 - w)*p0.origin + w*p1.origin,
        (1 - w)*p0.v + w*p1.v,
        (1 - w)*p0.omega + w*p1.omega
    };
}


void Foam::sphFloatingBodies::writeState(dictionary& state) const
{
    const fullPrecision precision;
    dictionary d;
    dynamics_->writeState(d);
    state.add(dynamics_->stateName(), d);
}


void Foam::sphFloatingBodies::readState(const dictionary& state)
{
    dynamics_->readState(state.subDict(dynamics_->stateName()));
    before_ = dynamics_->poses();
    after_ = before_;
    tBefore_ = state.get<scalar>("time");
    tAfter_ = tBefore_;
}


void Foam::sphFloatingBodies::write(const objectRegistry& db) const
{
    IOdictionary dict
    (
        IOobject
        (
            dynamics_->stateName(),
            db.time().timeName(),
            "uniform",
            db,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    {
        const fullPrecision precision;
        dynamics_->writeState(dict);
    }
    // ASCII, as OpenFOAM's mesh motion solvers write it
    dict.regIOobject::writeObject
    (
        IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED,
        true
    );
}


void Foam::sphFloatingBodies::report(Ostream& os) const
{
    forAll(patches_, b)
    {
        wordList patchNames(patches_[b].size());
        forAll(patchNames, k)
        {
            patchNames[k] = patchNames_[patches_[b][k]];
        }
        os  << "Floating body " << names()[b] << " ("
            << dynamics_->describe(b).c_str() << "): the"
            << " boundary particles of " << flatOutput(patchNames)
            << " move with it" << endl;
    }
}


void Foam::sphFloatingBodies::status(Ostream& os, const scalar t) const
{
    forAll(patches_, b)
    {
        const pose P = at(b, t);
        os  << "Floating body " << names()[b] << ": origin " << P.origin
            << ", velocity " << P.v << ", angular velocity " << P.omega
            << ", water's force " << force_[b] << nl;
    }
}


// ************************************************************************* //
