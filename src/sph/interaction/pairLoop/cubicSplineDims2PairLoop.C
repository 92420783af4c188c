/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    The pair loop's instantiations for the cubicSpline kernel in 2D.

\*---------------------------------------------------------------------------*/

#include "sphPairLoopChain.H"
#include "cubicSpline.H"

template void Foam::sphInteraction::fluidRatesFor
<
    Foam::sphKernels::cubicSpline,
    2
>
(
    const Foam::sphSystem&,
    const Foam::sphKernels::cubicSpline&,
    Foam::sphRates&
);
