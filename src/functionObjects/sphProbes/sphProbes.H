/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphProbes

Description
    Values of the SPH particles (p, U, rho) at points, written as
    OpenFOAM's probes writes them: postProcessing/<name>/<startTime>/<field>
    with the probe locations in the header, then one line per sample.

    The pressure at a point on a wall (within dx/2 of it) is what a
    transducer there reads: the force of the water on the wall near the
    point per wall area (sphWallPressure; wallPressure force, the default),
    or, with wallPressure fit, the fluid pressure fitted to first order and
    extrapolated to the wall (sphSampling). Away from walls both are the
    kernel-weighted values of the particles.

    As OpenFOAM's probes, the locations stay fixed in space unless
    fixedLocations is false: then, where the walls move with the whole mesh
    (constant/dynamicMeshDict), each location moves with them (a sensor on
    a moving tank's wall).

    Usage, as for probes:
    \verbatim
    wallSensors
    {
        type            sphProbes;
        fields          (p U);
        probeLocations  ((1.61 0.003 0.0025) (1.61 0.015 0.0025));
        writeControl    timeStep;
        writeInterval   1;
        wallPressure    force;      // or fit; optional, default force
        fixedLocations  true;       // optional; false: move with the mesh
    }
    \endverbatim

SourceFiles
    sphProbes.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphProbes_H
#define functionObjects_sphProbes_H

#include "fvMeshFunctionObject.H"
#include "sphSampling.H"
#include "OFstream.H"
#include "HashPtrTable.H"

namespace Foam
{
namespace functionObjects
{

class sphProbes
:
    public fvMeshFunctionObject
{
    pointField locations_;
    bool warned_;
    //- Pressure at wall points as the force on the wall (else the fit)
    bool wallForce_;

    //- Whether the locations stay in space (else move with the mesh)
    bool fixedLocations_;
    wordList fields_;
    HashPtrTable<OFstream> files_;

    void openFiles();

public:

    TypeName("sphProbes");

    sphProbes(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);

    virtual bool execute() { return true; }

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
