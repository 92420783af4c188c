/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphProbes.H"
#include "functionObjectTools.H"
#include "addToRunTimeSelectionTable.H"
#include "IOmanip.H"
#include "sphSystem.H"
#include "sphWallMotion.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphProbes, 0);
    addToRunTimeSelectionTable(functionObject, sphProbes, dictionary);
}
}

namespace
{
const Foam::wordList validFields({"p", "U", "rho"});
const Foam::wordList wallMethods({"force", "fit"});
}


Foam::functionObjects::sphProbes::sphProbes
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    warned_(false),
    wallForce_(true),
    fixedLocations_(true)
{
    read(dict);
}


bool Foam::functionObjects::sphProbes::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    dict.readEntry("probeLocations", locations_);
    dict.readEntry("fields", fields_);
    for (const word& f : fields_)
    {
        if (!validFields.found(f))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown field '" << f << "' for " << type() << ' '
                << name() << ". Valid fields are " << validFields
                << exit(FatalIOError);
        }
    }
    const word wall = dict.getOrDefault<word>("wallPressure", "force");
    if (!wallMethods.found(wall))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown wallPressure '" << wall << "' for " << type() << ' '
            << name() << ". Valid methods are " << wallMethods
            << exit(FatalIOError);
    }
    wallForce_ = (wall == "force");
    fixedLocations_ = dict.getOrDefault<bool>("fixedLocations", true);
    files_.clear();
    return true;
}


void Foam::functionObjects::sphProbes::openFiles()
{
    const unsigned w = IOstream::defaultPrecision() + 7;
    for (const word& f : fields_)
    {
        autoPtr<OFstream> file = functionObjectTools::newFile(*this, time_, f);
        OFstream* os = file.get();
        forAll(locations_, i)
        {
            *os << "# Probe " << i << ' ' << locations_[i] << nl;
        }
        *os << '#' << setw(IOstream::defaultPrecision() + 6) << "Probe";
        forAll(locations_, i)
        {
            *os << ' ' << setw(w) << i;
        }
        *os << nl << '#' << setw(IOstream::defaultPrecision() + 6) << "Time"
            << endl;
        files_.insert(f, std::move(file));
    }
}


bool Foam::functionObjects::sphProbes::write()
{
    const sphSystem* s = sphSampling::find(mesh_, *this, warned_);
    if (!s)
    {
        return true;
    }
    if (files_.empty())
    {
        openFiles();
    }

    List<sphSampling::sample> values
    (
        locations_.size(), sphSampling::sample{0, 0, Zero, 0}
    );
    // Locations that move with a mesh moving as a whole
    const bool moving =
        !fixedLocations_ && s->wallMotion && s->wallMotion->wholeMesh();
    const septernion T
    (
        moving ? s->wallMotion->transformation(0, s->wallTime) : septernion::I
    );
    forAll(locations_, i)
    {
        const point x = moving ? T.transformPoint(locations_[i]) : locations_[i];
        if (!sphSampling::evaluates(*s, x))
        {
            continue;
        }
        values[i] = sphSampling::interpolate(*s, x);
        scalar p;
        if (wallForce_ && s->models.boundary->wallPressure(*s, x, p))
        {
            values[i].p = p;
        }
    }
    sphSampling::share(values);

    const unsigned w = IOstream::defaultPrecision() + 7;
    for (const word& f : fields_)
    {
        OFstream& os = *files_[f];
        os  << setw(w) << time_.timeOutputValue();
        for (const sphSampling::sample& v : values)
        {
            os  << ' ' << setw(w);
            if (f == "p") os << v.p;
            else if (f == "U") os << v.U;
            else os << v.rho;
        }
        os  << endl;
    }
    return true;
}
