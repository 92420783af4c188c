/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSolver.H"
#include "sphWallPacking.H"
#include "sphSolidSurfaces.H"
#include "sphWallPatches.H"
#include "sphStateIO.H"
#include "sphTime.H"
#include "sphInteraction.H"
#include "uniformDimensionedFields.H"
#include "volFields.H"
#include "IFstream.H"
#include "cloud.H"
#include "cpuTime.H"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace
{

//- Particles of this rank's share, summed over ranks
Foam::label nParticles(const Foam::sphParticles& s)
{
    return Foam::returnReduce(s.ownIndices().size(), Foam::sumOp<Foam::label>());
}

//- Peak resident memory of this process in bytes (0 if unknown)
double peakMemory()
{
    Foam::IFstream is("/proc/self/status");
    std::string line;
    while (is.good() && is.getLine(line))
    {
        if (line.compare(0, 6, "VmHWM:") == 0)
        {
            return 1024.0*std::stod(line.substr(6));
        }
    }
    return 0;
}

}


Foam::IOdictionary Foam::sphSolver::readProperties(const Time& runTime)
{
    IOobject io
    (
        "sphProperties",
        runTime.constant(),
        runTime,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        FatalErrorInFunction
            << "Cannot find " << io.objectPath() << nl
            << "    sphFoam needs this dictionary; only the particle spacing"
            << " is required, e.g." << nl << nl
            << "    dx 0.005;    // initial particle spacing [m]" << nl << nl
            << "    Every other entry has a default (see the log of a run)."
            << exit(FatalError);
    }
    return IOdictionary(io);
}


Foam::autoPtr<Foam::IOdictionary> Foam::sphSolver::readTransport
(
    const Time& runTime
)
{
    IOobject io
    (
        "transportProperties",
        runTime.constant(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return nullptr;
    }
    return autoPtr<IOdictionary>::New(io);
}


Foam::sphSolver::sphSolver
(
    Time& runTime,
    const fvMesh& mesh,
    const startMode mode
)
:
    runTime_(runTime),
    mesh_(mesh),
    properties_(readProperties(runTime)),
    transport_(readTransport(runTime)),
    params_(properties_, transport_.get()),
    g_(Zero),
    nLayers_(params_.nBoundaryLayers(mesh.nSolutionD())),
    search_(mesh, sphSeeding::pointLocation(mesh)),
    formats_(runTime, params_.settings),
    cloudName_("sphCloud"),
    step_(0),
    writeOrigin_(runTime.startTime().value()),
    nFluidInitial_(0),
    nLost_(0),
    stepsThisRun_(0),
    loopSeconds_(0),
    loopCpuSeconds_(0)
{
    uniformDimensionedVectorField gField
    (
        IOobject
        (
            "g",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    g_ = gField.value();

    // The empty direction of a 2D case carries no gravity
    const Vector<label>& solD = mesh.solutionD();
    for (direction d = 0; d < 3; ++d)
    {
        if (solD[d] == -1)
        {
            g_[d] = 0;
        }
    }

    // The models read their entries before anything is seeded, so that a
    // misspelt entry stops the run at once
    autoPtr<sphKernel> kernel
    (
        sphKernel::New
        (
            params_.settings,
            mesh.nSolutionD(),
            params_.h(mesh.nSolutionD())
        )
    );
    {
        const wordList surfaces(sphSolidSurfaces::names(params_.dict()));
        if (surfaces.empty())
        {
            params_.settings.logEntry(sphSolidSurfaces::keyword, "(none)");
        }
        else
        {
            params_.settings.logEntry(sphSolidSurfaces::keyword, surfaces);
        }
    }
    params_.settings.checkUnknownEntries();

    sphParticles fluid;
    sphParticles boundary;
    scalar c0 = 0;

    if (mode == startMode::restartOrSeed)
    {
        passOverIncompleteTime();
    }
    const bool restarting =
        mode == startMode::restartOrSeed
     && sphStateIO::cloudExists(mesh, cloudName_);
    if (restarting)
    {
        restart(fluid, boundary, c0);
    }
    else
    {
        seed(fluid, boundary, c0, kernel());
    }

    const label nDims = seeding_->nDims;
    const sphSettings& settings = params_.settings;
    settings.addDerived("nDims", Foam::name(nDims));
    settings.addDerived("h", Foam::name(params_.h(nDims)));
    settings.addDerived("c0", Foam::name(c0));
    settings.addDerived("boundaryLayers", Foam::name(nLayers_));
    settings.addDerived
    (
        "particleMass",
        Foam::name(boundary.m.empty() ? 0 : boundary.m[0])
        + (nDims == 2 ? " kg/m" : " kg")
    );

    // The grid from the lattice's corner, over the walls' sweep if they
    // move
    const point anchor(seeding_->latticeBox().min());
    boundBox gridBox(seeding_->latticeBox());
    setUpWallMotion(boundary, gridBox);

    if (Pstream::parRun())
    {
        decomposition_.reset
        (
            new sphDecomposition
            (
                seeding_(),
                gridBox,
                kernel->support(),
                params_.models.boundary->haloLayers
                (
                    boundary, kernel->support()
                ),
                &anchor
            )
        );
    }
    seeding_->latticeRank.clear();
    seeding_->water.clear();

    system_.reset
    (
        new sphSystem
        (
            params_,
            nDims,
            g_,
            c0,
            gridBox,
            std::move(fluid),
            std::move(boundary),
            std::move(kernel),
            decomposition_.get(),
            wallMotion_.get(),
            runTime_.value(),
            &anchor
        )
    );

    registration_.reset(new sphSystemObject(mesh_, system_()));

    settings.report(Info);

    Info<< "Particles: " << nParticles(system_->fluid) << " fluid, "
        << nParticles(system_->boundary) << " boundary";
    if (Pstream::parRun())
    {
        Info<< " on " << Pstream::nProcs() << " ranks (halos "
            << decomposition_->haloLayers() << " cells deep)";
    }
    Info<< nl << endl;

    if (!restarting)
    {
        sphSystem& s = system_();
        s.prepare();
        sphStateIO::writeBoundaryVTK
        (
            mesh_, "sphBoundary", sphDecomposition::owned(s.boundary)
        );
        write();
    }
}


void Foam::sphSolver::setUpWallMotion
(
    const sphParticles& boundary,
    boundBox& gridBox
)
{
    if (!wallMotion_)
    {
        return;
    }
    wallMotion_->report(Info);

    // The grid holds the walls wherever the motion takes them from the
    // case's first time to endTime (sampled; a particle beyond it still
    // finds its neighbours, only more slowly). Its cells are anchored at
    // the lattice's corner, so a run restarted with a later endTime sums
    // as the uninterrupted run
    const scalar t0 = min(firstTimeOfCase(), runTime_.value());
    const scalar t1 = max(runTime_.endTime().value(), t0);
    gridBox = wallMotion_->sweep(gridBox, t0, t1);

    // A motion that displaces the walls at the first time of the case
    // would start them inside the water seeded around them at rest
    if (runTime_.value() <= firstTimeOfCase() + SMALL)
    {
        const scalar maxMove = wallMotion_->largestMove(boundary.r, t0);
        if (maxMove > 0.1*params_.dx)
        {
            FatalErrorInFunction
                << "The motion of constant/dynamicMeshDict moves the walls"
                << " by up to " << maxMove << " m at the start time " << t0
                << ": sphFoam seeds the water around the walls at rest, so"
                << " the motion must start from the mesh as it is"
                << " (displacement below dx/10 = " << 0.1*params_.dx << ")"
                << exit(FatalError);
        }
    }
}


bool Foam::sphSolver::outsideDomain
(
    const point& p,
    const UList<septernion>& frames
) const
{
    const sphDomainMask& mask = seeding_->mask;
    if (frames.empty())
    {
        return mask.outside(p);
    }
    for (const septernion& T : frames)
    {
        if (!mask.outside(T.transformPoint(p)))
        {
            return false;
        }
    }
    return true;
}


Foam::scalar Foam::sphSolver::firstTimeOfCase() const
{
    scalar first = VGREAT;
    for (const instant& t : runTime_.times())
    {
        if (t.name() != runTime_.constant())
        {
            first = min(first, t.value());
        }
    }
    return first;
}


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


void Foam::sphSolver::warnCoarseWaterCells(const volScalarField& alpha) const
{
    // The water is seeded where its cells hold alpha > 0.5: cells larger
    // than the kernel support draw its shape coarser than the particles
    // resolve (and sphToMesh samples at that size); it runs, so a warning
    const scalar support = 2*params_.h(mesh_.nSolutionD());
    const Vector<label>& solD = mesh_.solutionD();
    label nCoarse = 0;
    scalar largest = 0;
    forAll(alpha, celli)
    {
        if (alpha[celli] <= 0.5)
        {
            continue;
        }
        const boundBox bb(mesh_.points(), mesh_.cellPoints()[celli], false);
        scalar size = 0;
        for (direction d = 0; d < 3; ++d)
        {
            if (solD[d] != -1)
            {
                size = max(size, bb.span()[d]);
            }
        }
        if (size > support)
        {
            ++nCoarse;
            largest = max(largest, size);
        }
    }
    reduce(nCoarse, sumOp<label>());
    reduce(largest, maxOp<scalar>());
    if (nCoarse)
    {
        WarningInFunction
            << nCoarse << " cells holding water (" << alpha.name()
            << " > 0.5 in " << alpha.objectPath() << ") are larger than the"
            << " kernel support 2h = " << support << " m (up to " << largest
            << " m): the water's initial shape follows those cells, coarser"
            << " than dx = " << params_.dx << " resolves, and sphToMesh"
            << " samples at their size. Refine the mesh in the water"
            << " (system/blockMeshDict) for the shape to follow dx." << endl;
    }
}


void Foam::sphSolver::seed
(
    sphParticles& fluid,
    sphParticles& boundary,
    scalar& c0,
    const sphKernel& kernel
)
{
    // Seeding only from the first time of the case: anything else is a
    // restart, which needs a cloud
    const scalar firstTime = firstTimeOfCase();
    if (runTime_.value() > firstTime + SMALL)
    {
        FatalErrorInFunction
            << "No " << cloudName_ << " in time " << runTime_.timeName()
            << " of " << runTime_.path() << " to restart from." << nl
            << "    sphFoam seeds particles only at the first time ("
            << firstTime << "); set startFrom startTime (or firstTime) in "
            << runTime_.controlDict().name() << " or start from a time that"
            << " sphFoam wrote" << exit(FatalError);
    }

    IOobject alphaIO
    (
        params_.alphaField,
        runTime_.timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!alphaIO.typeHeaderOk<volScalarField>(true))
    {
        FatalErrorInFunction
            << "Cannot find " << alphaIO.objectPath() << nl
            << "    sphFoam seeds the water where " << params_.alphaField
            << " > 0.5. Create it as for interFoam: copy the .orig file if"
            << " there is one, then run setFields (system/setFieldsDict)."
            << exit(FatalError);
    }
    const volScalarField alpha(alphaIO, mesh_);
    if (gMax(alpha.primitiveField()) <= 0.5)
    {
        FatalErrorInFunction
            << "No water in " << alphaIO.objectPath() << ": "
            << params_.alphaField << " is nowhere above 0.5 (max "
            << gMax(alpha.primitiveField()) << ")." << nl
            << "    Run setFields (system/setFieldsDict) to put the water in"
            << exit(FatalError);
    }

    warnCoarseWaterCells(alpha);

    makeSeeding(&alpha);
    sphWallPacking::pack(seeding_(), kernel, params_.dx);
    const sphSeeding& S = seeding_();
    const scalar dx = params_.dx;
    const label nDims = S.nDims;
    const scalar rho0 = params_.rho0;
    const scalar mass = rho0*std::pow(dx, nDims);

    // Height of the water along gravity
    const scalar magG = mag(g_);
    const vector up = magG > 0 ? -g_/magG : vector(Zero);
    scalar top = -GREAT, bottom = GREAT;
    for (const point& p : S.fluidPoints)
    {
        top = max(top, up & p);
        bottom = min(bottom, up & p);
    }
    reduce(top, maxOp<scalar>());
    reduce(bottom, minOp<scalar>());
    top += 0.5*dx;
    bottom -= 0.5*dx;
    const scalar H = top - bottom;

    c0 = params_.c0;
    if (c0 <= 0)
    {
        // The water is as fast as the walls that move it, if they are
        // faster than the dam break would make it
        const scalar damBreak = 2*std::sqrt(magG*H);
        scalar wallSpeed = 0;
        if (wallMotion_)
        {
            const scalar t0 = runTime_.value();
            wallSpeed = wallMotion_->largestSpeed
            (
                S.boundaryPoints, S.boundaryPatches,
                t0, max(runTime_.endTime().value(), t0), damBreak
            );
        }
        if (magG <= 0 && wallSpeed <= 0)
        {
            FatalIOErrorInFunction(params_.dict())
                << "Without gravity the sound speed cannot be derived from"
                << " the dam-break speed 2 sqrt(g H), nor without moving"
                << " walls from their speed: give c0 [m/s]"
                << exit(FatalIOError);
        }
        if (wallSpeed > damBreak)
        {
            Info<< "The walls move at up to " << wallSpeed << " m/s,"
                << " faster than 2 sqrt(g H) = " << damBreak << " m/s:"
                << " c0 is coefSound times their speed" << endl;
        }
        c0 = params_.coefSound*max(damBreak, wallSpeed);
    }
    const taitEquationOfState eos(rho0, c0, params_.gamma);

    // Hydrostatic initial density; boundary never below rho0
    auto hydrostatic = [&](const point& p)
    {
        return eos.rho(rho0*magG*max(top - (up & p), scalar(0)));
    };

    fluid.setSize(S.fluidPoints.size());
    forAll(S.fluidPoints, i)
    {
        fluid.r[i] = S.fluidPoints[i];
        fluid.u[i] = Zero;
        fluid.uPrev[i] = Zero;
        fluid.rho[i] = hydrostatic(fluid.r[i]);
        fluid.rhoPrev[i] = fluid.rho[i];
        fluid.m[i] = mass;
        fluid.id[i] = S.fluidIds[i];
    }
    setInitialVelocity(fluid);

    // Boundary particles under water start hydrostatic; dry ones (no fluid
    // particle within the kernel support) at rho0, so that a wall or a dry
    // bed the water runs onto does not push with a pressure of its own
    const scalar support = 2*params_.h(nDims);
    boundary.setSize(S.boundaryPoints.size());
    forAll(S.boundaryPoints, i)
    {
        const point& rb = S.boundaryPoints[i];
        const bool wet = S.nearWater(rb, support);
        boundary.r[i] = rb;
        boundary.u[i] = Zero;
        boundary.uPrev[i] = Zero;
        boundary.rho[i] = wet ? max(hydrostatic(rb), rho0) : rho0;
        boundary.rhoPrev[i] = boundary.rho[i];
        boundary.m[i] = mass;
        boundary.id[i] = S.boundaryIds[i];
        boundary.patch[i] = S.boundaryPatches[i];
    }
    boundary.wallPoint = S.boundaryWallPoints;

    nFluidInitial_ = returnReduce(fluid.size(), sumOp<label>());

    const scalar latticeMass = returnReduce(sum(fluid.m), sumOp<scalar>());
    const scalar waterMass = rho0*S.waterVolume;
    Info<< "Seeding from " << params_.alphaField << " (time "
        << runTime_.timeName() << "):" << nl
        << "    water volume " << S.waterVolume
        << (nDims == 2 ? " m^2 (per unit depth)" : " m^3")
        << ", height " << H << " m" << nl
        << "    fluid particles " << nFluidInitial_ << ", mass " << latticeMass
        << ", rho0 x water volume " << waterMass << ", mass error "
        << 100*(latticeMass - waterMass)/waterMass << " %" << nl
        << "    boundary particles " << boundary.size() << " in " << nLayers_
        << " layers" << nl << endl;
}


void Foam::sphSolver::setInitialVelocity(sphParticles& fluid) const
{
    // The water starts with the velocity of its cell in U of the start
    // time, as interFoam's does (its internalField only: the boundary
    // conditions need not be of libraries sphFoam loads)
    const fileName path(runTime_.timePath()/"U");
    if (!isFile(path))
    {
        return;
    }
    IFstream is(path);
    const dictionary dict(is);
    const vectorField U("internalField", dict, mesh_.nCells());
    if (returnReduce(max(mag(U)), maxOp<scalar>()) == 0)
    {
        return;
    }
    label moving = 0;
    label seed = -1;
    forAll(fluid.r, i)
    {
        const label celli = search_.findCell(fluid.r[i], seed);
        if (celli >= 0)
        {
            fluid.u[i] = U[celli];
            fluid.uPrev[i] = U[celli];
            seed = celli;
            moving += (mag(U[celli]) > 0);
        }
    }
    Info<< "Initial velocity from " << runTime_.timeName()/"U" << ": "
        << returnReduce(moving, sumOp<label>()) << " fluid particles moving"
        << nl << endl;
}


void Foam::sphSolver::makeSeeding
(
    const volScalarField* alpha,
    const dictionary* state
)
{
    label emptyDir = -1;
    for (direction d = 0; d < 3; ++d)
    {
        if (mesh_.solutionD()[d] == -1) emptyDir = d;
    }
    wallMotion_ = sphWallMotion::New
    (
        mesh_, sphWallPatches::select(mesh_), emptyDir
    );
    const scalar t0 = min(firstTimeOfCase(), runTime_.value());
    const scalar t1 = max(runTime_.endTime().value(), t0);
    if (wallMotion_)
    {
        wallMotion_->setFirstTime(t0);
    }

    // How far the displaced walls go back: over the run as this start
    // sees it, or as seeded at the start of a run being restarted (the
    // same particles); said if a restart's longer run needs more
    drawnBack_.clear();
    if (wallMotion_)
    {
        const Map<scalar> needed(wallMotion_->drawnBack(t0, t1));
        const dictionary* seeded =
            state ? state->findDict("wallsDrawnBack") : nullptr;
        const polyBoundaryMesh& patches = mesh_.boundaryMesh();
        forAllConstIters(needed, iter)
        {
            const word& name = patches[iter.key()].name();
            scalar back = iter.val();
            if (seeded)
            {
                back = seeded->get<scalar>(name);
                if (iter.val() > back + 1e-9)
                {
                    WarningInFunction
                        << "Wall patch " << name << " goes back up to "
                        << iter.val() << " m by endTime, farther than the "
                        << back << " m the still walls were seeded to reach"
                        << " under it (the endTime the run started with):"
                        << " water may run out behind it. Start the run"
                        << " anew to seed for the longer run" << endl;
                }
            }
            drawnBack_.insert(iter.key(), back);
        }
    }
    seeding_.reset
    (
        new sphSeeding
        (
            mesh_, search_, params_.dict(), params_.dx, nLayers_, alpha,
            drawnBack_
        )
    );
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
    nFluidInitial_ = state.get<label>("nFluidInitial");
    nLost_ = state.get<label>("nLost");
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
    // Every particle seeded and not lost, once: a processor folder
    // without its cloud, or a cloud of another time or run, is refused
    // (on every rank, so that none waits for the others)
    const label nRead = returnReduce(fluid.size(), sumOp<label>());
    const label nExpected = nFluidInitial_ - nLost_;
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
            << nFluidInitial_ << " seeded, " << nLost_ << " lost). The"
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


Foam::scalar Foam::sphSolver::chooseDeltaT(scalar& target) const
{
    const sphSystem& s = system_();
    scalar dt = returnReduce(s.cflDeltaT(rates_), minOp<scalar>());
    if (step_ == 0)
    {
        dt = min(dt, runTime_.deltaTValue());
    }
    dt = min
    (
        dt,
        runTime_.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT)
    );

    // Land exactly on the next write time and on endTime
    const scalar t = runTime_.value();
    target = runTime_.endTime().value();
    // Both of OpenFOAM's spellings: adjustableRunTime and adjustable
    if
    (
        Time::writeControlNames.get("writeControl", runTime_.controlDict())
     == Time::writeControls::wcAdjustableRunTime
    )
    {
        const scalar dtw =
            runTime_.controlDict().get<scalar>("writeInterval");
        label k = label(std::floor((t - writeOrigin_)/dtw + 1e-6));
        scalar next = writeOrigin_ + (k + 1)*dtw;
        if (next <= t)
        {
            next = writeOrigin_ + (k + 2)*dtw;
        }
        target = min(target, next);
    }

    const scalar remaining = target - t;
    if (dt >= remaining)
    {
        return remaining;
    }
    if (dt > 0.5*remaining)
    {
        // Two even steps instead of a long and a tiny one
        return 0.5*remaining;
    }
    return dt;
}


void Foam::sphSolver::removeLostParticles()
{
    sphSystem& s = system_();
    const List<septernion> frames
    (
        wallMotion_
      ? wallMotion_->inverseFrames(runTime_.value())
      : List<septernion>()
    );

    // The test in parallel, the list in particle order
    const label n = s.fluid.size();
    List<char> outside(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        // A halo particle is its owner's to count; the exchange drops it
        outside[i] = !s.fluid.halo[i] && outsideDomain(s.fluid.r[i], frames);
    }
    DynamicList<label> lost;
    forAll(outside, i)
    {
        if (outside[i])
        {
            lost.append(i);
        }
    }
    const label nLostNow = returnReduce(lost.size(), sumOp<label>());
    if (nLostNow == 0)
    {
        return;
    }

    nLost_ += nLostNow;
    Info<< "Lost " << nLostNow << " fluid particle(s) that left the mesh"
        << " at time " << runTime_.timeName() << " (" << nLost_
        << " in all)" << endl;
    if (lost.size())
    {
        // From every rank that lost one (the master's log shows its own)
        Pout
            << "    e.g. particle " << s.fluid.id[lost[0]] << " at "
            << s.fluid.r[lost[0]] << endl;
    }
    s.removeFluid(lost);

    if (nLost_ > params_.maxLostFraction*nFluidInitial_)
    {
        FatalErrorInFunction
            << "At time " << runTime_.timeName() << " " << nLost_ << " of "
            << nFluidInitial_ << " fluid particles have left the mesh, more"
            << " than maxLostFraction " << params_.maxLostFraction
            << " (constant/sphProperties)." << nl
            << "    Check that the walls are of type wall, or reduce CFL."
            << " Times written so far are complete." << exit(FatalError);
    }
}


void Foam::sphSolver::checkStep(const label bad) const
{
    if (!returnReduce(bad >= 0, orOp<bool>()))
    {
        return;
    }
    const sphSystem& s = system_();
    if (bad >= 0)
    {
        // The rank that has it says which (in parallel in its own log)
        Pout
            << "Fluid particle " << s.fluid.id[bad] << " at "
            << s.fluid.r[bad] << " has velocity " << s.fluid.u[bad]
            << " and density " << s.fluid.rho[bad] << endl;
    }
    FatalErrorInFunction
        << "The run became unstable at time " << runTime_.timeName()
        << " (step " << step_ << "): a fluid particle's state is not"
        << " finite or its density left the allowed band "
        << params_.minDensityRatio*params_.rho0 << " to "
        << params_.maxDensityRatio*params_.rho0 << " (the particle is"
        << " named above)." << nl
        << "    This state is not written; times written so far are"
        << " complete. Reduce CFL or check the case."
        << exit(FatalError);
}


void Foam::sphSolver::write()
{
    const sphSystem& s = system_();

    // A mesh that moves as a whole: the cloud's cells are the tank's at
    // rest
    const List<septernion> toMesh
    (
        wallMotion_ && wallMotion_->wholeMesh()
      ? wallMotion_->inverseFrames(runTime_.value())
      : List<septernion>()
    );
    const clockTime timer;

    // This rank's particles (a parallel run holds halos too), each written
    // by the rank whose part of the mesh holds it
    sphParticles ownedFluid;
    const sphParticles* fluid = &s.fluid;
    if (Pstream::parRun())
    {
        ownedFluid = sphDecomposition::owned(s.fluid);
        sphDecomposition::handToMeshParts
        (
            ownedFluid, search_, toMesh.size() ? &toMesh[0] : nullptr, s.eos
        );
        fluid = &ownedFluid;
    }
    const label nMoved = returnReduce
    (
        sphStateIO::writeCloud
        (
            mesh_, search_, cloudName_, *fluid,
            toMesh.size() ? &toMesh[0] : nullptr
        ),
        sumOp<label>()
    );
    sphStateIO::writeBoundary(mesh_, s.boundary);

    dictionary state;
    state.add("time", runTime_.value());
    state.add("timeIndex", runTime_.timeIndex());
    state.add("step", step_);
    state.add("writeOrigin", writeOrigin_);
    state.add("c0", s.eos.c0());
    state.add("particleMass", s.boundary.m.empty() ? 0 : s.boundary.m[0]);
    state.add("nFluidInitial", nFluidInitial_);
    state.add("nLost", nLost_);
    state.add("nBoundary", nParticles(s.boundary));
    if (wallMotion_)
    {
        wallMotion_->writeState(state);
    }
    if (drawnBack_.size())
    {
        dictionary back;
        forAllConstIters(drawnBack_, iter)
        {
            back.add(mesh_.boundaryMesh()[iter.key()].name(), iter.val());
        }
        state.add("wallsDrawnBack", back);
    }

    sphStateIO::writeState(mesh_, state);
    const double foamSeconds = timer.elapsedTime();
    const string others = writeFormats(formats_, *fluid);

    Info<< "Writing " << cloudName_ << " at time " << runTime_.timeName()
        << ": " << nParticles(*fluid) << " particles (foam " << foamSeconds
        << " s" << others.c_str() << ")";
    if (nMoved)
    {
        Info<< " (" << nMoved << " just outside the walls placed in the"
            << " nearest cell for the cloud's positions)";
    }
    Info<< endl;
}


void Foam::sphSolver::log(const clockTime& clock) const
{
    const scalar t = runTime_.value();
    const scalar t0 = runTime_.startTime().value();
    const scalar tEnd = runTime_.endTime().value();
    const double elapsed = clock.elapsedTime();
    const double left =
        t > t0 ? elapsed*(tEnd - t)/(t - t0) : 0;

    Info<< "Time = " << runTime_.timeName() << nl
        << "deltaT = " << runTime_.deltaTValue()
        << "  step = " << step_
        << "  particles = " << nParticles(system_->fluid)
        << " (lost " << nLost_ << ")" << nl
        << "ExecutionTime = " << runTime_.elapsedCpuTime() << " s"
        << "  ClockTime = " << runTime_.elapsedClockTime() << " s"
        << "  EstimatedTimeLeft = " << label(left + 0.5) << " s"
        << nl << endl;
}


void Foam::sphSolver::run(const label maxSteps)
{
    sphSystem& s = system_();
    const clockTime clock;

    Info<< "Starting time loop" << nl << endl;

    const clockTime loopClock;
    const cpuTime loopCpu;

    while (runTime_.run() && (maxSteps < 0 || stepsThisRun_ < maxSteps))
    {
        if (params_.models.filter.due(step_))
        {
            s.filterDensity();
        }
        if (wallMotion_ && wallMotion_->absorbs())
        {
            // The absorbing walls' speed over this step, from the water
            // in front of them now
            wallMotion_->absorb(s.fluid, s.g, params_.dx, s.wallTime);
            s.placeWalls(s.wallTime);
        }
        s.computeRates(rates_);

        scalar target = 0;
        const scalar dt = chooseDeltaT(target);
        if (!(dt > 0) || !std::isfinite(dt))
        {
            FatalErrorInFunction
                << "Time step " << dt << " at time " << runTime_.timeName()
                << ": the run is unstable (rates not finite)."
                << " Times written so far are complete." << exit(FatalError);
        }

        const bool lands = (dt == target - runTime_.value());
        runTime_.setDeltaT(dt, false);
        ++runTime_;
        if (lands)
        {
            runTime_.setTime(target, runTime_.timeIndex());
        }

        const label bad = s.step(rates_, dt, step_);
        s.placeWalls(runTime_.value());
        ++step_;
        ++stepsThisRun_;
        checkStep(bad);

        removeLostParticles();

        // Sorted and with its pressures: the state function objects and
        // writes see, and the next step starts from
        s.prepare();

        if (runTime_.writeTime())
        {
            write();
        }
        runTime_.write();

        if (step_ % params_.logInterval == 0 || runTime_.writeTime())
        {
            log(clock);
        }
    }

    loopSeconds_ += loopClock.elapsedTime();
    loopCpuSeconds_ += loopCpu.elapsedCpuTime();
}


void Foam::sphSolver::reportPerformance() const
{
    const sphSystem& s = system_();

    scalarField sumW, nNeighbours;
    vectorField sumGradW;
    tensorField sumMoment;
    sphInteraction::kernelSums(s, sumW, sumGradW, sumMoment, nNeighbours);

    // Over all ranks: particles without the halos, the longest loop,
    // the CPU time of all ranks, memory per particle of all ranks
    const label nF = nParticles(s.fluid);
    const label nB = nParticles(s.boundary);
    const label nHalo =
        returnReduce(s.fluid.size() + s.boundary.size(), sumOp<label>())
      - nF - nB;
    const double particleSteps = double(nF)*stepsThisRun_;
    const double allParticleSteps = double(nF + nB)*stepsThisRun_;
    const double loopSeconds = returnReduce(loopSeconds_, maxOp<double>());
    const double loopCpuSeconds =
        returnReduce(loopCpuSeconds_, sumOp<double>());

    // Memory held per particle: particle arrays (halos too), rates with
    // their workspace, cell lists, mask
    const double bytes = returnReduce
    (
        double(s.fluid.size() + s.boundary.size())
       *sphParticles::bytesPerParticle()
      + rates_.byteSize()
      + s.fluidCells.byteSize() + s.boundaryCells.byteSize()
      + seeding_->mask.size(),
        sumOp<double>()
    );
    const double peak = returnReduce(peakMemory(), sumOp<double>());

    int nThreads = 1;
    #ifdef _OPENMP
    nThreads = omp_get_max_threads();
    #endif

    Info<< "Performance (fluid particle-steps unless said):" << nl
        << "    ranks                   " << Pstream::nProcs() << nl
        << "    threads                 " << nThreads
        << (Pstream::parRun() ? " per rank" : "") << nl
        << "    pair loop               "
        << sphInteraction::pairLoopBuild().c_str() << nl
        << "    fluid particles         " << nF << nl
        << "    boundary particles      " << nB << nl;
    if (Pstream::parRun())
    {
        const sphDecomposition& d = decomposition_();
        // The busiest rank waits least in the exchanges: its time is
        // their cost; the others' includes waiting for it
        const double least =
            returnReduce(d.exchangeSeconds(), minOp<double>());
        const double most =
            returnReduce(d.exchangeSeconds(), maxOp<double>());
        const double bytes =
            returnReduce(d.bytesSent(), sumOp<double>())/Pstream::nProcs();
        const double share = loopSeconds > 0 ? 100/loopSeconds : 0;
        Info<< "    halo particles          " << nHalo << nl
            << "    exchange wall time      " << least << " s ("
            << share*least << " % of the loop) on the busiest rank, "
            << most << " s (" << share*most << " %, waiting too) at most"
            << nl
            << "    bytes sent per rank per step "
            << (stepsThisRun_ ? bytes/stepsThisRun_ : 0) << nl;
    }
    if (wallMotion_)
    {
        const double seconds =
            returnReduce(wallMotion_->seconds(), maxOp<double>());
        Info<< "    moving walls wall time  " << seconds << " s ("
            << (loopSeconds > 0 ? 100*seconds/loopSeconds : 0)
            << " % of the loop; placing them, the absorbers, their sort)"
            << nl;
    }
    Info<< "    neighbours per fluid    "
        << (s.fluid.size() ? sum(nNeighbours)/s.fluid.size() : 0)
        << (Pstream::parRun() ? " (master)" : "") << nl
        << "    steps                   " << stepsThisRun_ << nl
        << "    loop wall time          " << loopSeconds << " s" << nl
        << "    loop CPU time           " << loopCpuSeconds << " s" << nl
        << "    particle-steps/s (wall) "
        << (loopSeconds > 0 ? particleSteps/loopSeconds : 0) << nl
        << "    particle-steps/CPU-s    "
        << (loopCpuSeconds > 0 ? particleSteps/loopCpuSeconds : 0) << nl
        << "    all particle-steps/CPU-s "
        << (loopCpuSeconds > 0 ? allParticleSteps/loopCpuSeconds : 0)
        << "  (fluid + boundary, as DualSPHysics counts)" << nl
        << "    bytes per particle      " << bytes/max(nF + nB, 1) << nl
        << "    peak memory per particle "
        << peak/max(nF + nB, 1) << " bytes" << nl << endl;
}


void Foam::sphSolver::reload()
{
    sphSystem& s = system_();
    sphStateIO::readCloud(mesh_, cloudName_, s.fluid);
    sphStateIO::readBoundary(mesh_, s.boundary);
    s.prepare();
}


void Foam::sphSolver::writeParticles(sphOutputFormats& formats) const
{
    const sphParticles& fluid = system_->fluid;
    writeFormats
    (
        formats,
        Pstream::parRun() ? sphDecomposition::owned(fluid) : fluid
    );
}


Foam::string Foam::sphSolver::writeFormats
(
    sphOutputFormats& formats,
    const sphParticles& fluid
) const
{
    const sphSystem& s = system_();
    if (!Pstream::parRun())
    {
        return
            formats.writeVtk(fluid, s.boundary)
          + formats.writeHdf5(fluid, s.boundary);
    }

    // Each rank its own particles (the halos are others')
    const sphParticles boundary(sphDecomposition::owned(s.boundary));
    return formats.writeVtk(fluid, boundary) + formats.writeHdf5(fluid, boundary);
}
