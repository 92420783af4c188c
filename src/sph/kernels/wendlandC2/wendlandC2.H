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
    //- a_D of the gradient: a_D, or a_D over the lattice sum
    //  (scaleGradient)
    scalar aDGrad_;

public:

    TypeName("wendlandC2");

    wendlandC2(const label nDims, const scalar h);

    // Branch-free, so that the vectorised pair loop can take them: t is
    // clipped to zero for q >= 2. T is double, or float in the pair loop.

    template<class T, class = ifFloating<T>>
    inline T value(const T r) const
    {
        const T q = r*T(invH_);
        const T t1 = T(1) - T(0.5)*q;
        const T t = t1 > T(0) ? t1 : T(0);
        const T t2 = t*t;
        return T(aD_)*t2*t2*(T(2)*q + T(1));
    }

    //- Scale the gradient (not W) by f
    virtual void scaleGradient(const scalar f)
    {
        aDGrad_ = f*aD_;
    }

    //- (dW/dr)/r = -5 a_D (1 - q/2)^3/h^2
    template<class T, class = ifFloating<T>>
    inline T gradFactor(const T r) const
    {
        const T q = r*T(invH_);
        const T t1 = T(1) - T(0.5)*q;
        const T t = t1 > T(0) ? t1 : T(0);
        return T(-5)*T(aDGrad_)*t*t*t*T(invH_)*T(invH_);
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
