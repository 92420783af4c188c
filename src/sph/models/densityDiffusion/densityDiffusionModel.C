/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "densityDiffusionModel.H"

const Foam::Enum<Foam::densityDiffusionModel::model>
Foam::densityDiffusionModel::names
({
    { model::none, "none" },
    { model::molteni, "molteni" },
    { model::fourtakas, "fourtakas" },
});


Foam::densityDiffusionModel::densityDiffusionModel
(
    const sphSettings& settings
)
:
    type(settings.getEnum(names, "densityDiffusion", model::fourtakas)),
    delta(settings.getScalar("delta", 0.1, 0, 1))
{}
