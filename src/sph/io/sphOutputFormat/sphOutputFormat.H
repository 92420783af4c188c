/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphOutputFormat

Description
    A particle format written besides the OpenFOAM cloud at write times:
    the run-time selectable family of the names in `writeFormats`
    (sphOutputFormats), members vtk (sphVtkFormat) and hdf5
    (sphHdf5Format). A new format is a class derived from this one with
    TypeName("name") and addToRunTimeSelectionTable(sphOutputFormat,
    member, time).

SourceFiles
    sphOutputFormat.C

\*---------------------------------------------------------------------------*/

#ifndef sphOutputFormat_H
#define sphOutputFormat_H

#include "sphParticles.H"
#include "sphParticleArrays.H"
#include "Time.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class sphOutputFormat
{
protected:

    const Time& time_;

    //- The particles as the writers take them: positions, identifiers
    //  and the fields the field table shows; type 0 fluid, 1 boundary
    static sphParticleArrays arrays
    (
        const sphParticles& particles,
        const int type
    );

public:

    TypeName("sphOutputFormat");

    //- Constructed for a run's time; continueSeries: a restart keeps the
    //  series' times up to the start time (otherwise it starts afresh)
    declareRunTimeSelectionTable
    (
        autoPtr,
        sphOutputFormat,
        time,
        (const Time& time, const bool continueSeries),
        (time, continueSeries)
    );

    explicit sphOutputFormat(const Time& time)
    :
        time_(time)
    {}

    virtual ~sphOutputFormat() = default;

    //- The format of that name; an unknown one stops with the valid names
    //  (of dict's writeFormats entry where dict is given)
    static autoPtr<sphOutputFormat> New
    (
        const word& name,
        const Time& time,
        const bool continueSeries,
        const dictionary* dict
    );

    //- Write this rank's particles at the current time (every rank calls
    //  it); returns its part of the write's log line (", vtk 0.01 s")
    virtual string write
    (
        const sphParticles& fluid,
        const sphParticles& boundary
    ) = 0;
};

} // End namespace Foam

#endif
