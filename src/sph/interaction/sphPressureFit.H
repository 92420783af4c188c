/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphPressureFit

Description
    The fluid pressure at a point fitted to first order from the fluid
    particles within a support of it (sphLinearFit, docs/method.md section
    7a): the modified dynamic boundaries' ghost nodes and the sampling
    function objects. A dry point (sum V W < minKernelSum) gives the dry
    result, an ill-conditioned fit (reciprocal condition number below
    minRcond) the Shepard average.

SourceFiles
    sphPressureFit.C

\*---------------------------------------------------------------------------*/

#ifndef sphPressureFit_H
#define sphPressureFit_H

#include "sphSystem.H"
#include "sphLinearFit.H"
#include "sphPairWalk.H"

namespace Foam
{
namespace sphPressureFit
{

//- Below this kernel sum a fit point is dry
constexpr scalar minKernelSum = 0.01;

//- Below this reciprocal condition number the fit falls back to Shepard
constexpr scalar minRcond = 1e-3;

//- The fit at x with kernel K; if shepardU is given, the Shepard average
//  of the fluid velocity there (zero at a dry point)
template<class Kernel>
sphLinearFit::result fit
(
    const sphSystem& s,
    const Kernel& K,
    const point& x,
    vector* shepardU = nullptr
)
{
    const sphParticles& F = s.fluid;
    const scalar supp2 = sqr(2*s.h);
    sphLinearFit f(s.h, s.emptyDir);
    vector sumU(Zero);
    forPairsWithin
    (
        s.fluidCells, s.fluidCells.cellIndex(x), x, F.r.cdata(), supp2,
        [&](const label j, const vector& d, const scalar r2)
        {
            const scalar VW = F.m[j]/F.rho[j]*K.value(std::sqrt(r2));
            f.add(-d, VW, F.p[j]);
            if (shepardU)
            {
                sumU += VW*F.u[j];
            }
        }
    );
    const sphLinearFit::result r = f.solve(minKernelSum, minRcond, 0);
    if (shepardU)
    {
        *shepardU =
            r.type == sphLinearFit::kind::dry ? Zero : sumU/f.sumW();
    }
    return r;
}

//- The fit at x with the system's kernel
sphLinearFit::result at(const sphSystem& s, const point& x);

} // End namespace sphPressureFit
} // End namespace Foam

#endif
