/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphVTKWriter

Description
    VTK output written with the VTK library: a .vtp PolyData file per time
    with all particles (fluid and boundary, told apart by `type`) and every
    particle field, binary, appended and zlib compressed; in parallel one
    such piece per rank and a .pvtp that joins them; and a .pvd time series
    so that ParaView plays a run with one open.

SourceFiles
    sphVTKWriter.C

\*---------------------------------------------------------------------------*/

#ifndef sphVTKWriter_H
#define sphVTKWriter_H

#include "sphParticleArrays.H"

namespace Foam
{
namespace sphVTKWriter
{
    //- Write the particle sets into one PolyData file
    void writeVtp
    (
        const std::string& path,
        const double time,
        const std::vector<sphParticleArrays>& sets
    );

    //- Write the parallel PolyData file (.pvtp) of pieces written by
    //  writeVtp (file names relative to the .pvtp), whose sets carry the
    //  arrays fields (their names and components)
    void writePvtp
    (
        const std::string& path,
        const std::vector<std::string>& pieces,
        const std::vector<sphParticleArray>& fields
    );

    //- Write a ParaView collection (.pvd) of the series
    void writePvd
    (
        const std::string& path,
        const std::vector<sphSeriesEntry>& entries
    );

    //- Entries of an existing .pvd (none if there is no such file)
    std::vector<sphSeriesEntry> readPvd(const std::string& path);
}
}

#endif
