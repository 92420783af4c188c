/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphVtkFormat

Description
    writeFormats member vtk: VTK/sphFoam_<time>.vtp (all particles, every
    shown field) and the series VTK/sphFoam.pvd; in parallel every rank
    writes its particles to VTK/sphFoam_<time>/processor<N>.vtp and the
    master joins them in VTK/sphFoam_<time>.pvtp, which the series lists.

SourceFiles
    sphVtkFormat.C

\*---------------------------------------------------------------------------*/

#ifndef sphVtkFormat_H
#define sphVtkFormat_H

#include "sphOutputFormat.H"

namespace Foam
{

class sphVtkFormat
:
    public sphOutputFormat
{
    std::vector<sphSeriesEntry> series_;

    //- The VTK PolyData file of the current time
    void writeVtp
    (
        const fileName& path,
        const sphParticles& fluid,
        const sphParticles& boundary
    ) const;

public:

    TypeName("vtk");

    sphVtkFormat(const Time& time, const bool continueSeries);

    string write
    (
        const sphParticles& fluid,
        const sphParticles& boundary
    ) override;
};

} // End namespace Foam

#endif
