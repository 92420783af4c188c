/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphHdf5Format

Description
    writeFormats member hdf5: sphFoam.h5part (H5Part layout, one step per
    write time) and sphFoam.xmf (XDMF) in the case folder; in parallel every
    rank writes its particles into the file (parallel HDF5), after the
    ranks before it (every rank's fluid, then every rank's boundary
    particles).

SourceFiles
    sphHdf5Format.C

\*---------------------------------------------------------------------------*/

#ifndef sphHdf5Format_H
#define sphHdf5Format_H

#include "sphOutputFormat.H"

namespace Foam
{

class sphHdf5Format
:
    public sphOutputFormat
{
    std::vector<sphSeriesEntry> steps_;

public:

    TypeName("hdf5");

    sphHdf5Format(const Time& time, const bool continueSeries);

    string write
    (
        const sphParticles& fluid,
        const sphParticles& boundary
    ) override;
};

} // End namespace Foam

#endif
