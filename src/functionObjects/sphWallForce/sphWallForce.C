/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSolidSurfaces.H"
#include "IOdictionary.H"
#include "sphWallForce.H"
#include "sphSystem.H"
#include "sphSampling.H"
#include "sphMeshDepth.H"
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
    CofR_ = dict.getOrDefault<point>("CofR", Zero);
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
    momentFile_.clear();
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
    s->models.boundary->forces(*s, F);
    // Each particle's moment about CofR, at the particle (where the walls
    // are now, if they move)
    vectorField M(F.size());
    forAll(F, i)
    {
        if (!patches_.found(s->boundary.patch[i]))
        {
            F[i] = Zero;
        }
        M[i] = (s->boundary.r[i] - CofR_) ^ F[i];
    }
    const scalar depth = sphMeshDepth(mesh_);
    const vector total =
        depth*sphSampling::sumByCell(s->boundaryCells, s->boundary, F);
    const vector moment =
        depth*sphSampling::sumByCell(s->boundaryCells, s->boundary, M);

    if (!file_)
    {
        string patches;
        const label nPatches = mesh_.boundaryMesh().size();
        for (const label patchi : patches_.sortedToc())
        {
            patches += ' ';
            patches +=
                patchi < nPatches
              ? mesh_.boundaryMesh()[patchi].name()
              : surfaceNames_[patchi - nPatches];
        }
        file_ = functionObjectTools::newFile(*this, time_, "force.dat");
        *file_ << "# Force of the water on patches" << patches.c_str()
            << " (" << type() << ")" << nl
            << "# Time" << tab << "Fx" << tab << "Fy" << tab << "Fz" << endl;
        momentFile_ =
            functionObjectTools::newFile(*this, time_, "moment.dat");
        *momentFile_ << "# Moment of the water on patches" << patches.c_str()
            << " about CofR " << CofR_ << " (" << type() << ")" << nl
            << "# Time" << tab << "Mx" << tab << "My" << tab << "Mz" << endl;
    }
    *file_ << time_.timeOutputValue() << tab << total.x() << tab << total.y()
        << tab << total.z() << endl;
    *momentFile_ << time_.timeOutputValue() << tab << moment.x() << tab
        << moment.y() << tab << moment.z() << endl;
    return true;
}
