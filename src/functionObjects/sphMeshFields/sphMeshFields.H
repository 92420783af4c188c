/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphMeshFields

Description
    The fields interFoam has, registered on the case's mesh and computed
    from the SPH particles, so that OpenFOAM's own function objects of a
    case (sets, probes, surfaces, fieldMinMax, volFieldValue, writeObjects,
    ...) measure an sphFoam run as they measure interFoam's:

        alpha.water  the water fraction (sphSampling's, the alphaField of
                     sphProperties)
        U            the particles' velocity
        p            their pressure (zero at the free surface, as
                     interFoam's p with the atmosphere at zero)
        p_rgh        p - rho (g & x - ghRef), ghRef = -|g| hRef (constant/
                     hRef if present), as interFoam defines it
        rho          alpha rho_water + (1 - alpha) rho of the second phase
                     of constant/transportProperties (0 if it has none)

    at the cell centres, with zeroGradient patches. They are computed only
    before a step at which a function object other than the project's SPH
    ones will write (its writeControl) or will run and read fields there
    (its executeControl; OpenFOAM's probes, sets, surfaces, fieldMinMax,
    volFieldValue, surfaceFieldValue and writeObjects read them only when
    they write), and
    never written with the time folders (writeObjects writes them where a
    case asks). A mesh that moves as a whole (a sloshing tank) is sampled
    where the tank is: its cell centres taken by the motion of the time.

    In parallel each cell centre is evaluated by the rank whose particles
    surround it and the value sent back to the rank holding the cell: the
    same bits as in serial.

SourceFiles
    sphMeshFields.C

\*---------------------------------------------------------------------------*/

#ifndef sphMeshFields_H
#define sphMeshFields_H

#include "volFields.H"
#include "sphSystem.H"

namespace Foam
{

class sphMeshFields
{
    const fvMesh& mesh_;
    const sphSystem& system_;

    volScalarField alpha_;
    volVectorField U_;
    volScalarField p_;
    volScalarField pRgh_;
    volScalarField rho_;

    //- rho of the second phase, and ghRef
    scalar rhoAir_;
    scalar ghRef_;

    //- The time index the fields were last computed at
    label updated_;

    //- Whether a function object that may read mesh fields runs or writes
    //  at the coming function object call
    bool needed() const;

    //- Compute the fields from the particles
    void compute();

public:

    //- Register the fields on mesh, for the particles of system
    sphMeshFields(const fvMesh& mesh, const sphSystem& system);

    //- Compute the fields if a function object will use them now
    void update();

    //- Whether the function object type is one of the project's, which
    //  read the particles (or, for the VOF twins, interFoam's fields only)
    static bool isProjectType(const word& type);
};

}

#endif
