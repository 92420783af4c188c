/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphH5PartWriter

Description
    HDF5 output written with the HDF5 library, in the H5Part layout: one file
    per run, a group Step#<n> per written time with the attribute TimeValue
    and datasets x, y, z, Ux, Uy, Uz, p, rho, mass, id and type (0 fluid,
    1 boundary), chunked and deflate-compressed; in parallel every rank
    writes its particles into the one file (parallel HDF5, MPI-IO). Each
    write opens the file, appends its step and closes it, so a run that is
    killed leaves every step written before it readable. An XDMF file beside it (rewritten, then
    renamed into place, at each write) lets ParaView and VisIt open the
    series without plugins.

SourceFiles
    sphH5PartWriter.C

\*---------------------------------------------------------------------------*/

#ifndef sphH5PartWriter_H
#define sphH5PartWriter_H

#include "sphParticleArrays.H"

namespace Foam
{
namespace sphH5PartWriter
{
    //- Where a step goes and where this rank's particles go in it: the
    //  sets of every rank one after the other, set by set (every rank's
    //  fluid, then every rank's boundary), as a serial file has them
    struct stepLayout
    {
        //- The step's number, and whether the file is to be created (in
        //  parallel the master's answers, on every rank)
        int number;
        bool create;
        //- Written by every rank of MPI_COMM_WORLD at once (MPI-IO)
        bool parallel;
        //- Per set: this rank's first particle in the set over all
        //  ranks, and the particles of the set over all ranks
        std::vector<std::size_t> offset;
        std::vector<std::size_t> total;
    };

    //- The layout of the next step of a file written by one process
    stepLayout serialLayout
    (
        const std::string& path,
        const std::vector<sphParticleArrays>& sets
    );

    //- Append a step (file created if layout says); every rank of a
    //  parallel layout calls it; returns the step's entry (file holds the
    //  group name)
    sphSeriesEntry appendStep
    (
        const std::string& path,
        const double time,
        const std::vector<sphParticleArrays>& sets,
        const stepLayout& layout
    );

    //- The steps of an existing file, in order (none if there is no file);
    //  steps later than keepUntil are deleted first (a restart)
    std::vector<sphSeriesEntry> steps
    (
        const std::string& path,
        const double keepUntil
    );

    //- Write the XDMF description of the steps of h5File, whose sets
    //  carry the arrays fields (their names and components)
    void writeXdmf
    (
        const std::string& xmfPath,
        const std::string& h5File,
        const std::vector<sphSeriesEntry>& steps,
        const std::vector<sphParticleArray>& fields
    );
}
}

#endif
