/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::shiftingModel

Description
    Particle shifting (docs/method.md, section 8a): entries
    `shiftingCoefficient A;` (default 2, DualSPHysics' ShiftCoef -2; 0
    switches it off, as in the source paper's scheme) and `shiftingSurfaceRatio f;` (a particle
    whose div r is below f times the number of dimensions is at the free
    surface and is not shifted), `shiftingNearWalls on | off;` (off: a
    fluid particle with a boundary particle within its support is not
    shifted, as DualSPHysics' ShiftMode 1; default on).

SourceFiles
    shiftingModel.C

\*---------------------------------------------------------------------------*/

#ifndef shiftingModel_H
#define shiftingModel_H

#include "sphSettings.H"

namespace Foam
{

class shiftingModel
{
public:

    scalar coefficient;
    scalar surfaceRatio;
    bool nearWalls;

    explicit shiftingModel(const sphSettings& settings);

    bool active() const { return coefficient > 0; }
};

} // End namespace Foam

#endif
