/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "discharge.H"
#include "functionObjectTools.H"
#include "surfaceFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(discharge, 0);
    addToRunTimeSelectionTable(functionObject, discharge, dictionary);
}
}


Foam::functionObjects::discharge::discharge
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    dischargeBase(name, runTime, dict),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha.water")),
    warned_(false)
{}


bool Foam::functionObjects::discharge::measure(scalarField& Q)
{
    const volScalarField* alpha =
        functionObjectTools::findAlpha(mesh_, *this, alphaName_, warned_);
    if (!alpha)
    {
        return false;
    }
    scalarField flux;
    forAll(patches_, k)
    {
        if
        (
            !functionObjectTools::waterFlux(mesh_, *alpha, patches_[k], flux)
        )
        {
            return false;
        }
        Q[k] = gSum(flux);
    }
    return true;
}
