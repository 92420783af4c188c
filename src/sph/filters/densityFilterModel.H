/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::densityFilterModel

Description
    Periodic reinitialisation of the fluid densities (docs/method.md,
    section 10), entry `densityFilter` every `densityFilterSteps` steps
    (default 30):
        none:    the default (density diffusion does the filter's work)
        shepard: rho_i = sum_j m_j W_ij / sum_j V_j W_ij (zeroth order; the
                 source paper's scheme)
        mls:     moving least squares (Colagrossi & Landrini 2003): the
                 first-order kernel sum, exact for linear density fields

SourceFiles
    densityFilterModel.C

\*---------------------------------------------------------------------------*/

#ifndef densityFilterModel_H
#define densityFilterModel_H

#include "sphSettings.H"

namespace Foam
{

class densityFilterModel
{
public:

    enum class model { none, shepard, mls };
    static const Enum<model> names;

    model type;
    label steps;

    explicit densityFilterModel(const sphSettings& settings);

    //- Whether to filter before step number step
    bool due(const label step) const
    {
        return type != model::none && step > 0 && step % steps == 0;
    }
};

} // End namespace Foam

#endif
