/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Functions
    Foam::checkProcessorFolders
    Foam::setAsideUnevenTimes

Description
    The processor folders of a parallel run, before its Time is made.

    checkProcessorFolders: every rank has its folder; a missing one stops
    every rank with an error on the master that names it (OpenFOAM checks
    only for fewer ranks than the decomposition).

    setAsideUnevenTimes: before a run starts from its latest time, a time
    folder that
    some processor folders have and others lack was being written when the
    run was killed (each rank makes its own). OpenFOAM would stop with
    "Start time is not the same for all processors"; instead each rank
    renames its times later than the latest one that every rank has to
    <time>.incomplete (kept, not deleted), with a warning, and the run
    starts from the latest time of all ranks (which sphSolver passes over
    in turn if a rank has not finished writing it).

SourceFiles
    processorFolders.C

\*---------------------------------------------------------------------------*/

#ifndef processorFolders_H
#define processorFolders_H

#include "argList.H"

namespace Foam
{

//- Stop unless every rank has its processor folder (parallel)
void checkProcessorFolders(const argList& args);

//- Set aside the times not every rank has (parallel, startFrom latestTime)
void setAsideUnevenTimes(const argList& args);

}

#endif
