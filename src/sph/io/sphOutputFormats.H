/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphOutputFormats

Description
    The particle formats written besides the OpenFOAM cloud, chosen by
    `writeFormats (foam vtk hdf5);` in constant/sphProperties (any subset;
    the cloud, foam, is always written, since restarts read it): one member
    of the sphOutputFormat family per other name (vtk: sphVtkFormat, hdf5:
    sphHdf5Format). On a restart the series keep only the times up to the
    start time.

SourceFiles
    sphOutputFormats.C

\*---------------------------------------------------------------------------*/

#ifndef sphOutputFormats_H
#define sphOutputFormats_H

#include "sphSettings.H"
#include "sphOutputFormat.H"
#include "PtrList.H"

namespace Foam
{

class sphOutputFormats
{
    PtrList<sphOutputFormat> formats_;

    void select
    (
        const Time& time,
        const wordList& names,
        const bool continueSeries,
        const dictionary* dict
    );

public:

    //- The `writeFormats` entry of the settings (default (foam)); a
    //  restart continues their series from the start time
    sphOutputFormats(const Time& time, const sphSettings& settings);

    //- The given formats, with series started afresh (a converter)
    sphOutputFormats(const Time& time, const wordList& names);

    //- Write this rank's particles in every format at the current time
    //  (every rank calls it); returns the formats' part of the log line
    string write(const sphParticles& fluid, const sphParticles& boundary);
};

} // End namespace Foam

#endif
