/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "waterVolume.H"
#include "functionObjectTools.H"
#include "surfaceFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(waterVolume, 0);
    addToRunTimeSelectionTable(functionObject, waterVolume, dictionary);
}
}


Foam::functionObjects::waterVolume::waterVolume
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    waterVolumeBase(name, runTime, dict),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha.water")),
    rho0_(dict.getOrDefault<scalar>("rho0", 1000)),
    warned_(false),
    massIn_(getProperty<scalar>("massIn", 0)),
    massOut_(getProperty<scalar>("massOut", 0))
{}


bool Foam::functionObjects::waterVolume::execute()
{
    const volScalarField* alpha =
        functionObjectTools::findAlpha(mesh_, *this, alphaName_, warned_);
    if (!alpha)
    {
        return true;
    }
    const scalar dt = time_.deltaTValue();
    scalar in = 0;
    scalar out = 0;
    scalarField flux;
    forAll(mesh_.boundary(), patchi)
    {
        if (mesh_.boundary()[patchi].coupled())
        {
            continue;
        }
        if (!functionObjectTools::waterFlux(mesh_, *alpha, patchi, flux))
        {
            return true;
        }
        for (const scalar f : flux)
        {
            if (f > 0) out += f; else in -= f;
        }
    }
    massIn_ += rho0_*dt*returnReduce(in, sumOp<scalar>());
    massOut_ += rho0_*dt*returnReduce(out, sumOp<scalar>());
    setProperty("massIn", massIn_);
    setProperty("massOut", massOut_);
    return true;
}


bool Foam::functionObjects::waterVolume::measure(balance& b)
{
    const volScalarField* alpha =
        functionObjectTools::findAlpha(mesh_, *this, alphaName_, warned_);
    if (!alpha)
    {
        return false;
    }
    b.volume = gSum(alpha->primitiveField()*mesh_.V());
    b.mass = rho0_*b.volume;
    b.in = massIn_;
    b.out = massOut_;
    return true;
}
