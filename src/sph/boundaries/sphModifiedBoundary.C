/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphModifiedBoundary.H"
#include "sphKernelTypes.H"
#include "sphPairWalk.H"

namespace
{

template<class Kernel>
Foam::sphLinearFit::result fit
(
    const Foam::sphSystem& s,
    const Kernel& K,
    const Foam::point& x,
    Foam::vector* shepardU = nullptr
)
{
    using namespace Foam;
    const sphParticles& F = s.fluid;
    const scalar supp2 = sqr(2*s.h);
    sphLinearFit f(s.h, s.emptyDir);
    vector sumU(Zero);
    forPairsWithin
    (
        s.fluidCells, s.fluidCells.cellIndex(x), x, F.r.cdata(), supp2,
        [&](const label j, const vector& d, const scalar r2)
        {
            const scalar VW = F.m[j]/F.rho[j]*K.value(std::sqrt(r2));
            f.add(-d, VW, F.p[j]);
            if (shepardU)
            {
                sumU += VW*F.u[j];
            }
        }
    );
    const sphLinearFit::result r = f.solve
    (
        sphModifiedBoundary::minKernelSum,
        sphModifiedBoundary::minRcond,
        0
    );
    if (shepardU)
    {
        *shepardU =
            r.type == sphLinearFit::kind::dry ? Zero : sumU/f.sumW();
    }
    return r;
}

}


Foam::sphLinearFit::result Foam::sphModifiedBoundary::fitPressure
(
    const sphSystem& s,
    const point& x
)
{
    return withKernel
    (
        s.kernel(),
        [&](const auto& K) { return fit(s, K, x); }
    );
}


namespace
{

//- The densities and velocities of every boundary particle; Moving: the
//  walls move (each particle's wall velocity), else they stand still
template<bool Moving, class Kernel>
void updateAll(Foam::sphSystem& s, const Kernel& K)
{
    using namespace Foam;
    sphParticles& B = s.boundary;
    const label nB = B.size();
    const scalar rho0 = s.eos.rho0();

    // Dynamic chunks: the ghost nodes in water, which have work, lie
    // together in the particle order (each fit is one particle's, so the
    // schedule does not change the result)
    #pragma omp parallel for schedule(dynamic, 64)
    for (label i = 0; i < nB; ++i)
    {
        const point ghost = 2*B.wallPoint[i] - B.r[i];
        vector uGhost;
        const sphLinearFit::result p = fit(s, K, ghost, &uGhost);
        const scalar pb = p.at(B.r[i] - ghost);
        const scalar rho = pb > 0 ? s.eos.rho(pb) : rho0;
        B.rho[i] = max(rho, rho0);
        B.rhoPrev[i] = B.rho[i];

        // The fluid's velocity onto the wall mirrored: a particle moving
        // onto it meets its image moving against it (no penetration);
        // moving away, and tangentially, the wall keeps its own velocity
        // (English et al. 2021, relative to a moving wall)
        const vector n = normalised(ghost - B.r[i]);
        if constexpr (Moving)
        {
            const vector& uw = B.uWall[i];
            B.u[i] = uw - min((uGhost - uw) & n, scalar(0))*n;
        }
        else
        {
            B.u[i] = -min(uGhost & n, scalar(0))*n;
        }
    }
}

}


void Foam::sphModifiedBoundary::updateDensity(sphSystem& s)
{
    const bool moving = s.boundary.uWall.size() == s.boundary.size();
    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            if (moving)
            {
                updateAll<true>(s, K);
            }
            else
            {
                updateAll<false>(s, K);
            }
        }
    );
}
