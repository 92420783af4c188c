/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSolidSurfaces.H"
#include "IOdictionary.H"
#include "sphWallForce.H"
#include "sphInteraction.H"
#include "sphSampling.H"
#include "functionObjectTools.H"
#include "sphWallPatches.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphWallForce, 0);
    addToRunTimeSelectionTable(functionObject, sphWallForce, dictionary);
}
}


Foam::functionObjects::sphWallForce::sphWallForce
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    warned_(false)
{
    read(dict);
}


bool Foam::functionObjects::sphWallForce::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    const wordRes names(dict.get<wordRes>("patches"));
    patches_ = mesh_.boundaryMesh().patchSet(names);
    // The wall surfaces of constant/sphProperties count as patches after
    // the mesh's (the boundary particles' patch numbers)
    const IOdictionary sphProperties
    (
        IOobject
        (
            "sphProperties",
            time_.constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    surfaceNames_ = sphSolidSurfaces::names(sphProperties);
    forAll(surfaceNames_, k)
    {
        if (names.match(surfaceNames_[k]))
        {
            patches_.insert(mesh_.boundaryMesh().size() + k);
        }
    }
    const boolList walls(sphWallPatches::select(mesh_));
    for (const label patchi : patches_)
    {
        if (patchi < mesh_.boundaryMesh().size() && !walls[patchi])
        {
            FatalIOErrorInFunction(dict)
                << "Patch " << mesh_.boundaryMesh()[patchi].name() << " is not"
                << " a wall (type wall, or a wall condition on U): only walls"
                << " have boundary particles"
                << exit(FatalIOError);
        }
    }
    if (patches_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No patch matches " << names << ". Patches: "
            << mesh_.boundaryMesh().names() << ", wall surfaces: "
            << surfaceNames_ << exit(FatalIOError);
    }
    file_.clear();
    return true;
}


bool Foam::functionObjects::sphWallForce::write()
{
    const sphSystem* s = sphSampling::find(mesh_, *this, warned_);
    if (!s)
    {
        return true;
    }

    vectorField F;
    sphInteraction::boundaryForces(*s, F);
    forAll(F, i)
    {
        if (!patches_.found(s->boundary.patch[i]))
        {
            F[i] = Zero;
        }
    }
    const vector total =
        sphSampling::depth(mesh_)
       *sphSampling::sumByCell(s->boundaryCells, s->boundary, F);

    if (!file_)
    {
        file_ = functionObjectTools::newFile(*this, time_, "force.dat");
        *file_ << "# Force of the water on patches";
        const label nPatches = mesh_.boundaryMesh().size();
        for (const label patchi : patches_.sortedToc())
        {
            *file_ << ' '
                << (
                       patchi < nPatches
                     ? mesh_.boundaryMesh()[patchi].name()
                     : surfaceNames_[patchi - nPatches]
                   );
        }
        *file_ << " (" << type() << ")" << nl
            << "# Time" << tab << "Fx" << tab << "Fy" << tab << "Fz" << endl;
    }
    *file_ << time_.timeOutputValue() << tab << total.x() << tab << total.y()
        << tab << total.z() << endl;
    return true;
}
