/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "processorFolders.H"
#include "fromEveryRank.H"
#include "Time.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "Pstream.H"

namespace
{

bool hasTime(const Foam::instantList& times, const Foam::word& name)
{
    for (const Foam::instant& t : times)
    {
        if (t.name() == name)
        {
            return true;
        }
    }
    return false;
}

}


void Foam::checkProcessorFolders(const argList& args)
{
    if (!Pstream::parRun())
    {
        return;
    }
    const List<bool> present(perRank(isDir(args.path())));
    string missing;
    forAll(present, proci)
    {
        if (!present[proci])
        {
            missing += (missing.empty() ? "" : " ");
            missing += "processor" + Foam::name(proci);
        }
    }
    if (!missing.empty())
    {
        FatalErrorInFunction
            << "The case " << args.rootPath()/args.globalCaseName()
            << " has no folder " << missing.c_str() << ": a run on "
            << Pstream::nProcs() << " ranks needs processor0 to processor"
            << Pstream::nProcs() - 1 << " (decomposePar makes them)"
            << exit(FatalError);
    }
}


void Foam::setAsideUnevenTimes(const argList& args)
{
    if (!Pstream::parRun())
    {
        return;
    }

    // The case's controlDict, as Time reads it (its default is latestTime)
    word startFrom("latestTime");
    if (Pstream::master())
    {
        IFstream is
        (
            args.rootPath()/args.globalCaseName()/"system"
           /Time::controlDictName
        );
        if (is.good())
        {
            startFrom =
                dictionary(is).lookupOrDefault<word>("startFrom", startFrom);
        }
    }
    Pstream::scatter(startFrom);
    if (startFrom != "latestTime")
    {
        return;
    }

    const List<instantList> times
    (
        perRank(TimePaths::findTimes(args.path()))
    );

    // The latest time every rank has
    scalar common = -GREAT;
    bool found = false;
    for (const instant& t : times[0])
    {
        bool everywhere = true;
        for (const instantList& other : times)
        {
            everywhere = everywhere && hasTime(other, t.name());
        }
        if (everywhere && (!found || t.value() > common))
        {
            common = t.value();
            found = true;
        }
    }
    if (!found)
    {
        // Nothing in common: OpenFOAM's own error says so
        return;
    }

    forAll(times, proci)
    {
        for (const instant& t : times[proci])
        {
            if (t.value() <= common)
            {
                continue;
            }
            WarningInFunction
                << "Time " << t.name() << " of processor" << proci
                << " is missing on other ranks (a run killed while it"
                << " wrote): renamed to " << t.name() << ".incomplete;"
                << " starting from the latest time of all ranks" << endl;
            if (proci == Pstream::myProcNo())
            {
                const fileName dir(args.path()/t.name());
                const fileName aside(dir + ".incomplete");
                rmDir(aside);
                if (!mv(dir, aside))
                {
                    FatalErrorInFunction
                        << "Cannot rename " << dir << " to " << aside
                        << exit(FatalError);
                }
            }
        }
    }
}
