/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphInflow.H"
#include "sphRates.H"
#include "fromEveryRank.H"

Foam::sphInflow::sphInflow(const List<sphInlet>& inlets, const label nPatches)
:
    inlets_(inlets),
    inletOf_(nPatches, -1),
    nextId(0)
{
    forAll(inlets_, k)
    {
        inletOf_[inlets_[k].patch] = k;
    }
}


void Foam::sphInflow::impose(const sphParticles& fluid, sphRates& rates) const
{
    const label n = fluid.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (const sphInlet* inlet = inletOf(fluid.patch[i]))
        {
            rates.dudt[i] = Zero;
            rates.drdt[i] = inlet->U;
        }
    }
}


Foam::label Foam::sphInflow::admit(sphParticles& fluid, scalar& mass)
{
    DynamicList<label> crossed;
    forAll(fluid.r, i)
    {
        const sphInlet* inlet = inletOf(fluid.patch[i]);
        if (inlet && !fluid.halo[i] && inlet->distance(fluid.r[i]) > 0)
        {
            crossed.append(i);
        }
    }
    // The new ids in the order of the crossing particles' ids, all ranks
    labelList mine(crossed.size());
    scalarField myMass(crossed.size());
    forAll(crossed, k)
    {
        mine[k] = fluid.id[crossed[k]];
        myMass[k] = fluid.m[crossed[k]];
    }
    labelList all(fromEveryRank(mine));
    const label nAll = all.size();
    mass = sumInIdOrder(mine, myMass);
    if (nAll == 0)
    {
        return 0;
    }
    Foam::sort(all);

    const label n0 = fluid.size();
    fluid.setSize(n0 + crossed.size());
    forAll(crossed, k)
    {
        const label i = crossed[k];
        const label j = n0 + k;
        const sphInlet& inlet = *inletOf(fluid.patch[i]);
        fluid.r[j] = fluid.r[i] - inlet.depth*inlet.normal;
        fluid.u[j] = fluid.u[i];
        fluid.uPrev[j] = fluid.uPrev[i];
        fluid.rho[j] = fluid.rho[i];
        fluid.rhoPrev[j] = fluid.rhoPrev[i];
        fluid.m[j] = fluid.m[i];
        fluid.patch[j] = fluid.patch[i];
        fluid.halo[j] = 0;
        fluid.id[j] = nextId + findSortedIndex(all, fluid.id[i]);
        // The crossing one is water of the domain now
        fluid.patch[i] = -1;
    }
    nextId += nAll;
    return nAll;
}
