/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphWallForce

Description
    Force of the water on wall patches, and on the wall surfaces of
    constant/sphProperties (an STL obstacle, named as there), summed over
    the boundary particles behind them (each the reaction of the pressure
    and viscous terms it exerts on the fluid), and its moment about CofR
    (default (0 0 0)), each particle's force taken at the particle, where
    the walls are now if they move. Written to
    postProcessing/<name>/<startTime>/force.dat and moment.dat: the time
    and the vector. As OpenFOAM's forces does, a 2D case reports them on
    the mesh's thickness (the SPH particles carry mass per unit depth).

    Usage:
    \verbatim
    wallForce
    {
        type            sphWallForce;
        patches         (rightWall);
        CofR            (0 0 0);    // optional
        writeControl    timeStep;
        writeInterval   10;
    }
    \endverbatim

SourceFiles
    sphWallForce.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphWallForce_H
#define functionObjects_sphWallForce_H

#include "fvMeshFunctionObject.H"
#include "fvMesh.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjects
{

class sphWallForce
:
    public fvMeshFunctionObject
{
    labelHashSet patches_;
    //- The wall surfaces of constant/sphProperties, in their order
    wordList surfaceNames_;
    //- The point moments are taken about
    point CofR_;
    bool warned_;
    autoPtr<OFstream> file_;
    autoPtr<OFstream> momentFile_;

public:

    TypeName("sphWallForce");

    sphWallForce(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);

    virtual bool execute() { return true; }

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
