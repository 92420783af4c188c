/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSolver.H"
#include "sphWallPacking.H"
#include "sphSolidSurfaces.H"
#include "sphWallPatches.H"
#include "volFields.H"
#include "IFstream.H"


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


Foam::sphDomainMask::state Foam::sphSolver::domainState
(
    const point& p,
    const UList<septernion>& frames
) const
{
    const sphDomainMask& mask = seeding_->mask;
    if (frames.empty())
    {
        return mask.at(p);
    }
    // In the domain of any frame is in; past an open patch of one, out
    sphDomainMask::state where = sphDomainMask::OUTSIDE;
    for (const septernion& T : frames)
    {
        const sphDomainMask::state s = mask.at(T.transformPoint(p));
        if (s == sphDomainMask::INSIDE || s == sphDomainMask::CUT)
        {
            return s;
        }
        if (s == sphDomainMask::PAST_OPEN)
        {
            where = s;
        }
    }
    return where;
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


Foam::tmp<Foam::volScalarField> Foam::sphSolver::readWater() const
{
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
    tmp<volScalarField> tAlpha(new volScalarField(alphaIO, mesh_));
    const volScalarField& alpha = tAlpha();
    if (gMax(alpha.primitiveField()) <= 0.5)
    {
        FatalErrorInFunction
            << "No water in " << alphaIO.objectPath() << ": "
            << params_.alphaField << " is nowhere above 0.5 (max "
            << gMax(alpha.primitiveField()) << ")." << nl
            << "    Run setFields (system/setFieldsDict) to put the water in"
            << exit(FatalError);
    }
    return tAlpha;
}


Foam::scalar Foam::sphSolver::soundSpeed
(
    const sphSeeding& S,
    const scalar gH
) const
{
    if (params_.c0 > 0)
    {
        return params_.c0;
    }
    // The water is as fast as the walls that move it, if they are
    // faster than the dam break would make it
    const scalar damBreak = 2*std::sqrt(gH);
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
    if (gH <= 0 && wallSpeed <= 0)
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
    return params_.coefSound*max(damBreak, wallSpeed);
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

    const tmp<volScalarField> tAlpha(readWater());
    const volScalarField& alpha = tAlpha();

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

    c0 = soundSpeed(S, magG*H);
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

    // The inlets' buffers, at the inlet's velocity
    setUpInflow(nullptr, mass, c0);
    const label nFluid = fluid.size();
    fluid.setSize(nFluid + S.bufferPoints.size());
    forAll(S.bufferPoints, k)
    {
        const label i = nFluid + k;
        fluid.r[i] = S.bufferPoints[k];
        fluid.u[i] = Zero;
        fluid.uPrev[i] = Zero;
        fluid.rho[i] = hydrostatic(fluid.r[i]);
        fluid.rhoPrev[i] = fluid.rho[i];
        fluid.m[i] = mass;
        fluid.id[i] = S.bufferIds[k];
        fluid.patch[i] = S.bufferPatches[k];
        fluid.halo[i] = 0;
    }
    count_.buffer = returnReduce(S.bufferPoints.size(), sumOp<label>());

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

    count_.seeded = returnReduce(fluid.size(), sumOp<label>()) - count_.buffer;

    // (the inlets' buffers are not yet in the domain)
    const scalar latticeMass =
        returnReduce(sum(SubField<scalar>(fluid.m, nFluid)), sumOp<scalar>());
    const scalar waterMass = rho0*S.waterVolume;
    Info<< "Seeding from " << params_.alphaField << " (time "
        << runTime_.timeName() << "):" << nl
        << "    water volume " << S.waterVolume
        << (nDims == 2 ? " m^2 (per unit depth)" : " m^3")
        << ", height " << H << " m" << nl
        << "    fluid particles " << count_.seeded << ", mass " << latticeMass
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
