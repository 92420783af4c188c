/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphInflow.H"
#include "sphRates.H"
#include "fromEveryRank.H"
#include "polyMesh.H"
#include "SubField.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * sphInlet  * * * * * * * * * * * * * * * //

Foam::sphInlet::sphInlet()
:
    patch(-1),
    origin(Zero),
    normal(Zero),
    depth(0),
    kind(law::velocity),
    massFlowRate(false),
    U(Zero),
    surface(-GREAT)
{}


Foam::sphInlet::sphInlet(const sphInlet& inlet)
:
    sphInlet()
{
    operator=(inlet);
}


void Foam::sphInlet::operator=(const sphInlet& inlet)
{
    if (this != &inlet)
    {
        patch = inlet.patch;
        name = inlet.name;
        condition = inlet.condition;
        origin = inlet.origin;
        normal = inlet.normal;
        depth = inlet.depth;
        kind = inlet.kind;
        velocity.reset
        (
            inlet.velocity ? inlet.velocity->clone().ptr() : nullptr
        );
        flowRate.reset
        (
            inlet.flowRate ? inlet.flowRate->clone().ptr() : nullptr
        );
        massFlowRate = inlet.massFlowRate;
        U = inlet.U;
        surface = inlet.surface;
    }
}


// * * * * * * * * * * * * * * * * sphInflow * * * * * * * * * * * * * * * //

Foam::sphInflow::sphInflow
(
    const List<sphInlet>& inlets,
    const polyMesh& mesh,
    const vector& g,
    const scalar dx,
    const scalar mass,
    const scalar volume,
    const taitEquationOfState& eos
)
:
    inlets_(inlets),
    inletOf_(mesh.boundaryMesh().size(), -1),
    area_(inlets.size(), 0),
    top_(inlets.size(), -GREAT),
    up_(-normalised(g)),
    magG_(mag(g)),
    dx_(dx),
    mass_(mass),
    volume_(volume),
    eos_(eos),
    nextId(0)
{
    forAll(inlets_, k)
    {
        const polyPatch& pp = mesh.boundaryMesh()[inlets_[k].patch];
        inletOf_[pp.index()] = k;
        const scalarField heights(pp.localPoints() & up_);
        top_[k] = returnReduce(max(heights), maxOp<scalar>());
        // Every rank's face areas, sorted: one sum on any ranks
        scalarList areas(fromEveryRank(scalarList(mag(pp.faceAreas()))));
        Foam::sort(areas);
        for (const scalar a : areas)
        {
            area_[k] += a;
        }
    }
}


Foam::scalar Foam::sphInflow::measureSurface
(
    const sphParticles& fluid,
    const label k
) const
{
    const sphInlet& inlet = inlets_[k];
    // The particles of the domain within the buffer's depth in front of
    // the patch (a max: the same in any order)
    scalar highest = -GREAT;
    forAll(fluid.r, i)
    {
        if (fluid.patch[i] == sphParticles::inDomain && !fluid.halo[i])
        {
            const scalar d = inlet.distance(fluid.r[i]);
            if (d > 0 && d < inlet.depth)
            {
                highest = max(highest, fluid.r[i] & up_);
            }
        }
    }
    reduce(highest, maxOp<scalar>());
    return min(highest + 0.5*dx_, top_[k]);
}


Foam::scalar Foam::sphInflow::wettedArea
(
    const sphParticles& fluid,
    const label k
) const
{
    label nWet = 0;
    forAll(fluid.r, i)
    {
        if
        (
            fluid.patch[i] == inlets_[k].patch && !fluid.halo[i]
         && fluid.m[i] > 0
        )
        {
            ++nWet;
        }
    }
    return returnReduce(nWet, sumOp<label>())*volume_/inlets_[k].depth;
}


void Foam::sphInflow::update(sphParticles& fluid, const scalar t)
{
    // The water's surface at each variable-height inlet, and its buffer
    // wetted below it
    forAll(inlets_, k)
    {
        if (wholePatch(inlets_[k]))
        {
            inlets_[k].surface = measureSurface(fluid, k);
        }
    }
    const label n = fluid.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const sphInlet* inlet = inletOf(fluid.patch[i]);
        if (!inlet || !wholePatch(*inlet))
        {
            continue;
        }
        const scalar below = inlet->surface - (fluid.r[i] & up_);
        if (below <= 0)
        {
            // Dry: no one sees it; its density at rest, never off the
            // range a step checks
            fluid.m[i] = 0;
            fluid.rho[i] = eos_.rho0();
            fluid.rhoPrev[i] = eos_.rho0();
        }
        else if (fluid.m[i] == 0)
        {
            fluid.m[i] = mass_;
            fluid.rho[i] = eos_.rho(eos_.rho0()*magG_*below);
            fluid.rhoPrev[i] = fluid.rho[i];
        }
    }

    // Each inlet's velocity by its law
    forAll(inlets_, k)
    {
        sphInlet& inlet = inlets_[k];
        if (inlet.kind == sphInlet::law::velocity)
        {
            inlet.U = inlet.velocity->value(t);
        }
        else
        {
            const scalar area =
                inlet.kind == sphInlet::law::wettedFlowRate
              ? wettedArea(fluid, k) : area_[k];
            if (!(area > 0))
            {
                FatalErrorInFunction
                    << "Inlet " << inlet.name << " (" << inlet.condition
                    << ") has no water in front of it at time " << t
                    << ": its flow rate has no wetted area to pass through"
                    << exit(FatalError);
            }
            scalar Q = inlet.flowRate->value(t);
            if (inlet.massFlowRate)
            {
                Q /= eos_.rho0();
            }
            inlet.U = (Q/area)*inlet.normal;
        }
        if ((inlet.U & inlet.normal) < 0)
        {
            FatalErrorInFunction
                << "Inlet " << inlet.name << " (" << inlet.condition
                << "): its velocity " << inlet.U << " at time " << t
                << " points out of the domain: an inlet brings water in"
                << exit(FatalError);
        }
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (const sphInlet* inlet = inletOf(fluid.patch[i]))
        {
            fluid.u[i] = inlet->U;
            fluid.uPrev[i] = inlet->U;
        }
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
        if (!inlet || fluid.halo[i] || !(inlet->distance(fluid.r[i]) > 0))
        {
            continue;
        }
        if (fluid.m[i] > 0)
        {
            crossed.append(i);
        }
        else
        {
            // Dry: back to the buffer's back, still dry
            fluid.r[i] -= inlet->depth*inlet->normal;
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
        fluid.patch[i] = sphParticles::inDomain;
    }
    nextId += nAll;
    return nAll;
}


void Foam::sphInflow::report(Ostream& os) const
{
    for (const sphInlet& inlet : inlets_)
    {
        os  << "Inlet " << inlet.name << ": U = " << inlet.U;
        if (inlet.kind == sphInlet::law::wettedFlowRate)
        {
            os  << ", surface at " << inlet.surface;
        }
        os  << nl;
    }
}
