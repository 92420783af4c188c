/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphWaterVolume

Description
    Volume (sum of m/rho) and mass of the SPH fluid particles; see
    waterVolumeBase.

SourceFiles
    sphWaterVolume.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphWaterVolume_H
#define functionObjects_sphWaterVolume_H

#include "waterVolumeBase.H"

namespace Foam
{
namespace functionObjects
{

class sphWaterVolume
:
    public waterVolumeBase
{
    bool warned_;

protected:

    virtual bool measure(balance& b);

public:

    TypeName("sphWaterVolume");

    sphWaterVolume
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );
};

} // End namespace functionObjects
} // End namespace Foam

#endif
