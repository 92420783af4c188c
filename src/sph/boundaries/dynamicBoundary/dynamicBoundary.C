/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "dynamicBoundary.H"
#include "sphSystem.H"
#include "sphKernelTypes.H"
#include "sphPairWalk.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(dynamicBoundary, 0);
    addToRunTimeSelectionTable(sphBoundary, dynamicBoundary, settings);
}


namespace
{

//- v_ij = u_i - v_j with the boundary particle's u (its wall's velocity);
//  boundary-boundary pairs contribute nothing
template<class Kernel>
void continuity
(
    const Foam::sphSystem& s,
    const Kernel& K,
    Foam::scalarField& drhodt
)
{
    using namespace Foam;
    const scalar supp2 = sqr(2*s.h);
    const vector* __restrict__ rF = s.fluid.r.cdata();
    const vector* __restrict__ uF = s.fluid.u.cdata();
    const scalar* __restrict__ mF = s.fluid.m.cdata();
    const vector* __restrict__ rB = s.boundary.r.cdata();
    const vector* __restrict__ uB = s.boundary.u.cdata();
    const label nB = s.boundary.size();

    // Dynamic chunks: only the wet boundary particles have work, and they
    // lie together in the particle order (each sum is one particle's, so
    // the schedule does not change the result)
    #pragma omp parallel for schedule(dynamic, 64)
    for (label i = 0; i < nB; ++i)
    {
        scalar drho = 0;
        if (s.boundary.halo[i])
        {
            // Its owner's density arrives before it is used
            drhodt[i] = 0;
            continue;
        }
        forPairsWithin
        (
            s.fluidCells, s.boundary.cell[i], rB[i], rF, supp2,
            [&](const label j, const vector& d, const scalar r2)
            {
                // For a still wall (u_i = 0) the same bits as -(v_j . d)
                drho += mF[j]*((uB[i] - uF[j]) & d)*K.gradFactor(std::sqrt(r2));
            }
        );
        drhodt[i] = drho;
    }
}

}


void Foam::dynamicBoundary::densityRates
(
    const sphSystem& s,
    sphRates& rates
) const
{
    withKernel
    (
        s.kernel(),
        [&](const auto& K) { continuity(s, K, rates.drhodtBoundary); }
    );
}


void Foam::dynamicBoundary::advanceDensity
(
    sphSystem& s,
    const scalarField& drhodt,
    const scalar dt,
    const densityStep from
) const
{
    const scalar rho0 = s.eos.rho0();
    sphParticles& B = s.boundary;
    const label nB = B.size();
    const bool previous = from != densityStep::fromCurrent;
    const bool keepPrevious = from == densityStep::correct;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nB; ++i)
    {
        const scalar rhoBase = previous ? B.rhoPrev[i] : B.rho[i];
        const scalar rhoNew = rhoBase + dt*drhodt[i];
        if (!keepPrevious)
        {
            B.rhoPrev[i] = B.rho[i];
        }
        B.rho[i] = max(rhoNew, rho0);
    }
}
