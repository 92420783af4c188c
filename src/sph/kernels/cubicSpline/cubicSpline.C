/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "cubicSpline.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

using Foam::constant::mathematical::pi;

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(cubicSpline, 0);
    addToRunTimeSelectionTable(sphKernel, cubicSpline, dimensions);
}
}

Foam::sphKernels::cubicSpline::cubicSpline(const label nDims, const scalar h)
:
    sphKernelBase<cubicSpline>(nDims, h),
    invH_(1/h),
    aD_(normalisation(nDims, h, 10/(7*pi), 1/pi)),
    aDGrad_(aD_)
{}
