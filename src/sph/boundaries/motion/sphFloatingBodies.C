/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphFloatingBodies.H"
#include "sphSystem.H"
#include "sphBoundary.H"
#include "fullPrecision.H"
#include "rigidBodyMotion.H"
#include "IOdictionary.H"
#include "OneConstant.H"
#include "wordRes.H"

Foam::sphFloatingBodies::sphFloatingBodies
(
    const fvMesh& mesh,
    const dictionary& coeffs,
    const boolList& wallPatches,
    const label emptyDir
)
:
    time_(mesh.time()),
    coeffs_(coeffs),
    nIter_(coeffs.getOrDefault<label>("nIter", 1)),
    emptyDir_(emptyDir),
    depth_(1),
    tBefore_(mesh.time().value()),
    tAfter_(mesh.time().value())
{
    // The state as rigidBodyMeshMotion takes it
    IOobject stateIO
    (
        "rigidBodyMotionState",
        time_.timeName(),
        "uniform",
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (stateIO.typeHeaderOk<IOdictionary>(true))
    {
        makeModel(IOdictionary(stateIO));
    }
    else
    {
        makeModel(coeffs_);
    }

    if (coeffs_.found("ramp"))
    {
        ramp_ = Function1<scalar>::New("ramp", coeffs_);
    }
    else
    {
        ramp_.reset(new Function1Types::OneConstant<scalar>("ramp"));
    }

    if (emptyDir_ >= 0)
    {
        const boundBox& bb = mesh.bounds();
        depth_ = bb.max()[emptyDir_] - bb.min()[emptyDir_];
    }

    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    patchNames_ = patches.names();
    bodyOfPatch_.setSize(patches.size(), -1);
    const dictionary& bodies = coeffs_.subDict("bodies");
    for (const entry& e : bodies)
    {
        if (!e.isDict() || !e.dict().found("patches"))
        {
            continue;
        }
        const dictionary& body = e.dict();
        const word& name = e.keyword();
        const label id = model_->bodyID(name);
        if (id < 0)
        {
            FatalIOErrorInFunction(body)
                << "Body " << name << " is merged into another body and"
                << " cannot have patches of its own" << exit(FatalIOError);
        }
        const wordRes names(body.get<wordRes>("patches"));
        const labelList found(patches.patchSet(names).sortedToc());
        if (found.empty())
        {
            FatalIOErrorInFunction(body)
                << "Body " << name << ": no patch matches patches "
                << flatOutput(names) << ". The mesh's patches: "
                << flatOutput(patches.names()) << exit(FatalIOError);
        }
        const label b = names_.size();
        for (const label patchi : found)
        {
            if (!wallPatches[patchi])
            {
                FatalIOErrorInFunction(body)
                    << "Body " << name << ": patch " << patches[patchi].name()
                    << " is not a wall (type wall, or a wall condition on U):"
                    << " only walls have boundary particles to move"
                    << exit(FatalIOError);
            }
            if (bodyOfPatch_[patchi] >= 0)
            {
                FatalIOErrorInFunction(body)
                    << "Patch " << patches[patchi].name() << " belongs to"
                    << " bodies " << names_[bodyOfPatch_[patchi]] << " and "
                    << name << exit(FatalIOError);
            }
            bodyOfPatch_[patchi] = b;
        }
        names_.append(name);
        bodyIds_.append(id);
        patches_.append(found);
    }
    if (names_.empty())
    {
        FatalIOErrorInFunction(bodies)
            << "No body of rigidBodyMotionCoeffs has patches: sphFoam moves"
            << " the boundary particles of a body's wall patches"
            << exit(FatalIOError);
    }
    particleIds_.setSize(names_.size());
    force_.setSize(names_.size(), Zero);
    moment_.setSize(names_.size(), Zero);
    before_ = poses();
    after_ = before_;
}


Foam::sphFloatingBodies::~sphFloatingBodies()
{}


void Foam::sphFloatingBodies::makeModel(const dictionary& state)
{
    model_.reset(new RBD::rigidBodyMotion(time_, coeffs_, state));
}


Foam::List<Foam::sphFloatingBodies::pose>
Foam::sphFloatingBodies::poses() const
{
    List<pose> P(names_.size());
    forAll(P, b)
    {
        const label id = bodyIds_[b];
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


void Foam::sphFloatingBodies::setReference(const sphParticles& boundary)
{
    List<DynamicList<label>> ids(names_.size());
    forAll(boundary.id, i)
    {
        const label b = bodyOfPatch(boundary.patch[i]);
        if (b >= 0)
        {
            ids[b].append(boundary.id[i]);
        }
    }
    forAll(ids, b)
    {
        particleIds_[b] = ids[b];
        Foam::sort(particleIds_[b]);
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
    const label nB = names_.size();

    // The slot of each particle of a body: its place in the body's ids
    List<Map<label>> slotOf(nB);
    forAll(particleIds_, b)
    {
        slotOf[b].resize(2*particleIds_[b].size());
        forAll(particleIds_[b], k)
        {
            slotOf[b].insert(particleIds_[b][k], k);
        }
    }

    // The water's force on each of this rank's body particles (one rank
    // owns each), by slot; the others' slots zero, so the sum over ranks
    // is every particle's own force and position, bit for bit
    DynamicList<label> mine;
    forAll(B.id, i)
    {
        if (bodyOfPatch(B.patch[i]) >= 0 && !(B.halo.size() && B.halo[i]))
        {
            mine.append(i);
        }
    }
    vectorField f;
    s.models.boundary->forces(s, mine, f);
    List<vectorField> fSlot(nB), rSlot(nB);
    forAll(fSlot, b)
    {
        fSlot[b].setSize(particleIds_[b].size(), Zero);
        rSlot[b].setSize(particleIds_[b].size(), Zero);
    }
    forAll(mine, k)
    {
        const label i = mine[k];
        const label b = bodyOfPatch(B.patch[i]);
        const label slot = slotOf[b][B.id[i]];
        fSlot[b][slot] = f[k];
        rSlot[b][slot] = B.r[i];
    }

    const scalar ramp = ramp_->value(t1);
    Field<spatialVector> fx(model_->nBodies(), Zero);
    forAll(fSlot, b)
    {
        reduce(fSlot[b], sumOp<vectorField>());
        reduce(rSlot[b], sumOp<vectorField>());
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
        fx[bodyIds_[b]] = ramp*spatialVector(M, F);
    }

    model_->newTime();
    model_->g() = ramp*s.g;
    for (label iter = 0; iter < nIter_; ++iter)
    {
        model_->solve(t1, t1 - t0, scalarField(model_->nDoF(), Zero), fx);
    }

    before_ = after_;
    tBefore_ = t0;
    after_ = poses();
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
            << "Floating body " << names_[b] << " is asked for time " << t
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
    model_->state().write(d);
    state.add("rigidBodyMotionState", d);
}


void Foam::sphFloatingBodies::readState(const dictionary& state)
{
    makeModel(state.subDict("rigidBodyMotionState"));
    before_ = poses();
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
            "rigidBodyMotionState",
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
        model_->state().write(dict);
    }
    // ASCII, as rigidBodyMeshMotion writes it
    dict.regIOobject::writeObject
    (
        IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED,
        true
    );
}


void Foam::sphFloatingBodies::report(Ostream& os) const
{
    forAll(names_, b)
    {
        wordList patchNames(patches_[b].size());
        forAll(patchNames, k)
        {
            patchNames[k] = patchNames_[patches_[b][k]];
        }
        os  << "Floating body " << names_[b] << " (rigidBodyMotion, "
            << model_->nDoF() << " degrees of freedom in the model): the"
            << " boundary particles of " << flatOutput(patchNames)
            << " move with it" << endl;
    }
}


// ************************************************************************* //
