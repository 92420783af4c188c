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
    the cloud is always written, since restarts read it):

    - vtk: VTK/sphFoam_<time>.vtp (all particles, every field) and the
      series VTK/sphFoam.pvd; in parallel every rank writes its particles
      to VTK/sphFoam_<time>/processor<N>.vtp and the master joins them
      in VTK/sphFoam_<time>.pvtp, which the series lists;
    - hdf5: sphFoam.h5part (H5Part layout, one step per write time) and
      sphFoam.xmf (XDMF) in the case folder; in parallel every rank writes
      its particles into the file (parallel HDF5), after the ranks before
      it (every rank's fluid, then every rank's boundary particles).

    On a restart the series keep only the times up to the start time.

SourceFiles
    sphOutputFormats.C

\*---------------------------------------------------------------------------*/

#ifndef sphOutputFormats_H
#define sphOutputFormats_H

#include "sphSettings.H"
#include "sphParticles.H"
#include "Time.H"
#include "sphParticleArrays.H"

namespace Foam
{

class sphOutputFormats
{
    const Time& time_;
    bool vtk_;
    bool hdf5_;
    std::vector<sphSeriesEntry> vtkSeries_;
    std::vector<sphSeriesEntry> h5Steps_;

public:

    //- The valid names of writeFormats
    static const wordList names;

    //- The formats of writeFormats in dict; a restart continues their
    //  series from the start time
    //- The `writeFormats` entry of the settings (default (foam))
    sphOutputFormats(const Time& time, const sphSettings& settings);

    //- The given formats, with series started afresh (a converter)
    sphOutputFormats(const Time& time, const wordList& formats);

private:

    void select(const wordList& formats, const dictionary* dict);

public:

    //- Write the VTK files of the current time, given this rank's
    //  particles (every rank calls it); returns the wall time, for the log
    string writeVtk(const sphParticles& fluid, const sphParticles& boundary);

    //- Write the HDF5 step of the current time, given this rank's
    //  particles (every rank calls it: one file, parallel HDF5); returns
    //  the wall time, for the log
    string writeHdf5(const sphParticles& fluid, const sphParticles& boundary);

    //- The VTK PolyData file of one time (for sphToVTK too)
    static void writeVtp
    (
        const fileName& path,
        const scalar time,
        const sphParticles& fluid,
        const sphParticles& boundary
    );
};

} // End namespace Foam

#endif
