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
      series VTK/sphFoam.pvd;
    - hdf5: sphFoam.h5part (H5Part layout, one step per write time) and
      sphFoam.xmf (XDMF) in the case folder.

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

    //- Whether any format beside the cloud is chosen
    bool active() const { return vtk_ || hdf5_; }

    //- Write the particles at the current time in the chosen formats
    //  into the case (in parallel the master, given every particle);
    //  returns what was written with its wall time, for the log
    string write(const sphParticles& fluid, const sphParticles& boundary);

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
