/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphTimeSchemes

Description
    The time schemes of docs/method.md, section 9, each taking one step of
    a sphSystem whose rates at the current state are given:
    - verletStep: Verlet (or its Euler step), one force evaluation;
    - symplecticStep: symplectic position Verlet, a predictor half step,
      a second force evaluation at the half step, a corrector.
    Both return the index of the first fluid particle whose new state is
    not finite or out of the density band, or -1.

SourceFiles
    sphTimeSchemes.C

\*---------------------------------------------------------------------------*/

#ifndef sphTimeSchemes_H
#define sphTimeSchemes_H

#include "sphSystem.H"
#include <functional>

namespace Foam
{
namespace sphTimeSchemes
{

label verletStep
(
    sphSystem& s,
    const sphRates& rates,
    const scalar dt,
    const bool euler
);

//- evaluateAt(t): the rates at time t of the predicted state into rates
//  (the walls placed at t, the state prepared)
label symplecticStep
(
    sphSystem& s,
    sphRates& rates,
    const scalar dt,
    const std::function<void(scalar)>& evaluateAt
);

} // End namespace sphTimeSchemes
} // End namespace Foam

#endif
