/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::discharge

Description
    The water's flow rate out through patches of a VOF run: the sum of the
    water's face fluxes over each patch (interFoam's alphaPhi0.water, or
    phi times the face's alpha without it; `alpha`, default alpha.water).
    See dischargeBase.

SourceFiles
    discharge.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_discharge_H
#define functionObjects_discharge_H

#include "dischargeBase.H"

namespace Foam
{
namespace functionObjects
{

class discharge
:
    public dischargeBase
{
    word alphaName_;
    bool warned_;

protected:

    virtual bool measure(scalarField& Q);

public:

    TypeName("discharge");

    discharge(const word& name, const Time& runTime, const dictionary& dict);
};

} // End namespace functionObjects
} // End namespace Foam

#endif
