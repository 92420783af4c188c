/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSurgeFront.H"
#include "sphSampling.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>
#include <vector>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphSurgeFront, 0);
    addToRunTimeSelectionTable(functionObject, sphSurgeFront, dictionary);
}
}


Foam::functionObjects::sphSurgeFront::sphSurgeFront
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    surgeFrontBase(name, runTime, dict),
    warned_(false)
{}


bool Foam::functionObjects::sphSurgeFront::front(scalar& position)
{
    const sphSystem* s = sphSampling::find(mesh_, *this, warned_);
    if (!s)
    {
        return false;
    }
    // Furthest first, down to the first particle that is not a droplet
    // (this rank's particles: a halo's neighbours are not all here; the
    // front is the furthest over the ranks)
    const pointField& r = s->fluid.r;
    std::vector<std::pair<scalar, label>> order;
    order.reserve(r.size());
    forAll(r, i)
    {
        if (!s->fluid.halo[i])
        {
            order.push_back({-(r[i] & direction_), i});
        }
    }
    std::sort(order.begin(), order.end());

    position = -GREAT;
    for (const auto& candidate : order)
    {
        const point& x = r[candidate.second];
        if (sphSampling::interpolate(*s, x).waterFraction >= 0.45)
        {
            position = -candidate.first + 0.5*s->params.dx;
            break;
        }
    }
    reduce(position, maxOp<scalar>());
    return true;
}
