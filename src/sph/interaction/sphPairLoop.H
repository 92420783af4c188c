/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    fluidRatesFor<Kernel, Dims>: the fluid particles' rates with the kernel
    type Kernel in Dims dimensions, the run-time choice of every other
    model (momentum form, viscosity, density diffusion, XSPH, the kernel
    gradient correction, shifting) turned into the template arguments of
    the pair loop (sphFluidRates.H) once per call.

    Declared here and defined in sphPairLoopChain.H, which only the files
    of pairLoop/ include: each instantiates it for one kernel and
    dimension, so that the pair loop's instantiations build in four
    translation units side by side (wmake -j) instead of one.

\*---------------------------------------------------------------------------*/

#ifndef sphPairLoop_H
#define sphPairLoop_H

#include "sphSystem.H"

namespace Foam
{
namespace sphInteraction
{

template<class Kernel, label Dims>
void fluidRatesFor(const sphSystem& s, const Kernel& K, sphRates& rates);

} // End namespace sphInteraction
} // End namespace Foam

#endif
