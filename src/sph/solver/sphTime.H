/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphTime

Description
    OpenFOAM's Time, with the write times of writeControl runTime and
    adjustableRunTime counted from a write origin, the start of the run's
    first part, instead of the start of this part. OpenFOAM counts them
    from the time a run starts from; after a run stopped off the write
    times (stopAtWriteNowSignal, writeNowSignal) a restart would then write
    at other times than the uninterrupted run, and land its steps on them,
    which changes the particles. With the origin kept, a run restarted from
    any time steps and writes as the uninterrupted run.

SourceFiles
    sphTime.C

\*---------------------------------------------------------------------------*/

#ifndef sphTime_H
#define sphTime_H

#include "Time.H"
#include <functional>

namespace Foam
{

class sphTime
:
    public Time
{
    scalar writeOrigin_;

    //- Called before the function objects run (in run())
    std::function<void()> beforeFunctionObjects_;

public:

    //- Construct as OpenFOAM's Time of the application
    sphTime(const word& ctrlDictName, const argList& args);

    //- Count write times from origin from now on
    void setWriteOrigin(const scalar origin);

    //- Advance as Time does, with write times counted from the origin
    virtual Time& operator++();

    //- What to do before each call of the function objects (the fields
    //  they may read computed from the particles)
    void beforeFunctionObjects(std::function<void()> f)
    {
        beforeFunctionObjects_ = std::move(f);
    }

    //- As Time::run, after beforeFunctionObjects
    virtual bool run() const;
};

}

#endif
