/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    sphInteraction::pairTerms: the option set of one instantiation of the
    pair loop (sphFluidRates.H), one policy object per term, each built by
    its model (models/): the kernel, the pressure term (momentumForm), the
    viscosity and the stress (viscosityModel), the density diffusion
    (densityDiffusionModel), the kernel's gradient (kernelCorrectionModel),
    XSPH (xsphModel) and shifting (shiftingModel). A term switched off by
    a choice of member (no diffusion, the plain gradient, no shifting) is a policy whose
    members do nothing, so the compiler removes it; a term switched off by
    a zero coefficient (XSPH) is summed with it, which gives the bits of the
    run without it: such a switch is no instantiation, so that an on/off
    term does not double the build (docs/architecture.md; shifting, whose
    sums would cost a run without it about 15 %, stays a choice).

    Each policy brings its own per-particle state (particle<T>: what it
    reads of particle i, loaded once), its own partial sums (sums<T, L>:
    one per lane) and its own last step (the diffusion's diagonal, the XSPH
    velocity, the shift); the pair loop only calls them in order.

\*---------------------------------------------------------------------------*/

#ifndef sphPairTerms_H
#define sphPairTerms_H

#include "sphPairArrays.H"

namespace Foam
{
namespace sphInteraction
{

template
<
    class Kernel,
    class Pressure,
    class Viscosity,
    class Stress,
    class Diffusion,
    class Gradient,
    class Xsph,
    class Shifting
>
struct pairTerms
{
    typedef pairScalar T;
    typedef Viscosity viscosityType;
    typedef Diffusion diffusionType;

    Kernel K;
    Pressure pressure;
    Viscosity visc;
    Stress stress;
    Diffusion diff;
    Gradient grad;
    Xsph xsph;
    Shifting shift;

    //- What the pair loop reads of particle i
    struct particle
    {
        T x, y, z, ux, uy, uz;
        T rho, rhoMinusRho0, p, pOverRho2, c;
        typename Stress::template particle<T> stress;
        typename Diffusion::template particle<T> diff;
        typename Gradient::template particle<T> grad;
    };

    //- Partial sums of particle i, one per lane: the acceleration, the
    //  density rate and the viscous signal, then the terms' own
    template<label L>
    struct sums
    {
        T ax[L] = {}, ay[L] = {}, az[L] = {};
        T drho[L] = {}, maxMu[L] = {};
        typename Diffusion::template sums<T, L> diff;
        typename Xsph::template sums<T, L> xsph;
        typename Shifting::template sums<T, L> shift;
    };

    //- Particle i of the pair arrays P
    particle load(const sphPairArrays& P, const label i) const
    {
        particle I;
        I.x = P.x[i];
        I.y = P.y[i];
        I.z = P.z[i];
        I.ux = P.ux[i];
        I.uy = P.uy[i];
        I.uz = P.uz[i];
        I.rho = P.rho[i];
        I.rhoMinusRho0 = P.rhoMinusRho0[i];
        I.p = P.p[i];
        I.pOverRho2 = P.pOverRho2[i];
        I.c = P.c[i];
        I.stress = stress.template load<T>(i);
        I.diff = diff.template load<T>(i);
        I.grad = grad.template load<T>(i);
        return I;
    }
};

} // End namespace sphInteraction
} // End namespace Foam

#endif
