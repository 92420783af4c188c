/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphHdf5Format.H"
#include "sphH5PartWriter.H"
#include "clockTime.H"
#include "globalIndex.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(sphHdf5Format, 0);
    addToRunTimeSelectionTable(sphOutputFormat, sphHdf5Format, time);
}


Foam::sphHdf5Format::sphHdf5Format
(
    const Time& time,
    const bool continueSeries
)
:
    sphOutputFormat(time)
{
    if (continueSeries && Pstream::master())
    {
        steps_ = sphH5PartWriter::steps
        (
            time.globalPath()/"sphFoam.h5part", time.value() + 0.5*SMALL
        );
    }
}


Foam::string Foam::sphHdf5Format::write
(
    const sphParticles& fluid,
    const sphParticles& boundary
)
{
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
            steps_.push_back(step);
            sphH5PartWriter::writeXdmf
            (
                time_.globalPath()/"sphFoam.xmf", "sphFoam.h5part", steps_,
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
