/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "functionObjectTools.H"
#include "OSspecific.H"
#include "surfaceFields.H"
#include "sphSystemObject.H"

void Foam::functionObjectTools::sumOverRanks(scalarField& values)
{
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(values, plusEqOp<scalar>());
        Pstream::listCombineScatter(values);
    }
}


Foam::autoPtr<Foam::OFstream> Foam::functionObjectTools::newFile
(
    const functionObject& fo,
    const Time& time,
    const word& file
)
{
    const fileName dir
    (
        time.globalPath()/functionObject::outputPrefix/fo.name()
       /time.timeName(time.startTime().value())
    );
    // In parallel the master writes; the other ranks take part in the
    // sampling (collective) and write into the void
    if (!Pstream::master())
    {
        return autoPtr<OFstream>(new OFstream("/dev/null"));
    }
    mkDir(dir);
    return autoPtr<OFstream>(new OFstream(dir/file));
}


const Foam::volScalarField* Foam::functionObjectTools::findAlpha
(
    const fvMesh& mesh,
    const functionObject& fo,
    const word& alphaName,
    bool& warned
)
{
    // In an SPH run the field is the particles' (sphMeshFields): the VOF
    // twin measures interFoam's only, its SPH twin the particles
    const volScalarField* alpha =
        mesh.foundObject<sphSystemObject>(sphSystemObject::typeName)
      ? nullptr
      : mesh.findObject<volScalarField>(alphaName);
    if (!alpha && !warned)
    {
        Info<< fo.type() << ' ' << fo.name() << ": no field " << alphaName
            << " in this run; inactive" << endl;
        warned = true;
    }
    return alpha;
}


bool Foam::functionObjectTools::waterFlux
(
    const fvMesh& mesh,
    const volScalarField& alpha,
    const label patchi,
    scalarField& flux
)
{
    const surfaceScalarField* phi = mesh.findObject<surfaceScalarField>("phi");
    if (!phi)
    {
        return false;
    }
    const surfaceScalarField* alphaPhi =
        mesh.findObject<surfaceScalarField>
        (
            IOobject::groupName("alphaPhi0", alpha.group())
        );
    flux =
        alphaPhi
      ? scalarField(alphaPhi->boundaryField()[patchi])
      : scalarField
        (
            phi->boundaryField()[patchi]*alpha.boundaryField()[patchi]
        );
    return true;
}
