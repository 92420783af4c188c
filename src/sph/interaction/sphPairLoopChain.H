/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    The definition of sphInteraction::fluidRatesFor (sphPairLoop.H): the
    chain that settles one term per link, each link asking its model for
    the term's policy and handing it on with those before it, ending in the
    pair loop fluidRates with the whole option set (pairTerms). Included
    only by the instantiating files of pairLoop/.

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

//- The last link: shifting (a slot: its sums would cost a run without it
//  about 15 %), with XSPH summed always (xsphEpsilon 0 switches it off, to
//  the bit, at no measurable cost), and the pair loop with the whole set
template<label Dims, class... Terms>
void withTransport(const sphSystem& s, sphRates& rates, const Terms&... terms)
{
    const sphPair::xsphVelocity xsph(s.models.xsph.pairTerm());
    const shiftingModel& model = s.models.shifting;
    if (model.active())
    {
        typedef pairTerms
        <
            Terms..., sphPair::xsphVelocity, sphPair::particleShifting
        > set;
        fluidRates<set, Dims>
        (
            s, set{terms..., xsph, model.pairTerm(s.h, s.nDims)}, rates
        );
    }
    else
    {
        typedef pairTerms
        <
            Terms..., sphPair::xsphVelocity, sphPair::noShifting
        > set;
        fluidRates<set, Dims>
        (
            s, set{terms..., xsph, sphPair::noShifting()}, rates
        );
    }
}


template<label Dims, class... Terms>
void withGradient(const sphSystem& s, sphRates& rates, const Terms&... terms)
{
    const kernelCorrectionModel& model = s.models.kernelCorrection;
    if (model.active())
    {
        withTransport<Dims>(s, rates, terms..., model.pairTerm(s.Linv.cdata()));
    }
    else
    {
        withTransport<Dims>(s, rates, terms..., sphPair::plainGradient());
    }
}


template<label Dims, class... Terms>
void withDiffusion(const sphSystem& s, sphRates& rates, const Terms&... terms)
{
    const densityDiffusionModel& model = s.models.diffusion;
    const scalar c0 = s.eos.c0();
    const scalar* invBp = s.invBp.cdata();
    switch (model.type)
    {
        case densityDiffusionModel::model::molteni:
        {
            withGradient<Dims>
            (
                s, rates, terms...,
                model.pairTerm<sphPair::molteniDiffusion>(s.h, c0, invBp)
            );
            break;
        }
        case densityDiffusionModel::model::fourtakas:
        {
            withGradient<Dims>
            (
                s, rates, terms...,
                model.fourtakasTerm
                (
                    s.h, c0, invBp, s.eos.rho0()*s.g, s.params.gamma
                )
            );
            break;
        }
        case densityDiffusionModel::model::none:
        {
            withGradient<Dims>(s, rates, terms..., sphPair::noDiffusion());
            break;
        }
    }
}


template<label Dims, class... Terms>
void withViscosity(const sphSystem& s, sphRates& rates, const Terms&... terms)
{
    const viscosityModel& model = s.models.viscosity;
    if (model.type == viscosityModel::model::laminar && model.sps)
    {
        sphSpsStress::update(s, rates.spsStress);
        sphPairArrays& PF = rates.fluidArrays;
        PF.setStress(rates.spsStress);
        const sphPair::spsStress<pairScalar> stress
        {{
            PF.tau[0].cdata(), PF.tau[1].cdata(), PF.tau[2].cdata(),
            PF.tau[3].cdata(), PF.tau[4].cdata(), PF.tau[5].cdata()
        }};
        withDiffusion<Dims>
        (
            s, rates, terms..., model.laminarTerm(s.h), stress
        );
    }
    else if (model.type == viscosityModel::model::laminar)
    {
        withDiffusion<Dims>
        (
            s, rates, terms..., model.laminarTerm(s.h), sphPair::noStress()
        );
    }
    else
    {
        withDiffusion<Dims>
        (
            s, rates, terms..., model.artificialTerm(s.h),
            sphPair::noStress()
        );
    }
}


template<class Kernel, label Dims>
void fluidRatesFor(const sphSystem& s, const Kernel& K, sphRates& rates)
{
    if (s.models.momentum.type == momentumForm::form::symmetric)
    {
        withViscosity<Dims>(s, rates, K, sphPair::symmetricPressure());
    }
    else
    {
        withViscosity<Dims>(s, rates, K, sphPair::asymmetricPressure());
    }
}

} // End namespace sphInteraction
} // End namespace Foam

#endif
