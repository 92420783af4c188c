/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "densityFilterModel.H"

const Foam::Enum<Foam::densityFilterModel::model>
Foam::densityFilterModel::names
({
    { model::none, "none" },
    { model::shepard, "shepard" },
    { model::mls, "mls" },
});


Foam::densityFilterModel::densityFilterModel(const sphSettings& settings)
:
    type(settings.getEnum(names, "densityFilter", model::none)),
    steps(settings.getLabel("densityFilterSteps", 30, 1, 1000000))
{}
