/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::waterVolumeBase

Description
    Base of the volume-balance function objects sphWaterVolume (SPH
    particles) and waterVolume (alpha.water of a VOF run), which write the
    same file: postProcessing/<name>/<startTime>/volume.dat, the time, the
    water volume and mass (rho0 times the volume for VOF), and the mass of
    water that came in, went out through the open patches and was lost
    through the walls since the run began (SPH: the particles created and
    removed; VOF: the water's face fluxes through the boundary, summed at
    every step). The mass now plus what went out and was lost, less what
    came in, is the mass at the start. A 2D case reports them for the
    mesh's thickness, as OpenFOAM's volume integrals do, so the two compare
    directly.

    Usage:
    \verbatim
    volume
    {
        type            sphWaterVolume;     // or waterVolume
        writeControl    timeStep;
        writeInterval   10;
    }
    \endverbatim

SourceFiles
    waterVolumeBase.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_waterVolumeBase_H
#define functionObjects_waterVolumeBase_H

#include "fvMeshFunctionObject.H"
#include "fvMesh.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjects
{

class waterVolumeBase
:
    public fvMeshFunctionObject
{
    autoPtr<OFstream> file_;

protected:

        //- The water's volume, its mass and the masses through the
        //  boundary (in, out, lost) since the run began
        struct balance
        {
            scalar volume = 0;
            scalar mass = 0;
            scalar in = 0;
            scalar out = 0;
            scalar lost = 0;
        };

        //- The balance now, or false if this run has no such data
        virtual bool measure(balance& b) = 0;

public:

    waterVolumeBase
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual bool execute() { return true; }

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
