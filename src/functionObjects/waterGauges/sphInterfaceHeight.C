/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphInterfaceHeight.H"
#include "addToRunTimeSelectionTable.H"
#include "sphWallMotion.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphInterfaceHeight, 0);
    addToRunTimeSelectionTable(functionObject, sphInterfaceHeight, dictionary);
}
}


Foam::functionObjects::sphInterfaceHeight::sphInterfaceHeight
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    waterGauge(name, runTime, dict),
    system_(nullptr),
    warned_(false)
{}


bool Foam::functionObjects::sphInterfaceHeight::ready()
{
    system_ = sphSampling::find(mesh_, *this, warned_);
    return system_ != nullptr;
}


Foam::scalar Foam::functionObjects::sphInterfaceHeight::waterFraction
(
    const point& x
) const
{
    return
        sphSampling::evaluates(*system_, x)
      ? sphSampling::interpolate(*system_, x).waterFraction
      : 0;
}


bool Foam::functionObjects::sphInterfaceHeight::tankMoves() const
{
    return system_->wallMotion && system_->wallMotion->wholeMesh();
}


Foam::septernion Foam::functionObjects::sphInterfaceHeight::tankFrame() const
{
    return system_->wallMotion->transformation(0, system_->wallTime);
}
