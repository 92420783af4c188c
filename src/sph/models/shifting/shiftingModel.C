/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "shiftingModel.H"

Foam::shiftingModel::shiftingModel(const sphSettings& settings)
:
    coefficient(settings.getScalar("shiftingCoefficient", 2, 0, 10)),
    surfaceRatio(settings.getScalar("shiftingSurfaceRatio", 0.75, 0, 1, true)),
    nearWalls(settings.getOnOff("shiftingNearWalls", true))
{}
