/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphBodyDynamics.H"
#include "sphRigidBodyDynamics.H"
#include "sphSixDoFBodyDynamics.H"
#include "IOdictionary.H"

Foam::dictionary Foam::sphBodyDynamics::startState
(
    const fvMesh& mesh,
    const word& stateName,
    const dictionary& coeffs
)
{
    IOobject io
    (
        stateName,
        mesh.time().timeName(),
        "uniform",
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        return IOdictionary(io);
    }
    return coeffs;
}


Foam::autoPtr<Foam::sphBodyDynamics> Foam::sphBodyDynamics::New
(
    const word& solver,
    const fvMesh& mesh,
    const dictionary& coeffs
)
{
    if (solver == "rigidBodyMotion")
    {
        return autoPtr<sphBodyDynamics>(new sphRigidBodyDynamics(mesh, coeffs));
    }
    if (solver == "sixDoFRigidBodyMotion")
    {
        return autoPtr<sphBodyDynamics>
        (
            new sphSixDoFBodyDynamics(mesh, coeffs)
        );
    }
    return nullptr;
}


// ************************************************************************* //
