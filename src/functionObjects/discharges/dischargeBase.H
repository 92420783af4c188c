/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::dischargeBase

Description
    Base of the discharge function objects sphDischarge (SPH particles) and
    discharge (alpha.water and the fluxes of a VOF run), which write the
    same file: postProcessing/<name>/<startTime>/discharge.dat, the time,
    the water's volumetric flow rate out of the domain [m^3/s] through all
    the patches named, and through each (positive out, negative in). A 2D
    case reports it for the mesh's thickness, as OpenFOAM's fluxes do.

    Usage:
    \verbatim
    dischargeSPH
    {
        type            sphDischarge;   // or discharge
        patches         (outlet);       // names or regular expressions
        writeControl    timeStep;
        writeInterval   10;
    }
    \endverbatim

SourceFiles
    dischargeBase.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_dischargeBase_H
#define functionObjects_dischargeBase_H

#include "fvMeshFunctionObject.H"
#include "fvMesh.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjects
{

class dischargeBase
:
    public fvMeshFunctionObject
{
    autoPtr<OFstream> file_;

protected:

        //- The patches measured, in the mesh's order
        labelList patches_;

        //- The flow rate out through each of patches_, or false if this
        //  run has no such data
        virtual bool measure(scalarField& Q) = 0;

public:

    dischargeBase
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
