/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphKernelGradientCorrection

Description
    Kernel gradient correction of the source paper (its E36; Bonet & Lok
    1999), entry `kernelGradientCorrection` (docs/method.md, section 5a):
    each fluid particle's renormalisation matrix
        L_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij
    over its fluid and boundary neighbours is inverted (in 2D in closed
    form, in 3D by its cofactors, its eigenvalues by Eigen's closed form),
    and the pair loop uses L_i^-1 grad_i W_ij in place of
    grad_i W_ij, so that the gradient of any linear field is exact.
        on:       every particle (the paper's), except where L_i is
                  ill-conditioned (smallest/largest eigenvalue below 0.05)
        interior: only where the support is full: the correction is
                  blended in as the smallest eigenvalue of L_i rises from
                  0.8 to 0.95 (near a free surface it is about 0.5), so the
                  free-surface particles keep the plain gradient (the
                  eigenvalue as the free-surface indicator of Marrone et
                  al. 2010)
        off

SourceFiles
    sphKernelGradientCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernelGradientCorrection_H
#define sphKernelGradientCorrection_H

#include "sphSystem.H"

namespace Foam
{
namespace sphKernelGradientCorrection
{

//- interior: no correction below this smallest eigenvalue of L_i ...
constexpr scalar interiorFrom = 0.8;

//- ... full correction above this one
constexpr scalar interiorFull = 0.95;

//- on: no correction where lambda_min/lambda_max is below this
constexpr scalar minRatio = 0.05;

//- L_i^-1 of every fluid particle of s into Linv (sized)
void update(const sphSystem& s, tensorField& Linv);

} // End namespace sphKernelGradientCorrection
} // End namespace Foam

#endif
