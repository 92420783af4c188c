/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphWallPatches

Description
    Which patches of the mesh hold the water as walls: those of type wall,
    and those of type patch that the case's velocity treats as walls, as
    interFoam does (OpenFOAM's own sloshingTank2D declares its tank a
    patch with movingWallVelocity on U). The velocity is read from the
    first time folder of the case; a patch counts as a wall when its U
    condition is one of wallConditions, or fixedValue with the value
    uniform (0 0 0), or waveVelocity where constant/waveProperties gives
    the patch an absorbing wave model (a wall that takes up the waves for
    interFoam: a wall to sphFoam).

SourceFiles
    sphWallPatches.C

\*---------------------------------------------------------------------------*/

#ifndef sphWallPatches_H
#define sphWallPatches_H

#include "polyMesh.H"
#include "boolList.H"

namespace Foam
{
namespace sphWallPatches
{

//- The U conditions that make a patch a wall
extern const wordList wallConditions;

//- A flag per patch of the mesh (the same on every rank)
boolList select(const polyMesh& mesh);

//- The boundaryField of a field in the case's first time folder, read as
//  a dictionary (empty if the case has none), and where it was read
//  (the time folder / the field)
dictionary firstConditions
(
    const polyMesh& mesh,
    const word& field,
    fileName* where = nullptr
);

//- Whether a condition's value is uniform (0 0 0)
bool isZero(const dictionary& patchDict);

//- The patches that take up the waves for interFoam: waveVelocity on U
//  with an absorbing model in constant/waveProperties (walls to select)
boolList absorbing(const polyMesh& mesh);

} // End namespace sphWallPatches
} // End namespace Foam

#endif
