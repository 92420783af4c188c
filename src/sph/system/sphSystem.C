/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSystem.H"
#include "sphSystemObject.H"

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
}


void Foam::sphSystem::sortFluid()
{
    fluidCells.build(fluid);
}


Foam::scalar Foam::sphSystem::cflDeltaT(const sphRates& rates) const
{
    // Moving walls: the sound also travels at the walls' speed relative to
    // the fluid at rest
    const scalar dtWalls =
        wallSpeed > 0 ? h/(eos.c0() + wallSpeed) : GREAT;
    return params.CFL*min(min(rates.dtForce, rates.dtViscous), dtWalls);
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
