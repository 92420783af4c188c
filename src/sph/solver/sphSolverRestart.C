/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSolver.H"
#include "sphStateIO.H"
#include "sphTime.H"
#include "volFields.H"
#include "cloud.H"


void Foam::sphSolver::passOverIncompleteTime()
{
    // A run killed while it wrote leaves its last time without the state,
    // which is written last: startFrom latestTime then takes the latest
    // complete time, and says so
    auto complete = [&]()
    {
        return
            sphStateIO::cloudExists(mesh_, cloudName_)
         && sphStateIO::stateExists(mesh_);
    };
    const scalar firstTime = firstTimeOfCase();
    if
    (
        complete()
     || runTime_.value() <= firstTime + SMALL
     || runTime_.controlDict().get<word>("startFrom") != "latestTime"
    )
    {
        return;
    }

    const instant incomplete(runTime_.value(), runTime_.timeName());
    const label incompleteIndex = runTime_.timeIndex();
    const instantList times = runTime_.times();
    for (label i = times.size() - 1; i >= 0; --i)
    {
        const instant& t = times[i];
        if (t.name() == runTime_.constant() || t.value() >= incomplete.value())
        {
            continue;
        }
        runTime_.setTime(t, i);
        if (complete())
        {
            WarningInFunction
                << "Time " << incomplete.name() << " has no complete "
                << cloudName_ << " and uniform/sphState (a write cut short):"
                << " starting from time " << runTime_.timeName()
                << ", the latest complete one" << endl;
            return;
        }
    }
    runTime_.setTime(incomplete, incompleteIndex);
}


void Foam::sphSolver::restart
(
    sphParticles& fluid,
    sphParticles& boundary,
    scalar& c0
)
{
    const dictionary state(sphStateIO::readState(mesh_));

    makeSeeding(nullptr, &state);
    if (wallMotion_)
    {
        wallMotion_->readState(state);
    }

    // This rank's part of the cloud: the first exchange hands each
    // particle to the rank that owns it now
    sphStateIO::readCloud(mesh_, cloudName_, fluid);

    boundary.setSize(seeding_->boundaryPoints.size());
    const label nBoundary = state.get<label>("nBoundary");
    if (nBoundary != boundary.size())
    {
        FatalIOErrorInFunction(state)
            << "The mesh and dx give " << boundary.size() << " boundary"
            << " particles, the run being restarted had " << nBoundary
            << ": mesh or sphProperties changed since it was written"
            << exit(FatalIOError);
    }
    const scalar mass = state.get<scalar>("particleMass");
    forAll(boundary.r, i)
    {
        boundary.r[i] = seeding_->boundaryPoints[i];
        boundary.u[i] = Zero;
        boundary.uPrev[i] = Zero;
        boundary.m[i] = mass;
        boundary.id[i] = seeding_->boundaryIds[i];
        boundary.patch[i] = seeding_->boundaryPatches[i];
    }
    boundary.wallPoint = seeding_->boundaryWallPoints;
    sphStateIO::readBoundary(mesh_, boundary);

    c0 = state.get<scalar>("c0");
    // The sound speed was set at the start for the walls' speed to the
    // endTime then: said if this run's walls go faster
    if (wallMotion_ && params_.c0 <= 0)
    {
        const scalar t = state.get<scalar>("time");
        const scalar speed = wallMotion_->largestSpeed
        (
            seeding_->boundaryPoints, seeding_->boundaryPatches,
            t, max(runTime_.endTime().value(), t), c0/params_.coefSound
        );
        if (params_.coefSound*speed > c0*(1 + 1e-9))
        {
            WarningInFunction
                << "The walls move at up to " << speed << " m/s by endTime,"
                << " faster than the run was started for (c0 = " << c0
                << " m/s, coefSound " << params_.coefSound << "): the"
                << " water may be more compressed than coefSound allows."
                << " Start the run anew, or give c0 in sphProperties" << endl;
        }
    }
    step_ = state.get<label>("step");
    writeOrigin_ = state.get<scalar>("writeOrigin");
    count_.read(state);
    setUpInflow(&state, mass, c0);
    checkCloud(fluid, state);

    // The exact time (the folder name is rounded)
    runTime_.setTime(state.get<scalar>("time"), state.get<label>("timeIndex"));
    // sphFoam's Time writes when the uninterrupted run would (sphToVTK
    // reads with OpenFOAM's)
    if (sphTime* t = dynamic_cast<sphTime*>(&runTime_))
    {
        t->setWriteOrigin(writeOrigin_);
    }

    Info<< "Restart from " << cloudName_ << " at time " << runTime_.timeName()
        << ", step " << step_ << ": " << fluid.size() << " fluid particles"
        << nl << endl;
}


void Foam::sphSolver::checkCloud
(
    const sphParticles& fluid,
    const dictionary& state
) const
{
    // Every particle seeded or created and not removed, once: a
    // processor folder without its cloud, or a cloud of another time or
    // run, is refused (on every rank, so that none waits for the others)
    const label nRead = returnReduce(fluid.size(), sumOp<label>());
    const label nExpected = count_.expected();
    const fileName cloudPath
    (
        runTime_.timeName()/cloud::prefix/cloudName_
    );
    if (nRead != nExpected)
    {
        FatalIOErrorInFunction(state)
            << "The cloud " << cloudPath << " holds " << nRead
            << " fluid particles" << (Pstream::parRun() ? " (all ranks)" : "")
            << "; the run's state expects " << nExpected << " ("
            << count_.sum().c_str() << "). The"
            << " cloud does not belong to this time: a processor folder"
            << " without its cloud, or files of another run"
            << exit(FatalIOError);
    }

    // Within the mesh, give or take the wall layers (particles just
    // outside a wall are kept until they are lost)
    boundBox bounds(mesh_.bounds());
    bounds.min() -= vector::one*nLayers_*params_.dx;
    bounds.max() += vector::one*nLayers_*params_.dx;
    // With moving walls: within the bounds in the frame of a motion
    const List<septernion> frames
    (
        wallMotion_
      ? wallMotion_->inverseFrames(state.get<scalar>("time"))
      : List<septernion>(1, septernion::I)
    );
    const auto within = [&](const point& p)
    {
        for (const septernion& T : frames)
        {
            if (bounds.contains(T.transformPoint(p)))
            {
                return true;
            }
        }
        return false;
    };
    label outside = 0;
    point example(Zero);
    forAll(fluid.r, i)
    {
        if (!within(fluid.r[i]))
        {
            if (!outside++)
            {
                example = fluid.r[i];
            }
        }
    }
    const label nOutside = returnReduce(outside, sumOp<label>());
    if (nOutside)
    {
        reduce(example, maxMagSqrOp<point>());
        FatalErrorInFunction
            << "The cloud " << cloudPath << " does not match the mesh: "
            << nOutside << " fluid particles lie outside its bounds "
            << bounds << " (e.g. at " << example << "). Was the mesh"
            << " changed since the cloud was written?" << exit(FatalError);
    }
}
