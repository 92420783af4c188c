/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphKernels::wendlandC2

Description
    Wendland C2 kernel (Wendland 1995), support 2h, q = r/h:
        W = a_D (1 - q/2)^4 (2q + 1),   0 <= q <= 2,
    a_D = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_wendlandC2_H
#define sphKernels_wendlandC2_H

#include "sphKernelBase.H"

namespace Foam
{
namespace sphKernels
{

class wendlandC2
:
    public sphKernelBase<wendlandC2>
{
    const scalar invH_;
    const scalar aD_;

public:

    TypeName("wendlandC2");

    wendlandC2(const label nDims, const scalar h);

    // Branch-free, so that the vectorised pair loop can take them: t is
    // clipped to zero for q >= 2

    inline scalar value(const scalar r) const
    {
        const scalar q = r*invH_;
        const scalar t = max(1 - 0.5*q, scalar(0));
        const scalar t2 = t*t;
        return aD_*t2*t2*(2*q + 1);
    }

    //- (dW/dr)/r = -5 a_D (1 - q/2)^3/h^2
    inline scalar gradFactor(const scalar r) const
    {
        const scalar q = r*invH_;
        const scalar t = max(1 - 0.5*q, scalar(0));
        return -5*aD_*t*t*t*invH_*invH_;
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
