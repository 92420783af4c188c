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

public:

    TypeName("cubicSpline");

    cubicSpline(const label nDims, const scalar h);

    // Branch-free (selects, not jumps), so that the vectorised pair loop
    // can take them; zero for q >= 2

    inline scalar value(const scalar r) const
    {
        const scalar q = r*invH_;
        const scalar t = 2 - q;
        const scalar outer = 0.25*aD_*t*t*t;
        const scalar inner = aD_*(1 - q*q*(1.5 - 0.75*q));
        return q < 1 ? inner : (q < 2 ? outer : 0);
    }

    //- (dW/dr)/r
    inline scalar gradFactor(const scalar r) const
    {
        const scalar q = r*invH_;
        const scalar invH2 = invH_*invH_;
        const scalar t = 2 - q;
        // q >= 1 in the outer branch, so the division is safe where used
        const scalar outer = -0.75*aD_*t*t/(q < 1 ? 1 : q)*invH2;
        const scalar inner = aD_*(-3 + 2.25*q)*invH2;
        return q < 1 ? inner : (q < 2 ? outer : 0);
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
