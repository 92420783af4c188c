/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSystem.H"
#include "sphWallMotion.H"
#include "sphSystemObject.H"
#include "sphInteraction.H"
#include "sphDensityFilters.H"
#include "sphKernelGradientCorrection.H"
#include "sphTimeSchemes.H"
#include "clockTime.H"

namespace Foam
{
    defineTypeNameAndDebug(sphSystemObject, 0);
}


namespace
{

Foam::label emptyDirection(const Foam::label nDims, const Foam::boundBox& box)
{
    if (nDims == 3)
    {
        return -1;
    }
    const Foam::vector span = box.span();
    Foam::label d = 0;
    for (Foam::label k = 1; k < 3; ++k)
    {
        if (span[k] < span[d]) d = k;
    }
    return d;
}

}


Foam::sphSystem::sphSystem
(
    const sphParameters& parameters,
    const label nDimensions,
    const vector& gravity,
    const scalar c0,
    const boundBox& gridBox,
    sphParticles&& fluidParticles,
    sphParticles&& boundaryParticles,
    autoPtr<sphKernel>&& selectedKernel,
    sphDecomposition* decomp,
    sphWallMotion* motion,
    const scalar startTime,
    const point* gridAnchor
)
:
    params(parameters),
    models(parameters.models),
    nDims(nDimensions),
    emptyDir(emptyDirection(nDimensions, gridBox)),
    g(gravity),
    h(parameters.h(nDimensions)),
    eos(parameters.rho0, c0, parameters.gamma),
    kernel
    (
        selectedKernel
      ? std::move(selectedKernel)
      : sphKernel::New(parameters.settings, nDims, h)
    ),
    fluid(std::move(fluidParticles)),
    boundary(std::move(boundaryParticles)),
    fluidCells
    (
        gridBox, kernel->support(), pairCellsPerSupport(nDims), gridAnchor
    ),
    boundaryCells
    (
        gridBox, kernel->support(), pairCellsPerSupport(nDims), gridAnchor
    ),
    decomposition(decomp),
    wallMotion(motion),
    wallTime(startTime),
    wallSpeed(0)
{
    models.boundary->check(boundary);
    if (models.kernelCorrection.lattice())
    {
        // Every rank and restart computes the same factor from dx alone
        const scalar sum = kernel->latticeGradientSum(params.dx);
        kernel->scaleGradient(1/sum);
        Info<< "Kernel gradient divided by its sum over the seeding lattice, "
            << sum << nl;
    }
    if (wallMotion)
    {
        // Every rank holds every boundary particle, owned where it is (the
        // seeded or restarted densities are every rank's already)
        wallMotion->setReference(boundary);
        wallSpeed = wallMotion->place(boundary, startTime);
        if (decomposition)
        {
            decomposition->setBoundaryOwners(boundary);
        }
    }
    else if (decomposition)
    {
        decomposition->selectBoundary(boundary);
    }
    boundaryCells.build(boundary);
    if (decomposition && !wallMotion)
    {
        decomposition->setBoundaryExchange(boundary);
    }
    prepare();
}


void Foam::sphSystem::sortFluid()
{
    fluidCells.build(fluid);
}


void Foam::sphSystem::placeWalls(const scalar t)
{
    wallTime = t;
    if (!wallMotion)
    {
        return;
    }
    if (decomposition)
    {
        // The densities the owners advanced, before the walls' move
        // changes the owners
        decomposition->shareBoundary(boundary);
    }
    wallSpeed = wallMotion->place(boundary, t);
    if (decomposition)
    {
        decomposition->setBoundaryOwners(boundary);
    }
}


void Foam::sphSystem::exchangeFluid()
{
    if (decomposition)
    {
        decomposition->exchangeFluid(fluid);
    }
}


namespace
{

void derivePressure
(
    Foam::sphParticles& s,
    const Foam::taitEquationOfState& eos
)
{
    const Foam::label n = s.size();
    #pragma omp parallel for schedule(static)
    for (Foam::label i = 0; i < n; ++i)
    {
        const Foam::scalar rho = s.rho[i];
        s.p[i] = eos.p(rho);
        s.pOverRho2[i] = s.p[i]/(rho*rho);
        s.c[i] = eos.c(rho);
    }
}

}


void Foam::sphSystem::updatePressure()
{
    derivePressure(fluid, eos);
    if (models.diffusion.type != densityDiffusionModel::model::none)
    {
        const label n = fluid.size();
        invBp.setSize(n);
        const scalar B = eos.B();
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            invBp[i] = 1/(B + fluid.p[i]);
        }
    }
    models.boundary->update(*this);
    if (decomposition && wallMotion)
    {
        decomposition->shareBoundary(boundary);
    }
    else if (decomposition)
    {
        decomposition->refreshBoundary(boundary);
    }
    derivePressure(boundary, eos);
}


void Foam::sphSystem::prepare()
{
    exchangeFluid();
    sortFluid();
    if (wallMotion)
    {
        const clockTime clock;
        boundaryCells.update(boundary);
        wallMotion->addSeconds(clock.elapsedTime());
    }
    updatePressure();
    if (models.kernelCorrection.active())
    {
        sphKernelGradientCorrection::update(*this, Linv);
    }
}


void Foam::sphSystem::computeRates(sphRates& rates) const
{
    rates.setSize(fluid.size(), boundary.size());
    sphInteraction::computeRates(*this, rates);
}


Foam::scalar Foam::sphSystem::cflDeltaT(const sphRates& rates) const
{
    // Moving walls: the sound also travels at the walls' speed relative to
    // the fluid at rest
    const scalar dtWalls =
        wallSpeed > 0 ? h/(eos.c0() + wallSpeed) : GREAT;
    return params.CFL*min(min(rates.dtForce, rates.dtViscous), dtWalls);
}


Foam::label Foam::sphSystem::advance
(
    const sphRates& rates,
    const scalar dt,
    const bool euler
)
{
    return sphTimeSchemes::verletStep(*this, rates, dt, euler);
}


Foam::label Foam::sphSystem::step
(
    sphRates& rates,
    const scalar dt,
    const label stepIndex
)
{
    if (models.timeScheme.type == timeSchemeModel::model::symplectic)
    {
        return sphTimeSchemes::symplecticStep(*this, rates, dt);
    }
    const bool euler = (stepIndex % models.timeScheme.verletSteps == 0);
    return sphTimeSchemes::verletStep(*this, rates, dt, euler);
}


Foam::label Foam::sphSystem::firstBadParticle() const
{
    const scalar rhoMin = params.minDensityRatio*eos.rho0();
    const scalar rhoMax = params.maxDensityRatio*eos.rho0();
    const label nF = fluid.size();
    label bad = labelMax;

    #pragma omp parallel for schedule(static) reduction(min:bad)
    for (label i = 0; i < nF; ++i)
    {
        const point& r = fluid.r[i];
        const vector& u = fluid.u[i];
        const scalar rho = fluid.rho[i];
        const bool finite =
            std::isfinite(r.x()) && std::isfinite(r.y())
         && std::isfinite(r.z()) && std::isfinite(u.x())
         && std::isfinite(u.y()) && std::isfinite(u.z());
        if
        (
            !fluid.halo[i]
         && (!finite || !(rho >= rhoMin && rho <= rhoMax))
        )
        {
            bad = min(bad, i);
        }
    }
    return bad == labelMax ? -1 : bad;
}


void Foam::sphSystem::shepardFilter()
{
    sphDensityFilters::shepard(*this);
}


void Foam::sphSystem::filterDensity()
{
    switch (models.filter.type)
    {
        case densityFilterModel::model::shepard:
            sphDensityFilters::shepard(*this);
            break;
        case densityFilterModel::model::mls:
            sphDensityFilters::mls(*this);
            break;
        case densityFilterModel::model::none:
            break;
    }
    if (decomposition)
    {
        // The halos take the filtered densities
        prepare();
        return;
    }
    updatePressure();
    if (models.kernelCorrection.active())
    {
        sphKernelGradientCorrection::update(*this, Linv);
    }
}


void Foam::sphSystem::removeFluid(const labelUList& lost)
{
    if (lost.empty())
    {
        return;
    }
    labelList newToOld(fluid.size() - lost.size());
    label k = 0, l = 0;
    for (label i = 0; i < fluid.size(); ++i)
    {
        if (l < lost.size() && lost[l] == i)
        {
            ++l;
        }
        else
        {
            newToOld[k++] = i;
        }
    }
    fluid.reorder(newToOld);
}
