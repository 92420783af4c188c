/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    Reading and writing the state of an SPH run in an OpenFOAM case:

    - <time>/lagrangian/<cloud>/: the fluid particles as an OpenFOAM cloud
      (positions and coordinates as OpenFOAM writes them, origId) with the
      fields U, p, rho and what an exact restart needs: position (the exact
      location; the cloud's positions of a particle just outside the mesh
      are moved into the nearest cell), UPrev, rhoPrev, mass.
    - <time>/uniform/sphBoundary/{rho,rhoPrev}: boundary particle densities.
    - <time>/uniform/sphState: time, step and counters of the run.
    - VTK/<name>.vtk: boundary particles, legacy VTK that ParaView opens.

    Restart fields are written with 17 significant digits in ascii, so a
    restart continues bit for bit.

SourceFiles
    sphStateIO.C

\*---------------------------------------------------------------------------*/

#ifndef sphStateIO_H
#define sphStateIO_H

#include "fvMesh.H"
#include "meshSearch.H"
#include "sphParticles.H"
#include "septernion.H"
#include "dictionary.H"

namespace Foam
{
namespace sphStateIO
{
    //- The cell of the mesh (this rank's part) holding p, or -1: a walk
    //  from the seed cell if given (the particles come sorted by place),
    //  else or if the walk stops short, the octree
    label findCell(const meshSearch& search, const point& p, label seed);

    //- Write the fluid cloud at the current time; returns the number of
    //  particles whose cloud position had to be moved into the mesh.
    //  toMesh (if given) takes a position into the frame of the mesh as
    //  read (a mesh that moves as a whole: the cloud's cells are those of
    //  the tank at rest; the position field stays the particles' own)
    label writeCloud
    (
        const fvMesh& mesh,
        const meshSearch& search,
        const word& cloudName,
        const sphParticles& fluid,
        const septernion* toMesh = nullptr
    );

    //- Whether a cloud written by sphFoam exists at the current time
    bool cloudExists(const fvMesh& mesh, const word& cloudName);

    //- Read the fluid particles of the cloud at the current time
    void readCloud
    (
        const fvMesh& mesh,
        const word& cloudName,
        sphParticles& fluid
    );

    //- Write the densities of the boundary particles at the current time,
    //  every one (in parallel from all ranks) by id; read them by id
    //  into the given boundary particles
    void writeBoundary(const fvMesh& mesh, const sphParticles& boundary);
    void readBoundary(const fvMesh& mesh, sphParticles& boundary);

    //- Write and read the run's counters (uniform/sphState)
    void writeState(const fvMesh& mesh, const dictionary& state);
    dictionary readState(const fvMesh& mesh);

    //- Whether the current time has the run's state, which is written
    //  last: then the time is complete
    bool stateExists(const fvMesh& mesh);

    //- Write the boundary particles to <case>/VTK/<name>.vtk
    void writeBoundaryVTK
    (
        const fvMesh& mesh,
        const word& name,
        const sphParticles& boundary
    );
}
}

#endif
