/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Struct
    Foam::sphParticleArrays

Description
    Plain views of a set of particles for the VTK and HDF5 writers, which
    are compiled against those libraries without OpenFOAM's containers:
    the positions and ids, and the arrays the particle field table shows,
    by name.

\*---------------------------------------------------------------------------*/

#ifndef sphParticleArrays_H
#define sphParticleArrays_H

#include <cstddef>
#include <string>
#include <vector>

namespace Foam
{

//- One per-particle array: its name, components per particle and its
//  values (nComponents per particle in turn)
struct sphParticleArray
{
    std::string name;
    int nComponents;
    const double* values;
};

struct sphParticleArrays
{
    //- Number of particles
    std::size_t n;
    //- 3n coordinates (x, y, z of each particle in turn)
    const double* position;
    //- The arrays the particle field table shows (sphParticles::shown)
    std::vector<sphParticleArray> fields;
    const int* id;
    //- 0: fluid, 1: boundary
    int type;
};

//- One written time of a series
struct sphSeriesEntry
{
    double time;
    std::string file;
    std::size_t n;
};

} // End namespace Foam

#endif
