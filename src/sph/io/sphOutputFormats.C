/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphOutputFormats.H"
#include "sphVTKWriter.H"
#include "sphH5PartWriter.H"
#include "OSspecific.H"
#include "StringStream.H"
#include "clockTime.H"

const Foam::wordList Foam::sphOutputFormats::names({"foam", "vtk", "hdf5"});

namespace
{

Foam::sphParticleArrays arrays(const Foam::sphParticles& s, const int type)
{
    static_assert(sizeof(Foam::label) == sizeof(int), "32-bit labels");
    return Foam::sphParticleArrays
    {
        std::size_t(s.size()),
        reinterpret_cast<const double*>(s.r.cdata()),
        reinterpret_cast<const double*>(s.u.cdata()),
        s.p.cdata(),
        s.rho.cdata(),
        s.m.cdata(),
        s.id.cdata(),
        type
    };
}

}


Foam::sphOutputFormats::sphOutputFormats
(
    const Time& time,
    const sphSettings& settings
)
:
    time_(time),
    vtk_(false),
    hdf5_(false)
{
    select
    (
        settings.getOrDefault<wordList>("writeFormats", wordList({"foam"})),
        &settings.dict()
    );

    // A restart continues the series from the start time
    const scalar t0 = time.value() + 0.5*SMALL;
    if (vtk_)
    {
        const fileName pvd(time.globalPath()/"VTK/sphFoam.pvd");
        for (const auto& e : sphVTKWriter::readPvd(pvd))
        {
            if (e.time <= t0) vtkSeries_.push_back(e);
        }
    }
    if (hdf5_)
    {
        h5Steps_ =
            sphH5PartWriter::steps(time.globalPath()/"sphFoam.h5part", t0);
    }
}


Foam::sphOutputFormats::sphOutputFormats
(
    const Time& time,
    const wordList& formats
)
:
    time_(time),
    vtk_(false),
    hdf5_(false)
{
    select(formats, nullptr);
}


void Foam::sphOutputFormats::select
(
    const wordList& formats,
    const dictionary* dict
)
{
    for (const word& f : formats)
    {
        if (!names.found(f))
        {
            if (dict)
            {
                FatalIOErrorInFunction(*dict)
                    << "Unknown format '" << f << "' in writeFormats. Valid"
                    << " formats are " << names << exit(FatalIOError);
            }
            FatalErrorInFunction
                << "Unknown format '" << f << "'. Valid formats are "
                << names << exit(FatalError);
        }
        vtk_ = vtk_ || f == "vtk";
        hdf5_ = hdf5_ || f == "hdf5";
    }
}


void Foam::sphOutputFormats::writeVtp
(
    const fileName& path,
    const scalar time,
    const sphParticles& fluid,
    const sphParticles& boundary
)
{
    sphVTKWriter::writeVtp(path, time, {arrays(fluid, 0), arrays(boundary, 1)});
}


Foam::string Foam::sphOutputFormats::write
(
    const sphParticles& fluid,
    const sphParticles& boundary
)
{
    const scalar t = time_.value();
    OStringStream timing;
    if (!Pstream::master())
    {
        return timing.str();
    }
    try
    {
        if (vtk_)
        {
            const clockTime timer;
            const fileName dir(time_.globalPath()/"VTK");
            mkDir(dir);
            const word name("sphFoam_" + time_.timeName() + ".vtp");
            writeVtp(dir/name, t, fluid, boundary);
            while (!vtkSeries_.empty() && vtkSeries_.back().time >= t)
            {
                vtkSeries_.pop_back();
            }
            vtkSeries_.push_back({t, name, std::size_t(fluid.size())});
            sphVTKWriter::writePvd(dir/"sphFoam.pvd", vtkSeries_);
            timing << ", vtk " << timer.elapsedTime() << " s";
        }
        if (hdf5_)
        {
            const clockTime timer;
            h5Steps_.push_back
            (
                sphH5PartWriter::appendStep
                (
                    time_.globalPath()/"sphFoam.h5part",
                    t,
                    {arrays(fluid, 0), arrays(boundary, 1)}
                )
            );
            sphH5PartWriter::writeXdmf
            (
                time_.globalPath()/"sphFoam.xmf", "sphFoam.h5part", h5Steps_
            );
            timing << ", hdf5 " << timer.elapsedTime() << " s";
        }
    }
    catch (const std::exception& err)
    {
        FatalErrorInFunction
            << "Writing the particles at time " << time_.timeName()
            << " failed: " << err.what() << exit(FatalError);
    }
    return timing.str();
}
