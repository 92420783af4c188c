/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphOutputFormats.H"


Foam::sphOutputFormats::sphOutputFormats
(
    const Time& time,
    const sphSettings& settings
)
{
    select
    (
        time,
        settings.getOrDefault<wordList>("writeFormats", wordList({"foam"})),
        true,
        &settings.dict()
    );
}


Foam::sphOutputFormats::sphOutputFormats
(
    const Time& time,
    const wordList& names
)
{
    select(time, names, false, nullptr);
}


void Foam::sphOutputFormats::select
(
    const Time& time,
    const wordList& names,
    const bool continueSeries,
    const dictionary* dict
)
{
    wordHashSet selected;
    for (const word& name : names)
    {
        // The cloud is always written; a name given twice is one format
        if (name != "foam" && selected.insert(name))
        {
            formats_.append
            (
                sphOutputFormat::New(name, time, continueSeries, dict)
            );
        }
    }
}


Foam::string Foam::sphOutputFormats::write
(
    const sphParticles& fluid,
    const sphParticles& boundary
)
{
    string log;
    for (sphOutputFormat& format : formats_)
    {
        log += format.write(fluid, boundary);
    }
    return log;
}
