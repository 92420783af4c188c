/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphKernels::cubicSpline

Description
    Cubic spline kernel (Monaghan & Lattanzio 1985), support 2h, q = r/h:
        W = a_D (1 - 1.5 q^2 + 0.75 q^3)   0 <= q < 1
        W = a_D 0.25 (2 - q)^3             1 <= q < 2
    a_D = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D.

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_cubicSpline_H
#define sphKernels_cubicSpline_H

#include "sphKernelBase.H"

namespace Foam
{
namespace sphKernels
{

class cubicSpline
:
    public sphKernelBase<cubicSpline>
{
    const scalar invH_;
    const scalar aD_;
    //- a_D of the gradient: a_D, or a_D over the lattice sum
    //  (scaleGradient)
    scalar aDGrad_;

public:

    TypeName("cubicSpline");

    cubicSpline(const label nDims, const scalar h);

    // Branch-free: each piece is computed on every lane of the vectorised
    // pair loop (also its padding far away, so their arguments are clipped
    // to keep them finite) and then selected; zero for q >= 2. T is
    // double, or float in the pair loop.

    template<class T, class = ifFloating<T>>
    inline T value(const T r) const
    {
        const T q = r*T(invH_);
        const T qi = q < T(1) ? q : T(1);
        const T t1 = T(2) - q;
        const T t = t1 > T(0) ? t1 : T(0);
        const T outer = T(0.25)*T(aD_)*t*t*t;
        const T inner = T(aD_)*(T(1) - qi*qi*(T(1.5) - T(0.75)*qi));
        return q < T(1) ? inner : outer;
    }

    //- Scale the gradient (not W) by f
    virtual void scaleGradient(const scalar f)
    {
        aDGrad_ = f*aD_;
    }

    //- (dW/dr)/r
    template<class T, class = ifFloating<T>>
    inline T gradFactor(const T r) const
    {
        const T q = r*T(invH_);
        const T qi = q < T(1) ? q : T(1);
        const T invH2 = T(invH_)*T(invH_);
        const T t1 = T(2) - q;
        const T t = t1 > T(0) ? t1 : T(0);
        // 1 - qi + q is q where q >= 1, near 1 below (q = 0 on the
        // particle itself): a divisor without a select
        const T outer = T(-0.75)*T(aDGrad_)*t*t/(T(1) - qi + q)*invH2;
        const T inner = T(aDGrad_)*(T(-3) + T(2.25)*qi)*invH2;
        // (-0 from q >= 2, which adds nothing to any sum)
        return q < T(1) ? inner : outer;
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
