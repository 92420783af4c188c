/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphPressureFit.H"
#include "sphKernelTypes.H"


Foam::sphLinearFit::result Foam::sphPressureFit::at
(
    const sphSystem& s,
    const point& x
)
{
    return withKernel
    (
        s.kernel(),
        [&](const auto& K) { return fit(s, K, x); }
    );
}
