/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphParameters.H"

Foam::scalar Foam::sphParameters::readDx(const sphSettings& settings)
{
    if (!settings.accept("dx"))
    {
        FatalIOErrorInFunction(settings.dict())
            << "Required entry 'dx' (the initial particle spacing in m, > 0)"
            << " is missing" << exit(FatalIOError);
    }
    return settings.getScalar("dx", 0, 0, GREAT, true);
}


Foam::sphParameters::sphParameters
(
    const dictionary& dict,
    const dictionary* transport
)
:
    settings(dict),
    dx(readDx(settings)),
    models(settings, transport)
{

    coefh = settings.getScalar("coefh", 1.0, 0.5, 2.0);
    rho0 = settings.getScalar("rho0", 1000, 0, GREAT, true);
    gamma = settings.getScalar("gamma", 7, 1, 10);
    coefSound = settings.getScalar("coefSound", 10, 1, 100);
    c0 = -1;
    if (settings.accept("c0"))
    {
        c0 = settings.getScalar("c0", 0, 0, GREAT, true);
    }

    CFL = settings.getScalar("CFL", 0.2, 0, 1, true);
    boundaryLayers = settings.getLabel("boundaryLayers", 0, 0, 20);

    alphaField = settings.getWord("alphaField", "alpha.water");
    meshFields = settings.getOnOff("meshFields", true);

    maxLostFraction = settings.getScalar("maxLostFraction", 0.01, 0, 1);
    maxOutFraction = settings.getScalar("maxOutFraction", 1, 0, 1);

    const Pair<scalar> band =
        settings.getOrDefault<Pair<scalar>>("densityRange", {0.7, 1.3});
    if (!(band.first() > 0 && band.first() < 1 && band.second() > 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'densityRange' is " << band << ": allowed is"
            << " (min max) relative to rho0 with 0 < min < 1 < max"
            << exit(FatalIOError);
    }
    minDensityRatio = band.first();
    maxDensityRatio = band.second();

    logInterval = settings.getLabel("logInterval", 100, 1, labelMax);
}


Foam::scalar Foam::sphParameters::h(const label nDims) const
{
    return coefh*std::sqrt(scalar(nDims))*dx;
}


Foam::label Foam::sphParameters::nBoundaryLayers(const label nDims) const
{
    const label needed = label(std::ceil(2*h(nDims)/dx - 1e-9));
    if (boundaryLayers == 0)
    {
        return max(label(3), needed);
    }
    if (boundaryLayers < needed)
    {
        FatalIOErrorInFunction(dict())
            << "Entry 'boundaryLayers' is " << boundaryLayers
            << ": the kernel support 2h = " << 2*h(nDims) << " m needs at"
            << " least " << needed << " layers of spacing dx = " << dx
            << " (or 0 for automatic)" << exit(FatalIOError);
    }
    return boundaryLayers;
}
