/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphStep.H"
#include "sphWallMotion.H"
#include "sphInflow.H"
#include "sphDecomposition.H"
#include "sphInteraction.H"
#include "sphDensityFilters.H"
#include "sphKernelGradientCorrection.H"
#include "sphTimeSchemes.H"
#include "clockTime.H"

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


void Foam::sphStep::start(sphSystem& s)
{
    sphParticles& boundary = s.boundary;
    if (s.wallMotion)
    {
        // Every rank holds every boundary particle, owned where it is (the
        // seeded or restarted densities are every rank's already)
        s.wallMotion->setReference(boundary);
        s.wallSpeed = s.wallMotion->place(boundary, s.wallTime);
        if (s.decomposition)
        {
            s.decomposition->setBoundaryOwners(boundary);
        }
    }
    else if (s.decomposition)
    {
        s.decomposition->selectBoundary(boundary);
    }
    s.boundaryCells.build(boundary);
    if (s.decomposition && !s.wallMotion)
    {
        s.decomposition->setBoundaryExchange(boundary);
    }
    prepare(s);
}


void Foam::sphStep::placeWalls(sphSystem& s, const scalar t)
{
    s.wallTime = t;
    if (!s.wallMotion)
    {
        return;
    }
    if (s.decomposition)
    {
        // The densities the owners advanced, before the walls' move
        // changes the owners
        s.decomposition->shareBoundary(s.boundary);
    }
    s.wallSpeed = s.wallMotion->place(s.boundary, t);
    if (s.decomposition)
    {
        s.decomposition->setBoundaryOwners(s.boundary);
    }
}


void Foam::sphStep::updatePressure(sphSystem& s)
{
    derivePressure(s.fluid, s.eos);
    if (s.models.diffusion.type != densityDiffusionModel::model::none)
    {
        const label n = s.fluid.size();
        s.invBp.setSize(n);
        const scalar B = s.eos.B();
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            s.invBp[i] = 1/(B + s.fluid.p[i]);
        }
    }
    s.models.boundary->update(s);
    if (s.decomposition && s.wallMotion)
    {
        s.decomposition->shareBoundary(s.boundary);
    }
    else if (s.decomposition)
    {
        s.decomposition->refreshBoundary(s.boundary);
    }
    derivePressure(s.boundary, s.eos);
}


void Foam::sphStep::prepare(sphSystem& s)
{
    if (s.decomposition)
    {
        s.decomposition->exchangeFluid(s.fluid);
    }
    s.sortFluid();
    if (s.wallMotion)
    {
        const clockTime clock;
        s.boundaryCells.update(s.boundary);
        s.wallMotion->addSeconds(clock.elapsedTime());
    }
    updatePressure(s);
    if (s.models.kernelCorrection.active())
    {
        sphKernelGradientCorrection::update(s, s.Linv);
    }
}


void Foam::sphStep::computeRates(const sphSystem& s, sphRates& rates)
{
    rates.setSize(s.fluid.size(), s.boundary.size());
    sphInteraction::computeRates(s, rates);
    if (s.inflow)
    {
        s.inflow->impose(s.fluid, rates);
    }
}


Foam::label Foam::sphStep::step
(
    sphSystem& s,
    sphRates& rates,
    const scalar dt,
    const label stepIndex
)
{
    const timeSchemeModel& scheme = s.models.timeScheme;
    if (scheme.type == timeSchemeModel::model::symplectic)
    {
        // The rates at the half step, the walls there too
        return sphTimeSchemes::symplecticStep
        (
            s, rates, dt,
            [&s, &rates](const scalar t)
            {
                placeWalls(s, t);
                prepare(s);
                computeRates(s, rates);
            }
        );
    }
    const bool euler = (stepIndex % scheme.verletSteps == 0);
    return sphTimeSchemes::verletStep(s, rates, dt, euler);
}


void Foam::sphStep::filterDensity(sphSystem& s)
{
    switch (s.models.filter.type)
    {
        case densityFilterModel::model::shepard:
            sphDensityFilters::shepard(s);
            break;
        case densityFilterModel::model::mls:
            sphDensityFilters::mls(s);
            break;
        case densityFilterModel::model::none:
            break;
    }
    if (s.decomposition)
    {
        // The halos take the filtered densities
        prepare(s);
        return;
    }
    updatePressure(s);
    if (s.models.kernelCorrection.active())
    {
        sphKernelGradientCorrection::update(s, s.Linv);
    }
}
