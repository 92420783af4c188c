/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWallPatches.H"
#include "wallPolyPatch.H"
#include "IFstream.H"
#include "Time.H"

const Foam::wordList Foam::sphWallPatches::wallConditions
({
    "noSlip", "slip", "partialSlip", "movingWallVelocity",
    "translatingWallVelocity", "rotatingWallVelocity"
});


namespace
{

//- Whether constant/waveProperties gives the patch an absorbing model
bool absorbs(const Foam::polyMesh& mesh, const Foam::word& patchName)
{
    using namespace Foam;
    // The case's own constant folder (a processor folder holds its mesh)
    const fileName path
    (
        mesh.time().globalPath()/mesh.time().constant()/"waveProperties"
    );
    if (!isFile(path))
    {
        return false;
    }
    IFstream is(path);
    const dictionary waves(is);
    const dictionary* d = waves.findDict(patchName);
    return
        d
     && d->getOrDefault<word>("waveModel", word::null).ends_with("Absorption");
}


}


bool Foam::sphWallPatches::isZero(const dictionary& patchDict)
{
    if (!patchDict.found("value"))
    {
        return false;
    }
    ITstream& is = patchDict.lookup("value");
    const word kind(is);
    if (kind != "uniform")
    {
        return false;
    }
    vector v(is);
    return mag(v) == 0;
}


Foam::dictionary Foam::sphWallPatches::firstConditions
(
    const polyMesh& mesh,
    const word& field,
    fileName* where
)
{
    const Time& runTime = mesh.time();
    const instantList times(Time::findTimes(runTime.path()));
    for (const instant& t : times)
    {
        if (t.name() == runTime.constant())
        {
            continue;
        }
        // Read as a dictionary: a field's conditions need not be of
        // libraries sphFoam loads
        const fileName path(runTime.path()/t.name()/field);
        if (isFile(path))
        {
            if (where)
            {
                *where = t.name()/field;
            }
            IFstream is(path);
            return dictionary(is).subOrEmptyDict("boundaryField");
        }
        break;
    }
    return dictionary();
}


Foam::boolList Foam::sphWallPatches::select(const polyMesh& mesh)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    boolList wall(patches.size(), false);
    const dictionary U(firstConditions(mesh, "U"));
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        if (isA<wallPolyPatch>(pp))
        {
            wall[patchi] = true;
            continue;
        }
        if (pp.type() != polyPatch::typeName)
        {
            continue;
        }
        const dictionary* d = U.findDict(pp.name(), keyType::REGEX);
        if (!d)
        {
            continue;
        }
        const word type(d->getOrDefault<word>("type", word::null));
        wall[patchi] =
            wallConditions.found(type) || (type == "fixedValue" && isZero(*d))
         || (type == "waveVelocity" && absorbs(mesh, pp.name()));
    }
    return wall;
}


Foam::boolList Foam::sphWallPatches::absorbing(const polyMesh& mesh)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    boolList result(patches.size(), false);
    const dictionary U(firstConditions(mesh, "U"));
    forAll(patches, patchi)
    {
        const dictionary* d = U.findDict(patches[patchi].name(), keyType::REGEX);
        result[patchi] =
            d
         && d->getOrDefault<word>("type", word::null) == "waveVelocity"
         && absorbs(mesh, patches[patchi].name());
    }
    return result;
}
