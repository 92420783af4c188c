/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphVtkFormat.H"
#include "sphVTKWriter.H"
#include "OSspecific.H"
#include "clockTime.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(sphVtkFormat, 0);
    addToRunTimeSelectionTable(sphOutputFormat, sphVtkFormat, time);
}


Foam::sphVtkFormat::sphVtkFormat
(
    const Time& time,
    const bool continueSeries
)
:
    sphOutputFormat(time)
{
    if (continueSeries)
    {
        const scalar t0 = time.value() + 0.5*SMALL;
        const fileName pvd(time.globalPath()/"VTK/sphFoam.pvd");
        for (const auto& e : sphVTKWriter::readPvd(pvd))
        {
            if (e.time <= t0) series_.push_back(e);
        }
    }
}


void Foam::sphVtkFormat::writeVtp
(
    const fileName& path,
    const sphParticles& fluid,
    const sphParticles& boundary
) const
{
    sphVTKWriter::writeVtp
    (
        path, time_.value(), {arrays(fluid, 0), arrays(boundary, 1)}
    );
}


Foam::string Foam::sphVtkFormat::write
(
    const sphParticles& fluid,
    const sphParticles& boundary
)
{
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
            writeVtp(dir/name/piece + ".vtp", fluid, boundary);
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
            writeVtp(dir/file, fluid, boundary);
        }
        if (Pstream::master())
        {
            const scalar t = time_.value();
            while (!series_.empty() && series_.back().time >= t)
            {
                series_.pop_back();
            }
            series_.push_back({t, file, std::size_t(fluid.size())});
            sphVTKWriter::writePvd(dir/"sphFoam.pvd", series_);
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
