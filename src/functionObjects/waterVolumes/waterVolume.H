/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::waterVolume

Description
    Volume (integral of `alpha`, default alpha.water) and mass (rho0 times
    it, rho0 from `rho0`, default 1000) of the water of a VOF run, and the
    water's mass through the boundary: at every step (the default
    executeControl) the water's flux through each boundary face (interFoam's
    alphaPhi0.water, or phi times the face's alpha without it) times the
    step, out where it leaves and in where it enters; kept in the time's
    uniform/functionObjects for a restart. See waterVolumeBase.

SourceFiles
    waterVolume.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_waterVolume_H
#define functionObjects_waterVolume_H

#include "waterVolumeBase.H"

namespace Foam
{
namespace functionObjects
{

class waterVolume
:
    public waterVolumeBase
{
    word alphaName_;
    scalar rho0_;
    bool warned_;

    //- Mass in and out through the boundary since the run began
    scalar massIn_;
    scalar massOut_;

protected:

    virtual bool measure(balance& b);

public:

    TypeName("waterVolume");

    waterVolume(const word& name, const Time& runTime, const dictionary& dict);

    //- Add this step's flux through the boundary
    virtual bool execute();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
