/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphTimeSchemes.H"

Foam::label Foam::sphTimeSchemes::verletStep
(
    sphSystem& s,
    const sphRates& rates,
    const scalar dt,
    const bool euler
)
{
    const scalar rhoMin = s.params.minDensityRatio*s.eos.rho0();
    const scalar rhoMax = s.params.maxDensityRatio*s.eos.rho0();
    const scalar halfDt2 = 0.5*dt*dt;
    const scalar dtU = euler ? dt : 2*dt;

    sphParticles& F = s.fluid;
    const label nF = F.size();
    label bad = labelMax;

    // The leapfrog step of a diffusive term is unstable: with density
    // diffusion its diagonal part -S_i rho_i is taken at the mean of the
    // new and the previous density (DuFort & Frankel 1953), docs/method.md
    // section 9
    const scalar* __restrict__ S =
        !euler && rates.diffusionDiagonal.size() == nF
      ? rates.diffusionDiagonal.cdata() : nullptr;

    #pragma omp parallel for schedule(static) reduction(min:bad)
    for (label i = 0; i < nF; ++i)
    {
        const vector& a = rates.dudt[i];
        const vector uBase = euler ? F.u[i] : F.uPrev[i];
        const scalar rhoBase = euler ? F.rho[i] : F.rhoPrev[i];

        const vector uNew = uBase + dtU*a;
        scalar rhoNew;
        if (S)
        {
            const scalar dtS = dt*S[i];
            rhoNew =
                (
                    rhoBase*(1 - dtS)
                  + dtU*(rates.drhodtFluid[i] + S[i]*F.rho[i])
                )/(1 + dtS);
        }
        else
        {
            rhoNew = rhoBase + dtU*rates.drhodtFluid[i];
        }

        F.r[i] += dt*rates.drdt[i] + halfDt2*a;
        F.uPrev[i] = F.u[i];
        F.u[i] = uNew;
        F.rhoPrev[i] = F.rho[i];
        F.rho[i] = rhoNew;

        const point& r = F.r[i];
        const bool finite =
            std::isfinite(r.x()) && std::isfinite(r.y())
         && std::isfinite(r.z()) && std::isfinite(uNew.x())
         && std::isfinite(uNew.y()) && std::isfinite(uNew.z());
        if
        (
            !F.halo[i]
         && (!finite || !(rhoNew >= rhoMin && rhoNew <= rhoMax))
        )
        {
            bad = min(bad, i);
        }
    }

    s.models.boundary->advanceDensity
    (
        s, rates.drhodtBoundary, dtU,
        euler
      ? sphBoundary::densityStep::fromCurrent
      : sphBoundary::densityStep::fromPrevious
    );

    return bad == labelMax ? -1 : bad;
}


Foam::label Foam::sphTimeSchemes::symplecticStep
(
    sphSystem& s,
    sphRates& rates,
    const scalar dt,
    const std::function<void(scalar)>& evaluateAt
)
{
    const scalar halfDt = 0.5*dt;
    sphParticles& F = s.fluid;

    // Predictor: half a step with the rates of level n, which is kept in
    // uPrev and rhoPrev (they travel with the particles when sorted)
    {
        const label nF = F.size();
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < nF; ++i)
        {
            F.uPrev[i] = F.u[i];
            F.rhoPrev[i] = F.rho[i];
            F.r[i] += halfDt*rates.drdt[i];
            F.u[i] += halfDt*rates.dudt[i];
            F.rho[i] += halfDt*rates.drhodtFluid[i];
        }
        s.models.boundary->advanceDensity
        (
            s, rates.drhodtBoundary, halfDt,
            sphBoundary::densityStep::fromCurrent
        );
    }

    // Rates at the half step, the walls there too
    evaluateAt(s.wallTime + halfDt);

    // Corrector: v and rho over the whole step with the half-step rates;
    // the second half of the drift with the new velocity (plus the XSPH
    // correction of the half step)
    {
        const label nF = F.size();
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < nF; ++i)
        {
            const vector uNew = F.uPrev[i] + dt*rates.dudt[i];
            const vector xsph = rates.drdt[i] - F.u[i];
            F.r[i] += halfDt*(uNew + xsph);
            F.u[i] = uNew;
            F.rho[i] = F.rhoPrev[i] + dt*rates.drhodtFluid[i];
        }
        s.models.boundary->advanceDensity
        (
            s, rates.drhodtBoundary, dt, sphBoundary::densityStep::correct
        );
    }

    return s.firstBadParticle();
}
