/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphInterfaceHeight

Description
    Water level gauge on the SPH particles of a sphFoam run (the water
    fraction of sphSampling), writing the files of interfaceHeight: see
    waterGauge.

SourceFiles
    sphInterfaceHeight.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphInterfaceHeight_H
#define functionObjects_sphInterfaceHeight_H

#include "waterGauge.H"
#include "sphSampling.H"

namespace Foam
{
namespace functionObjects
{

class sphInterfaceHeight
:
    public waterGauge
{
    const sphSystem* system_;
    bool warned_;

protected:

    virtual bool ready();
    virtual scalar waterFraction(const point& x) const;
    virtual bool tankMoves() const;
    virtual septernion tankFrame() const;

public:

    TypeName("sphInterfaceHeight");

    sphInterfaceHeight
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );
};

} // End namespace functionObjects
} // End namespace Foam

#endif
