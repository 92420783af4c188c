/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    The pair loop's instantiations for the wendlandC2 kernel in 2D.

\*---------------------------------------------------------------------------*/

#include "sphPairLoopChain.H"
#include "wendlandC2.H"

template void Foam::sphInteraction::fluidRatesFor
<
    Foam::sphKernels::wendlandC2,
    2
>
(
    const Foam::sphSystem&,
    const Foam::sphKernels::wendlandC2&,
    Foam::sphRates&
);
