/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Function
    Foam::setAsideUnevenTimes

Description
    Before a parallel run starts from its latest time: a time folder that
    some processor folders have and others lack was being written when the
    run was killed (each rank makes its own). OpenFOAM would stop with
    "Start time is not the same for all processors"; instead each rank
    renames its times later than the latest one that every rank has to
    <time>.incomplete (kept, not deleted), with a warning, and the run
    starts from the latest time of all ranks (which sphSolver passes over
    in turn if a rank has not finished writing it).

SourceFiles
    unevenTimes.C

\*---------------------------------------------------------------------------*/

#ifndef unevenTimes_H
#define unevenTimes_H

#include "argList.H"

namespace Foam
{

//- Set aside the times not every rank has (parallel, startFrom latestTime)
void setAsideUnevenTimes(const argList& args);

}

#endif
