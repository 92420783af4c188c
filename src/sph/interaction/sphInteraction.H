/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphInteraction

Description
    The particle interactions of a sphSystem. computeRates turns the
    run-time model choice (kernel, momentum form, viscosity, density
    diffusion, XSPH, kernel gradient correction) into the template
    arguments of the one pair loop (sphFluidRates.H), once per call, then
    asks the boundary treatment for the boundary particles' density rates.

SourceFiles
    sphInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef sphInteraction_H
#define sphInteraction_H

#include "sphSystem.H"

namespace Foam
{
namespace sphInteraction
{

//- Rates of every particle and the time-step limits (rates sized)
void computeRates(const sphSystem& s, sphRates& rates);

//- What the pair loop was built for: its precision, lanes per block and
//  the widest vector instructions the compiler was allowed (the build's
//  -march), for the performance report
string pairLoopBuild();

//- Kernel sums of each fluid particle over all particles: sum V_j W_ij,
//  sum V_j grad W_ij and sum V_j (r_j - r_i) (x) grad_i W_ij (the discrete
//  consistency conditions of docs/method.md, section 2), and the number of
//  neighbours
void kernelSums
(
    const sphSystem& s,
    scalarField& sumW,
    vectorField& sumGradW,
    tensorField& sumMoment,
    scalarField& nNeighbours
);

} // End namespace sphInteraction
} // End namespace Foam

#endif
