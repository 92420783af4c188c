/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphTime.H"

Foam::sphTime::sphTime(const word& ctrlDictName, const argList& args)
:
    Time(ctrlDictName, args),
    writeOrigin_(startTime_)
{}


void Foam::sphTime::setWriteOrigin(const scalar origin)
{
    writeOrigin_ = origin;
    if (writeControl_ == wcRunTime || writeControl_ == wcAdjustableRunTime)
    {
        // The write times passed; the tolerance is the one sphSolver lands
        // its steps with
        writeTimeIndex_ =
            label(std::floor((value() - origin)/writeInterval_ + 1e-6));
    }
}


Foam::Time& Foam::sphTime::operator++()
{
    // Time::operator++ counts write times from startTime_
    const scalar start = startTime_;
    startTime_ = writeOrigin_;
    Time::operator++();
    startTime_ = start;
    return *this;
}


bool Foam::sphTime::run() const
{
    if (beforeFunctionObjects_)
    {
        beforeFunctionObjects_();
    }
    return Time::run();
}
