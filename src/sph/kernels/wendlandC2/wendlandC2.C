/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "wendlandC2.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

using Foam::constant::mathematical::pi;

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(wendlandC2, 0);
    addToRunTimeSelectionTable(sphKernel, wendlandC2, dimensions);
}
}

Foam::sphKernels::wendlandC2::wendlandC2(const label nDims, const scalar h)
:
    sphKernelBase<wendlandC2>(nDims, h),
    invH_(1/h),
    aD_(normalisation(nDims, h, 7/(4*pi), 21/(16*pi))),
    aDGrad_(aD_)
{}
