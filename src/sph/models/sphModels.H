/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphModels

Description
    The model set of a run, each family reading and checking its own
    entries of constant/sphProperties: momentum form, viscosity, density
    diffusion, XSPH, particle shifting, kernel gradient correction, boundary
    treatment,
    density filter and time scheme (docs/method.md).

    The particle loops are templates on the per-pair policies of these
    models; sphInteraction turns this run-time choice into template
    arguments once per call.

\*---------------------------------------------------------------------------*/

#ifndef sphModels_H
#define sphModels_H

#include "momentumForm.H"
#include "viscosityModel.H"
#include "densityDiffusionModel.H"
#include "kernelCorrectionModel.H"
#include "xsphModel.H"
#include "shiftingModel.H"
#include "sphBoundary.H"
#include "densityFilterModel.H"
#include "timeSchemeModel.H"

namespace Foam
{

class sphModels
{
public:

    momentumForm momentum;
    viscosityModel viscosity;
    densityDiffusionModel diffusion;

    //- XSPH (docs/method.md, section 8)
    xsphModel xsph;

    //- Particle shifting (docs/method.md, section 8a)
    shiftingModel shifting;

    //- Kernel gradient correction (docs/method.md, section 5a)
    kernelCorrectionModel kernelCorrection;

    //- The wall boundary treatment (run-time selected)
    const autoPtr<sphBoundary> boundary;

    densityFilterModel filter;
    timeSchemeModel timeScheme;

    sphModels(const sphSettings& settings, const dictionary* transport)
    :
        momentum(settings),
        viscosity(settings, transport),
        diffusion(settings),
        xsph(settings),
        shifting(settings),
        kernelCorrection(settings),
        boundary(sphBoundary::New(settings)),
        filter(settings),
        timeScheme(settings)
    {}
};

} // End namespace Foam

#endif
