/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSampling.H"
#include "sphDecomposition.H"
#include "functionObjectTools.H"
#include "sphSystemObject.H"
#include "sphKernelTypes.H"
#include "sphPairWalk.H"
#include "sphPressureFit.H"

const Foam::sphSystem* Foam::sphSampling::find
(
    const objectRegistry& obr,
    const functionObject& fo,
    bool& warned
)
{
    const sphSystemObject* obj =
        obr.findObject<sphSystemObject>(sphSystemObject::typeName);
    if (!obj)
    {
        if (!warned)
        {
            Info<< fo.type() << ' ' << fo.name() << ": no SPH particles in"
                << " this run; inactive" << endl;
            warned = true;
        }
        return nullptr;
    }
    return &obj->system();
}


const Foam::sphParticleCount& Foam::sphSampling::count
(
    const objectRegistry& obr
)
{
    return obr.lookupObject<sphSystemObject>(sphSystemObject::typeName)
        .count();
}


Foam::sphSampling::sample Foam::sphSampling::interpolate
(
    const sphSystem& s,
    const point& x
)
{
    const scalar supp2 = sqr(s.kernel->support());
    const label celli = s.fluidCells.cellIndex(x);

    scalar sumF = 0;
    scalar sumB = 0;
    scalar p = 0;
    scalar rho = 0;
    vector U(Zero);

    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            forPairsWithin
            (
                s.fluidCells, celli, x, s.fluid.r.cdata(), supp2,
                [&](const label j, const vector&, const scalar r2)
                {
                    const scalar vw =
                        s.fluid.m[j]/s.fluid.rho[j]*K.value(std::sqrt(r2));
                    sumF += vw;
                    p += vw*s.fluid.p[j];
                    U += vw*s.fluid.u[j];
                    rho += vw*s.fluid.rho[j];
                }
            );
            forPairsWithin
            (
                s.boundaryCells, celli, x, s.boundary.r.cdata(), supp2,
                [&](const label j, const vector&, const scalar r2)
                {
                    sumB +=
                        s.boundary.m[j]/s.boundary.rho[j]
                       *K.value(std::sqrt(r2));
                }
            );
        }
    );

    const scalar domain = max(1 - sumB, scalar(0.25));
    const scalar norm = max(sumF, 0.5*domain);
    sample v{min(scalar(1), sumF/domain), p/norm, U/norm, rho/norm};

    // On a wall: the fluid pressure fitted to first order and taken at the
    // wall; where too little fluid reaches the point for a fit (the gap of
    // plain dynamic boundaries, a corner) the kernel-normalised sum stays
    if (sumB > 0.1)
    {
        const sphLinearFit::result fit = sphPressureFit::at(s, x);
        if (fit.type != sphLinearFit::kind::dry)
        {
            v.p = fit.value;
        }
    }
    return v;
}


bool Foam::sphSampling::evaluates(const sphSystem& s, const point& x)
{
    return
        !s.decomposition
     || s.decomposition->owner(x) == Pstream::myProcNo();
}


Foam::scalarField Foam::sphSampling::pack(const UList<sample>& values)
{
    scalarField packed(sampleWidth*values.size());
    forAll(values, i)
    {
        const sample& v = values[i];
        const scalar items[sampleWidth] =
            {v.waterFraction, v.p, v.U.x(), v.U.y(), v.U.z(), v.rho};
        for (label k = 0; k < sampleWidth; ++k)
        {
            packed[sampleWidth*i + k] = items[k];
        }
    }
    return packed;
}


Foam::sphSampling::sample Foam::sphSampling::unpack
(
    const scalarField& packed,
    const label i
)
{
    const scalar* v = &packed[sampleWidth*i];
    return sample{v[0], v[1], vector(v[2], v[3], v[4]), v[5]};
}


void Foam::sphSampling::share(List<sample>& values)
{
    if (!Pstream::parRun())
    {
        return;
    }
    scalarField packed(pack(values));
    functionObjectTools::sumOverRanks(packed);
    forAll(values, i)
    {
        values[i] = unpack(packed, i);
    }
}
