/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWaterVolume.H"
#include "sphSampling.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphWaterVolume, 0);
    addToRunTimeSelectionTable(functionObject, sphWaterVolume, dictionary);
}
}


Foam::functionObjects::sphWaterVolume::sphWaterVolume
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    waterVolumeBase(name, runTime, dict),
    warned_(false)
{}


bool Foam::functionObjects::sphWaterVolume::measure
(
    scalar& volume,
    scalar& mass
)
{
    const sphSystem* s = sphSampling::find(mesh_, *this, warned_);
    if (!s)
    {
        return false;
    }
    const sphParticles& F = s->fluid;
    const scalar d = sphSampling::depth(mesh_);
    const scalarField V(F.m/F.rho);
    volume = d*sphSampling::sumByCell(s->fluidCells, F, V);
    mass = d*sphSampling::sumByCell(s->fluidCells, F, F.m);
    return true;
}
