/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWaterVolume.H"
#include "sphSampling.H"
#include "sphMeshDepth.H"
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


bool Foam::functionObjects::sphWaterVolume::measure(balance& b)
{
    const sphSystem* s = sphSampling::find(mesh_, *this, warned_);
    if (!s)
    {
        return false;
    }
    const sphParticles& F = s->fluid;
    const sphParticleCount& count = sphSampling::count(mesh_);
    const scalar d = sphMeshDepth(mesh_);
    // The water in the domain: an inlet's buffer particles are not yet
    scalarField V(F.m/F.rho);
    scalarField m(F.m);
    forAll(F.patch, i)
    {
        if (F.patch[i] >= 0)
        {
            V[i] = 0;
            m[i] = 0;
        }
    }
    b.volume = d*sphSampling::sumByCell(s->fluidCells, F, V);
    b.mass = d*sphSampling::sumByCell(s->fluidCells, F, m);
    b.in = d*count.massCreated;
    b.out = d*count.massOut;
    b.lost = d*count.massLost;
    return true;
}
