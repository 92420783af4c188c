/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "modifiedDynamicBoundary.H"
#include "sphPressureFit.H"
#include "sphKernelTypes.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(modifiedDynamicBoundary, 0);
    addToRunTimeSelectionTable(sphBoundary, modifiedDynamicBoundary, settings);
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
        const sphLinearFit::result p =
            sphPressureFit::fit(s, K, ghost, &uGhost);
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


void Foam::modifiedDynamicBoundary::check(const sphParticles& B) const
{
    if (B.wallPoint.size() != B.size())
    {
        FatalErrorInFunction
            << "boundary mdbc needs the wall point of every boundary"
            << " particle" << abort(FatalError);
    }
}


Foam::label Foam::modifiedDynamicBoundary::haloLayers
(
    const sphParticles& B,
    const scalar support
) const
{
    scalar depth = 0;
    forAll(B.r, i)
    {
        depth = max(depth, mag(B.wallPoint[i] - B.r[i]));
    }
    return max
    (
        sphBoundary::haloLayers(B, support),
        label(std::ceil((2*depth + support)/support))
    );
}


void Foam::modifiedDynamicBoundary::update(sphSystem& s) const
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


void Foam::modifiedDynamicBoundary::densityRates
(
    const sphSystem&,
    sphRates& rates
) const
{
    rates.drhodtBoundary = 0;
}
