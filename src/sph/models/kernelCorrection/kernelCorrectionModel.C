/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "kernelCorrectionModel.H"

const Foam::Enum<Foam::kernelCorrectionModel::mode>
Foam::kernelCorrectionModel::names
({
    { mode::off, "off" },
    { mode::on, "on" },
    { mode::interior, "interior" },
    { mode::lattice, "lattice" },
});


Foam::kernelCorrectionModel::kernelCorrectionModel(const sphSettings& settings)
:
    type(settings.getEnum(names, "kernelGradientCorrection", mode::lattice))
{}
