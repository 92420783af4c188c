/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphModifiedBoundary

Description
    Modified dynamic boundary particles (English et al. 2021), entry
    `boundary mdbc;` (docs/method.md, section 7a). Each boundary particle b
    knows the nearest point w_b of the mesh's wall faces (from seeding);
    its ghost node x_b = 2 w_b - r_b lies in the fluid, mirrored through
    the wall. Every step, the pressure at x_b is fitted to first order from
    the fluid particles around it (sphLinearFit) and extrapolated to r_b:
        p_b = p(x_b) + grad p(x_b) . (r_b - x_b),
    which is exact for a linear (hydrostatic) pressure field, and
    rho_b = max(rho(p_b), rho0) by the equation of state. A dry ghost node
    (sum V W < 0.1) gives rho0; an ill-conditioned fit the Shepard average
    of the fluid pressure.

SourceFiles
    sphModifiedBoundary.C

\*---------------------------------------------------------------------------*/

#ifndef sphModifiedBoundary_H
#define sphModifiedBoundary_H

#include "sphSystem.H"
#include "sphLinearFit.H"

namespace Foam
{
namespace sphModifiedBoundary
{

//- Below this kernel sum a fit point is dry
constexpr scalar minKernelSum = 0.01;

//- Below this reciprocal condition number the fit falls back to Shepard
constexpr scalar minRcond = 1e-3;

//- The first-order fit of the fluid pressure at point x
sphLinearFit::result fitPressure(const sphSystem& s, const point& x);

//- The boundary particles' densities from their ghost nodes
void updateDensity(sphSystem& s);

} // End namespace sphModifiedBoundary
} // End namespace Foam

#endif
