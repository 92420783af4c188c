/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    The definition of sphInteraction::fluidRatesFor (sphPairLoop.H): the
    chain that settles one model per link, ending in the pair loop
    fluidRates. Included only by the instantiating files of pairLoop/.

\*---------------------------------------------------------------------------*/

#ifndef sphPairLoopChain_H
#define sphPairLoopChain_H

#include "sphPairLoop.H"
#include "sphFluidRates.H"
#include "sphSpsStress.H"

namespace Foam
{
namespace sphInteraction
{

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
    class Kernel, label Dims, class Pressure, class Viscosity, class Diffusion
>
void withSwitches
(
    const sphSystem& s, const Kernel& K, const Viscosity& visc,
    const Diffusion& diff, sphRates& rates
)
{
    const bool xsph = s.models.xsphEpsilon > 0;
    const bool kgc = s.models.kernelCorrection.active();
    if (xsph && kgc)
        withShifting<Kernel, Pressure, Viscosity, Diffusion, true, true, Dims>
            (s, K, visc, diff, rates);
    else if (xsph)
        withShifting<Kernel, Pressure, Viscosity, Diffusion, true, false, Dims>
            (s, K, visc, diff, rates);
    else if (kgc)
        withShifting<Kernel, Pressure, Viscosity, Diffusion, false, true, Dims>
            (s, K, visc, diff, rates);
    else
        withShifting<Kernel, Pressure, Viscosity, Diffusion, false, false, Dims>
            (s, K, visc, diff, rates);
}


template<class Kernel, label Dims, class Pressure, class Viscosity>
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
            withSwitches<Kernel, Dims, Pressure>(s, K, visc, diff, rates);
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
            withSwitches<Kernel, Dims, Pressure>(s, K, visc, diff, rates);
            break;
        }
        case densityDiffusionModel::model::none:
        {
            withSwitches<Kernel, Dims, Pressure>
            (
                s, K, visc, sphPair::noDiffusion(), rates
            );
            break;
        }
    }
}


template<class Kernel, label Dims, class Pressure>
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
        withDiffusion<Kernel, Dims, Pressure>(s, K, visc, rates);
    }
    else if (model.type == viscosityModel::model::laminar)
    {
        const sphPair::laminarViscosity visc{4*model.nu, s.h, eta2};
        withDiffusion<Kernel, Dims, Pressure>(s, K, visc, rates);
    }
    else
    {
        const sphPair::artificialViscosity visc{model.alpha, s.h, eta2};
        withDiffusion<Kernel, Dims, Pressure>(s, K, visc, rates);
    }
}


template<class Kernel, label Dims>
void fluidRatesFor(const sphSystem& s, const Kernel& K, sphRates& rates)
{
    if (s.models.momentum.type == momentumForm::form::symmetric)
    {
        withViscosity<Kernel, Dims, sphPair::symmetricPressure>(s, K, rates);
    }
    else
    {
        withViscosity<Kernel, Dims, sphPair::asymmetricPressure>(s, K, rates);
    }
}

} // End namespace sphInteraction
} // End namespace Foam

#endif
