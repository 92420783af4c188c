/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphInteraction.H"
#include "sphFluidRates.H"
#include "sphFluidNeighbours.H"
#include "sphKernelTypes.H"
#include "sphSpsStress.H"
#include "ListOps.H"

namespace Foam
{
namespace sphInteraction
{

// The chain that settles one model per link, ending in fluidRates

template
<
    class Kernel, class Pressure, class Viscosity, class Diffusion,
    bool Xsph, bool Corrected, label Dims
>
void withShifting
(
    const sphSystem& s, const Kernel& K, const Viscosity& visc,
    const Diffusion& diff, sphRates& rates
)
{
    if (s.models.shifting.active())
        fluidRates
        <
            Kernel, Pressure, Viscosity, Diffusion, Xsph, Corrected, Dims, true
        >(s, K, visc, diff, rates);
    else
        fluidRates
        <
            Kernel, Pressure, Viscosity, Diffusion, Xsph, Corrected, Dims, false
        >(s, K, visc, diff, rates);
}


template
<
    class Kernel, class Pressure, class Viscosity, class Diffusion,
    bool Xsph, bool Corrected
>
void withDims
(
    const sphSystem& s, const Kernel& K, const Viscosity& visc,
    const Diffusion& diff, sphRates& rates
)
{
    // A 2D case with any other empty direction takes the 3D loop
    if (s.nDims == 2 && s.emptyDir == 2)
        withShifting<Kernel, Pressure, Viscosity, Diffusion, Xsph, Corrected, 2>
            (s, K, visc, diff, rates);
    else
        withShifting<Kernel, Pressure, Viscosity, Diffusion, Xsph, Corrected, 3>
            (s, K, visc, diff, rates);
}


template<class Kernel, class Pressure, class Viscosity, class Diffusion>
void withSwitches
(
    const sphSystem& s, const Kernel& K, const Viscosity& visc,
    const Diffusion& diff, sphRates& rates
)
{
    const bool xsph = s.models.xsphEpsilon > 0;
    const bool kgc = s.models.kernelCorrection.active();
    if (xsph && kgc)
        withDims<Kernel, Pressure, Viscosity, Diffusion, true, true>
            (s, K, visc, diff, rates);
    else if (xsph)
        withDims<Kernel, Pressure, Viscosity, Diffusion, true, false>
            (s, K, visc, diff, rates);
    else if (kgc)
        withDims<Kernel, Pressure, Viscosity, Diffusion, false, true>
            (s, K, visc, diff, rates);
    else
        withDims<Kernel, Pressure, Viscosity, Diffusion, false, false>
            (s, K, visc, diff, rates);
}


template<class Kernel, class Pressure, class Viscosity>
void withDiffusion
(
    const sphSystem& s, const Kernel& K, const Viscosity& visc,
    sphRates& rates
)
{
    const densityDiffusionModel& model = s.models.diffusion;
    const scalar coef = 2*model.delta*s.h*s.eos.c0();
    const scalar eta2 = 0.01*s.h*s.h;
    switch (model.type)
    {
        case densityDiffusionModel::model::molteni:
        {
            const sphPair::molteniDiffusion diff{coef, eta2};
            withSwitches<Kernel, Pressure>(s, K, visc, diff, rates);
            break;
        }
        case densityDiffusionModel::model::fourtakas:
        {
            sphPair::fourtakasDiffusion diff;
            diff.coef = coef;
            diff.eta2 = eta2;
            const vector rho0g = s.eos.rho0()*s.g;
            diff.rho0gx = rho0g.x();
            diff.rho0gy = rho0g.y();
            diff.rho0gz = rho0g.z();
            diff.setSeries(s.params.gamma);
            withSwitches<Kernel, Pressure>(s, K, visc, diff, rates);
            break;
        }
        case densityDiffusionModel::model::none:
        {
            withSwitches<Kernel, Pressure>
            (
                s, K, visc, sphPair::noDiffusion(), rates
            );
            break;
        }
    }
}


template<class Kernel, class Pressure>
void withViscosity(const sphSystem& s, const Kernel& K, sphRates& rates)
{
    const viscosityModel& model = s.models.viscosity;
    const scalar eta2 = 0.01*s.h*s.h;
    if (model.type == viscosityModel::model::laminar && model.sps)
    {
        sphSpsStress::update(s, rates.spsStress);
        rates.fluidArrays.setStress(rates.spsStress);
        const sphPair::laminarSpsViscosity visc
        {
            {4*model.nu, s.h, eta2}
        };
        withDiffusion<Kernel, Pressure>(s, K, visc, rates);
    }
    else if (model.type == viscosityModel::model::laminar)
    {
        const sphPair::laminarViscosity visc{4*model.nu, s.h, eta2};
        withDiffusion<Kernel, Pressure>(s, K, visc, rates);
    }
    else
    {
        const sphPair::artificialViscosity visc{model.alpha, s.h, eta2};
        withDiffusion<Kernel, Pressure>(s, K, visc, rates);
    }
}


} // End namespace sphInteraction
} // End namespace Foam


void Foam::sphInteraction::computeRates(const sphSystem& s, sphRates& rates)
{
    const point& origin = s.fluidCells.origin();
    rates.fluidArrays.set(s.fluid, s.eos.rho0(), origin);
    rates.boundaryArrays.set(s.boundary, s.eos.rho0(), origin);
    rates.boundaryArrays.setWallVelocity(s.boundary);
    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            using Kernel = std::decay_t<decltype(K)>;
            if (s.models.momentum.type == momentumForm::form::symmetric)
            {
                withViscosity<Kernel, sphPair::symmetricPressure>(s, K, rates);
            }
            else
            {
                withViscosity<Kernel, sphPair::asymmetricPressure>(s, K, rates);
            }
        }
    );
    s.models.boundary->densityRates(s, rates);
}


Foam::string Foam::sphInteraction::pairLoopBuild()
{
    #if defined(__AVX512F__)
    const char* isa = "AVX-512";
    #elif defined(__AVX2__)
    const char* isa = "AVX2";
    #elif defined(__AVX__)
    const char* isa = "AVX";
    #elif defined(__SSE2__)
    const char* isa = "SSE2";
    #else
    const char* isa = "no vector extension named";
    #endif
    return
        string(sizeof(pairScalar) == sizeof(float) ? "single" : "double")
      + " precision, " + Foam::name(sphPairArrays::lanes) + " lanes, "
      + isa;
}


void Foam::sphInteraction::kernelSums
(
    const sphSystem& s,
    scalarField& sumW,
    vectorField& sumGradW,
    tensorField& sumMoment,
    scalarField& nNeighbours
)
{
    const sphParticles& F = s.fluid;
    const label nF = F.size();

    sumW.setSize(nF);
    sumGradW.setSize(nF);
    sumMoment.setSize(nF);
    nNeighbours.setSize(nF);

    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            const scalar supp2 = sqr(2*s.h);

            #pragma omp parallel for schedule(static)
            for (label i = 0; i < nF; ++i)
            {
                scalar w = 0;
                vector gw(Zero);
                tensor mom(Zero);
                scalar nn = 0;

                forFluidNeighbours
                (
                    s, i, supp2,
                    [&]
                    (
                        const sphParticles& P, const label j, const vector& d,
                        const scalar r2
                    )
                    {
                        const scalar Vj = P.m[j]/P.rho[j];
                        const scalar r = std::sqrt(r2);
                        w += Vj*K.value(r);
                        const vector grad = K.gradFactor(r)*d;
                        gw += Vj*grad;
                        mom += Vj*((-d)*grad);
                        if (r2 > 0) nn += 1;
                    }
                );

                sumW[i] = w;
                sumGradW[i] = gw;
                sumMoment[i] = mom;
                nNeighbours[i] = nn;
            }
        }
    );
}
