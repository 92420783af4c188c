/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphBoundary.H"
#include "sphSystem.H"
#include "sphWallPressure.H"

namespace Foam
{
    defineTypeNameAndDebug(sphBoundary, 0);
    defineRunTimeSelectionTable(sphBoundary, settings);
}


Foam::autoPtr<Foam::sphBoundary> Foam::sphBoundary::New
(
    const sphSettings& settings
)
{
    const word kind(settings.getWord("boundary", "dbc"));
    auto cstrIter = settingsConstructorTablePtr_->cfind(kind);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            settings.dict(),
            "boundary",
            kind,
            *settingsConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphBoundary>(cstrIter()(settings));
}


void Foam::sphBoundary::check(const sphParticles&) const
{}


Foam::label Foam::sphBoundary::haloLayers
(
    const sphParticles&,
    const scalar
) const
{
    return 2;
}


void Foam::sphBoundary::forces
(
    const sphSystem& s,
    vectorField& force
) const
{
    forces(s, identity(s.boundary.size()), force);
}


bool Foam::sphBoundary::wallPressure
(
    const sphSystem& s,
    const point& x,
    scalar& p
) const
{
    return sphWallPressure::atWall(s, x, p);
}
