/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphStep

Description
    The operations of a step on an sphSystem, in their order: the walls
    placed at a time (their motion, and in parallel the boundary particles'
    owners), the particles exchanged between ranks and sorted, the
    boundary treatment's update and the pressures, the gradient correction,
    the rates, the selected time scheme and density filter. The system
    (system/) holds the state; these are the layer above the operations
    they call (docs/architecture.md).

SourceFiles
    sphStep.C

\*---------------------------------------------------------------------------*/

#ifndef sphStep_H
#define sphStep_H

#include "sphSystem.H"

namespace Foam
{
namespace sphStep
{

//- After the system's construction: the walls placed at its wallTime, in
//  parallel the boundary particles shared out, the boundary's cells, and
//  prepare()
void start(sphSystem& s);

//- Place the moving walls' particles at time t (nothing if the walls
//  stand still); sorted in the next prepare()
void placeWalls(sphSystem& s, const scalar t);

//- Derive p, p/rho^2 and c of all particles from their densities; the
//  boundary treatment's update first (mdbc: the boundary densities from
//  the fluid)
void updatePressure(sphSystem& s);

//- Exchange between ranks, sort, update the pressures, and what the rates
//  need beforehand (the kernel gradient correction)
void prepare(sphSystem& s);

//- Rates at the current state (prepare() first)
void computeRates(const sphSystem& s, sphRates& rates);

//- Take step number stepIndex of size dt with the selected time scheme,
//  rates holding the rates of the current (prepared) state; the state is
//  prepared afterwards only if the scheme needed a second evaluation
//  (with the walls placed at its time). Returns the index of the first
//  fluid particle whose new state is not finite or whose density left the
//  allowed band, else -1.
label step
(
    sphSystem& s,
    sphRates& rates,
    const scalar dt,
    const label stepIndex
);

//- The selected density filter (prepare() first), the state prepared
//  again
void filterDensity(sphSystem& s);

} // End namespace sphStep
} // End namespace Foam

#endif
