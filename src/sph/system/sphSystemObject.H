/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphSystemObject

Description
    Registers the running sphSystem in the mesh's object registry, so that
    function objects (sphProbes, sphInterfaceHeight, ...) find the particles
    as they find fields: mesh.findObject<sphSystemObject>(typeName), with
    the run's particle count.

\*---------------------------------------------------------------------------*/

#ifndef sphSystemObject_H
#define sphSystemObject_H

#include "regIOobject.H"
#include "objectRegistry.H"
#include "Time.H"
#include "sphSystem.H"
#include "sphParticleCount.H"

namespace Foam
{

class sphSystemObject
:
    public regIOobject
{
    const sphSystem& system_;
    const sphParticleCount& count_;

public:

    TypeName("sphSystemObject");

    sphSystemObject
    (
        const objectRegistry& obr,
        const sphSystem& system,
        const sphParticleCount& count
    )
    :
        regIOobject
        (
            IOobject
            (
                typeName,
                obr.time().timeName(),
                obr,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                true
            )
        ),
        system_(system),
        count_(count)
    {}

    const sphSystem& system() const { return system_; }

    //- The run's fluid particles seeded, created and removed
    const sphParticleCount& count() const { return count_; }

    virtual bool writeData(Ostream&) const { return true; }
};

} // End namespace Foam

#endif
