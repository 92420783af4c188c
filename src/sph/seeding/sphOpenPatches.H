/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphOpenPatches

Description
    The open patches of a case (of type patch and not walls, see
    sphWallPatches) as sphFoam reads them from the U conditions of the
    case's first time folder: water leaves through them freely (the
    particles that cross them go out of the domain), which is what
    interFoam's outflow conditions mean (outflowConditions). A planar patch
    whose U condition brings water in with a uniform velocity (fixedValue,
    surfaceNormalFixedValue, uniformFixedValue with a Function1 in time) or
    a flow rate (flowRateInletVelocity, variableHeightFlowRateInletVelocity)
    is an inlet (sphInflow). Any other condition that brings water in (a
    wave maker's waveVelocity, a non-uniform profile, ...) or that sphFoam
    cannot read stops the run with an error naming the patch, the file and
    the condition, so that an inlet is never silently a sink.

SourceFiles
    sphOpenPatches.C

\*---------------------------------------------------------------------------*/

#ifndef sphOpenPatches_H
#define sphOpenPatches_H

#include "polyMesh.H"
#include "boolList.H"
#include "volFieldsFwd.H"
#include "sphInflow.H"

namespace Foam
{
namespace sphOpenPatches
{

//- The U conditions of an open patch through which water leaves freely
extern const wordList outflowConditions;

//- The U conditions that bring water in
extern const wordList inflowConditions;

//- Check every open patch (wall: sphWallPatches::select; alpha: the
//  water at the start, or nullptr) and return the inlets, each with a
//  buffer depth deep. Stops on an inlet's bad input (a velocity out of the
//  domain, a flow rate through no area, no water beside it at the start),
//  on an inlet sphFoam cannot run and on a condition it cannot read
List<sphInlet> check
(
    const polyMesh& mesh,
    const boolList& wall,
    const volScalarField* alpha,
    const scalar depth
);

} // End namespace sphOpenPatches
} // End namespace Foam

#endif
