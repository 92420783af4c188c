/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSolver.H"
#include "sphSolidSurfaces.H"
#include "sphStateIO.H"
#include "uniformDimensionedFields.H"
#include "cpuTime.H"
#include "fromEveryRank.H"
#include "sphFloatingBodies.H"

Foam::label Foam::sphSolver::nParticles(const sphParticles& particles)
{
    return returnReduce(particles.ownIndices().size(), sumOp<label>());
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


Foam::vector Foam::sphSolver::caseGravity
(
    const Time& runTime,
    const fvMesh& mesh
)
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
    vector g = gField.value();

    // The empty direction of a 2D case carries no gravity
    const Vector<label>& solD = mesh.solutionD();
    for (direction d = 0; d < 3; ++d)
    {
        if (solD[d] == -1)
        {
            g[d] = 0;
        }
    }
    return g;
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
    g_(caseGravity(runTime, mesh)),
    nLayers_(params_.nBoundaryLayers(mesh.nSolutionD())),
    search_(mesh, sphSeeding::pointLocation(mesh)),
    formats_(runTime, params_.settings),
    cloudName_("sphCloud"),
    step_(0),
    writeOrigin_(runTime.startTime().value()),
    stepsThisRun_(0),
    loopSeconds_(0),
    loopCpuSeconds_(0),
    inOutSeconds_(0)
{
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

    logDerivedSettings(boundary, c0);

    makeSystem(std::move(fluid), std::move(boundary), c0, std::move(kernel));

    if (!restarting)
    {
        sphSystem& s = system_();
        sphStep::prepare(s);
        sphStateIO::writeBoundaryVTK
        (
            mesh_, "sphBoundary", sphDecomposition::owned(s.boundary)
        );
        write();
    }
}


void Foam::sphSolver::logDerivedSettings
(
    const sphParticles& boundary,
    const scalar c0
) const
{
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
}


void Foam::sphSolver::makeSystem
(
    sphParticles&& fluid,
    sphParticles&& boundary,
    const scalar c0,
    autoPtr<sphKernel>&& kernel
)
{
    // The grid from the lattice's corner, over the walls' sweep if they
    // move
    const label nDims = seeding_->nDims;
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
    if (inflow_)
    {
        // The inlets' velocities and wetted buffers at the start
        inflow_->update(system_->fluid, runTime_.value());
        system_->inflow = inflow_.get();
    }
    sphStep::start(system_());

    registration_.reset(new sphSystemObject(mesh_, system_(), count_));

    params_.settings.report(Info);

    Info<< "Particles: " << nParticles(system_->fluid) << " fluid, "
        << nParticles(system_->boundary) << " boundary";
    if (Pstream::parRun())
    {
        Info<< " on " << Pstream::nProcs() << " ranks (halos "
            << decomposition_->haloLayers() << " cells deep)";
    }
    Info<< nl << endl;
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


namespace
{

//- The masses of particles which of P, summed in the order of their ids
Foam::scalar massById(const Foam::sphParticles& P, const Foam::labelUList& which)
{
    return Foam::sumInIdOrder
    (
        Foam::labelList(Foam::UIndirectList<Foam::label>(P.id, which)),
        Foam::scalarField(Foam::UIndirectList<Foam::scalar>(P.m, which))
    );
}

} // End anonymous namespace


void Foam::sphSolver::admitInflow()
{
    if (!inflow_)
    {
        return;
    }
    scalar mass = 0;
    const label n = inflow_->admit(system_->fluid, mass);
    count_.created += n;
    count_.massCreated += mass;
}


void Foam::sphSolver::setUpInflow
(
    const dictionary* state,
    const scalar mass,
    const scalar c0
)
{
    const List<sphInlet>& inlets = seeding_->inlets;
    if (inlets.empty())
    {
        return;
    }
    inflow_.reset
    (
        new sphInflow
        (
            inlets, mesh_, g_, params_.dx, mass,
            mass/params_.rho0*seeding_->depth,
            taitEquationOfState(params_.rho0, c0, params_.gamma)
        )
    );
    for (const sphInlet& inlet : inlets)
    {
        Info<< "Inlet " << inlet.name << " (" << inlet.condition
            << "): buffer " << inlet.depth << " m deep"
            << (
                   sphInflow::wholePatch(inlet)
                 ? " behind the whole patch, wetted below the water at it"
                 : " behind the faces wetted at the start"
               ) << endl;
    }
    if (state)
    {
        inflow_->nextId = state->get<label>("nextId");
        return;
    }
    // After every id the seeding gave
    label largest = max(max(seeding_->fluidIds), max(seeding_->boundaryIds));
    if (seeding_->bufferIds.size())
    {
        largest = max(largest, max(seeding_->bufferIds));
    }
    inflow_->nextId = returnReduce(largest, maxOp<label>()) + 1;
}


void Foam::sphSolver::removeLeavingParticles()
{
    sphSystem& s = system_();
    const List<septernion> frames
    (
        wallMotion_
      ? wallMotion_->inverseFrames(runTime_.value())
      : List<septernion>()
    );

    // The test in parallel, the lists in particle order
    const label n = s.fluid.size();
    List<char> where(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        // A halo particle is its owner's to count; the exchange drops it
        // (a particle of an inlet's buffer is behind the patch by design)
        where[i] =
            s.fluid.halo[i] || s.fluid.patch[i] >= 0
          ? sphDomainMask::INSIDE
          : domainState(s.fluid.r[i], frames);
    }
    DynamicList<label> leaving;
    DynamicList<label> lost;
    DynamicList<label> out;
    forAll(where, i)
    {
        if (where[i] == sphDomainMask::OUTSIDE)
        {
            lost.append(i);
            leaving.append(i);
        }
        else if (where[i] == sphDomainMask::PAST_OPEN)
        {
            out.append(i);
            leaving.append(i);
        }
    }
    const label nLostNow = returnReduce(lost.size(), sumOp<label>());
    const label nOutNow = returnReduce(out.size(), sumOp<label>());
    if (nLostNow == 0 && nOutNow == 0)
    {
        return;
    }

    if (nOutNow && count_.out == 0)
    {
        // Once; the log's lines count them from here
        Info<< "Fluid particles go out through open patches from time "
            << runTime_.timeName() << " (counted as out, as the water"
            << " interFoam lets out)" << endl;
    }
    count_.lost += nLostNow;
    count_.out += nOutNow;
    count_.massLost += massById(s.fluid, lost);
    count_.massOut += massById(s.fluid, out);
    if (nLostNow)
    {
        Info<< "Lost " << nLostNow << " fluid particle(s) that left the mesh"
            << " through a wall at time " << runTime_.timeName() << " ("
            << count_.lost << " in all)" << endl;
        if (lost.size())
        {
            // From every rank that lost one (the master's log shows its own)
            Pout
                << "    e.g. particle " << s.fluid.id[lost[0]] << " at "
                << s.fluid.r[lost[0]] << endl;
        }
    }
    s.removeFluid(leaving);

    // Past a limit of the case: stop (both counts of every particle there
    // has been)
    const label total = count_.seeded + count_.created;
    const auto stopPast = [&]
    (
        const label n, const scalar limit, const char* how,
        const char* entry, const char* hint
    )
    {
        if (n > limit*total)
        {
            FatalErrorInFunction
                << "At time " << runTime_.timeName() << " " << n << " of "
                << total << " fluid particles have " << how << ", more than "
                << entry << ' ' << limit << " (constant/sphProperties)." << nl
                << "    " << hint << "Times written so far are complete."
                << exit(FatalError);
        }
    };
    stopPast
    (
        count_.lost, params_.maxLostFraction,
        "left the mesh through its walls", "maxLostFraction",
        "Check that the walls are of type wall, or reduce CFL. "
    );
    stopPast
    (
        count_.out, params_.maxOutFraction,
        "gone out through open patches", "maxOutFraction", ""
    );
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
        << "  particles = " << count_.expected() - count_.buffer
        << " (lost " << count_.lost << ", out " << count_.out << ")";
    if (count_.buffer)
    {
        Info<< " + " << count_.buffer << " in buffers";
    }
    Info<< nl;
    if (inflow_)
    {
        inflow_->report(Info);
    }
    if (wallMotion_ && wallMotion_->floats())
    {
        wallMotion_->bodies()->status(Info, system_->wallTime);
    }
    Info<< "ExecutionTime = " << runTime_.elapsedCpuTime() << " s"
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
            sphStep::filterDensity(s);
        }
        if (wallMotion_ && wallMotion_->absorbs())
        {
            // The absorbing walls' speed over this step, from the water
            // in front of them now
            wallMotion_->absorb(s.fluid, s.g, params_.dx, s.wallTime);
            sphStep::placeWalls(s, s.wallTime);
        }
        sphStep::computeRates(s, rates_);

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

        if (wallMotion_ && wallMotion_->floats())
        {
            // The bodies move first, by the water's forces now (as
            // interFoam's mesh moves before its fluid is solved)
            wallMotion_->advanceBodies(s, s.wallTime, runTime_.value());
        }
        const label bad = sphStep::step(s, rates_, dt, step_);
        sphStep::placeWalls(s, runTime_.value());
        ++step_;
        ++stepsThisRun_;
        checkStep(bad);

        {
            const clockTime inOut;
            admitInflow();
            removeLeavingParticles();
            if (inflow_)
            {
                // The next step's inlet velocities and wetted buffers
                inflow_->update(s.fluid, runTime_.value());
            }
            inOutSeconds_ += inOut.elapsedTime();
        }

        // Sorted and with its pressures: the state function objects and
        // writes see, and the next step starts from
        sphStep::prepare(s);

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


