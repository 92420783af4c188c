/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphParameters

Description
    The global settings of an SPH run, read from constant/sphProperties
    through sphSettings (which also serves the models that read entries of
    their own). Only dx is required; every other entry defaults to the
    source paper's dam-break run (DualSPHysics conventions). Values out of
    range stop the run with a FatalIOError naming the file, the keyword and
    what is allowed.

SourceFiles
    sphParameters.C

\*---------------------------------------------------------------------------*/

#ifndef sphParameters_H
#define sphParameters_H

#include "sphSettings.H"
#include "sphModels.H"

namespace Foam
{

class sphParameters
{
    static scalar readDx(const sphSettings& settings);

public:

    // Settings

        //- The file's entries as the models read them
        const sphSettings settings;

        //- Initial particle spacing [m] (required)
        const scalar dx;

        //- The models, each reading its own entries
        const sphModels models;

        //- h = coefh*sqrt(nDims)*dx
        scalar coefh;

        //- Reference density [kg/m^3]
        scalar rho0;

        //- Tait exponent
        scalar gamma;

        //- c0 = coefSound*2*sqrt(g H) unless c0 is given (> 0)
        scalar coefSound;
        scalar c0;

        //- Courant number of the time-step conditions
        scalar CFL;

        //- Layers of boundary particles (0: as many as the support needs)
        label boundaryLayers;

        //- Name of the volume-fraction field holding the water
        word alphaField;

        //- Whether interFoam's fields are computed from the particles for
        //  OpenFOAM's own function objects of the case (sphMeshFields)
        bool meshFields;

        //- Stop when more than this fraction of the fluid particles is
        //  lost (left through a wall)
        scalar maxLostFraction;

        //- Stop when more than this fraction has gone out through open
        //  patches (1: never, as interFoam)
        scalar maxOutFraction;

        //- Allowed fluid density band, relative to rho0
        scalar minDensityRatio;
        scalar maxDensityRatio;

        //- Log every logInterval steps
        label logInterval;


    // Constructors

        //- Read dict; transport (constant/transportProperties) gives the
        //  laminar viscosity model its nu and may be null
        explicit sphParameters
        (
            const dictionary& dict,
            const dictionary* transport = nullptr
        );


    // Member Functions

        const dictionary& dict() const { return settings.dict(); }

        //- The smoothing length for nDims dimensions
        scalar h(const label nDims) const;

        //- Boundary layers needed by the kernel support, or as given
        label nBoundaryLayers(const label nDims) const;
};

} // End namespace Foam

#endif
