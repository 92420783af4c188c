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
#include "globalIndex.H"

const Foam::wordList Foam::sphOutputFormats::names({"foam", "vtk", "hdf5"});

namespace
{

Foam::sphParticleArrays arrays(const Foam::sphParticles& s, const int type)
{
    using namespace Foam;
    static_assert(sizeof(label) == sizeof(int), "32-bit labels");
    sphParticleArrays a
    {
        std::size_t(s.size()),
        reinterpret_cast<const double*>(s.r.cdata()),
        {},
        s.id.cdata(),
        type
    };
    sphParticles::forEachField
    (
        [&](const sphParticles::fieldInfo& f, const auto& values)
        {
            typedef typename std::decay_t<decltype(values)>::value_type Type;
            if constexpr (std::is_floating_point<Type>::value)
            {
                if (f.is(sphParticles::shown))
                {
                    a.fields.push_back({f.name, 1, values.cdata()});
                }
            }
            else if constexpr (std::is_same<Type, vector>::value)
            {
                if (f.is(sphParticles::shown))
                {
                    a.fields.push_back
                    (
                        {
                            f.name, 3,
                            reinterpret_cast<const double*>(values.cdata())
                        }
                    );
                }
            }
        },
        s
    );
    return a;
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
    if (hdf5_ && Pstream::master())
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


Foam::string Foam::sphOutputFormats::writeVtk
(
    const sphParticles& fluid,
    const sphParticles& boundary
)
{
    if (!vtk_)
    {
        return string();
    }
    const clockTime timer;
    const fileName dir(time_.globalPath()/"VTK");
    const word name("sphFoam_" + time_.timeName());
    const word file(name + (Pstream::parRun() ? ".pvtp" : ".vtp"));
    try
    {
        if (Pstream::parRun())
        {
            // Each rank its own piece: no rank holds the whole cloud
            const word piece("processor" + Foam::name(Pstream::myProcNo()));
            mkDir(dir/name);
            writeVtp(dir/name/piece + ".vtp", time_.value(), fluid, boundary);
            // The summary once every piece is there (a reduction waits
            // for every rank)
            const bool written = returnReduce(true, andOp<bool>());
            if (written && Pstream::master())
            {
                std::vector<std::string> pieces;
                for (label proci = 0; proci < Pstream::nProcs(); ++proci)
                {
                    pieces.push_back
                    (
                        name + "/processor" + Foam::name(proci) + ".vtp"
                    );
                }
                sphVTKWriter::writePvtp
                (
                    dir/file, pieces, arrays(fluid, 0).fields
                );
            }
        }
        else
        {
            mkDir(dir);
            writeVtp(dir/file, time_.value(), fluid, boundary);
        }
        if (Pstream::master())
        {
            const scalar t = time_.value();
            while (!vtkSeries_.empty() && vtkSeries_.back().time >= t)
            {
                vtkSeries_.pop_back();
            }
            vtkSeries_.push_back({t, file, std::size_t(fluid.size())});
            sphVTKWriter::writePvd(dir/"sphFoam.pvd", vtkSeries_);
        }
    }
    catch (const std::exception& err)
    {
        FatalErrorInFunction
            << "Writing the VTK files at time " << time_.timeName()
            << " failed: " << err.what() << exit(FatalError);
    }
    return ", vtk " + Foam::name(timer.elapsedTime()) + " s";
}


Foam::string Foam::sphOutputFormats::writeHdf5
(
    const sphParticles& fluid,
    const sphParticles& boundary
)
{
    if (!hdf5_)
    {
        return string();
    }
    const clockTime timer;
    const fileName path(time_.globalPath()/"sphFoam.h5part");
    const std::vector<sphParticleArrays> sets
    {
        arrays(fluid, 0), arrays(boundary, 1)
    };
    try
    {
        sphH5PartWriter::stepLayout layout{0, false, false, {}, {}};
        if (Pstream::master())
        {
            layout = sphH5PartWriter::serialLayout(path, sets);
        }
        if (Pstream::parRun())
        {
            // The master's step and file; each rank's place in each set
            // after the ranks before it
            label number = layout.number;
            bool create = layout.create;
            Pstream::scatter(number);
            Pstream::scatter(create);
            layout.number = number;
            layout.create = create;
            layout.parallel = true;
            layout.offset.clear();
            layout.total.clear();
            for (const sphParticleArrays& set : sets)
            {
                const globalIndex ranks(label(set.n));
                layout.offset.push_back(ranks.localStart());
                layout.total.push_back(ranks.size());
            }
        }
        const sphSeriesEntry step =
            sphH5PartWriter::appendStep(path, time_.value(), sets, layout);
        if (Pstream::master())
        {
            h5Steps_.push_back(step);
            sphH5PartWriter::writeXdmf
            (
                time_.globalPath()/"sphFoam.xmf", "sphFoam.h5part", h5Steps_,
                sets[0].fields
            );
        }
    }
    catch (const std::exception& err)
    {
        FatalErrorInFunction
            << "Writing the HDF5 step at time " << time_.timeName()
            << " failed: " << err.what() << exit(FatalError);
    }
    return ", hdf5 " + Foam::name(timer.elapsedTime()) + " s";
}
