/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphSeeding

Description
    Seeds SPH particles from an OpenFOAM case: fluid particles on a lattice
    of spacing dx wherever the volume fraction (0/alpha.water from
    setFields) is above 0.5, and dynamic boundary particles on the same
    lattice in the layers behind every patch of type wall (corners and
    holes in the mesh included). Patches of other types (the atmosphere)
    are left open. The lattice starts dx/2 inside the mesh's bounding box,
    so fluid and boundary particles are dx apart at walls aligned with it.

    2D cases (one cell thick with empty patches) get a single lattice plane
    at the middle of the empty direction.

SourceFiles
    sphSeeding.C

\*---------------------------------------------------------------------------*/

#ifndef sphSeeding_H
#define sphSeeding_H

#include "fvMesh.H"
#include "volFields.H"
#include "meshSearch.H"
#include "sphDomainMask.H"
#include "sphInflow.H"
#include "Map.H"

namespace Foam
{

class sphSeeding
{
public:

    //- How points are located in the mesh's cells: face planes where every
    //  cell is convex with flat faces, else the tet decomposition (said in
    //  the log)
    static polyMesh::cellDecomposition pointLocation(const polyMesh& mesh);

    // Results

        //- 2 or 3
        label nDims;

        //- The empty direction of a 2D case (-1 in 3D)
        label emptyDir;

        //- Thickness along the empty direction (1 in 3D)
        scalar depth;

        //- The fluid points this rank seeds (all in serial), and their
        //  ids: the index of the lattice point, the same on any number of
        //  ranks
        pointField fluidPoints;
        labelList fluidIds;
        //- Every boundary point (on every rank) and their ids
        pointField boundaryPoints;
        labelList boundaryIds;

        //- Which patches are walls (sphWallPatches)
        boolList wallPatches;

        //- The inlets (sphOpenPatches), and the points of their buffers
        //  (on the master), their ids and inlet patches
        List<sphInlet> inlets;
        pointField bufferPoints;
        labelList bufferIds;
        labelList bufferPatches;

        //- Wall patch of each boundary point (its nearest wall face's)
        labelList boundaryPatches;

        //- Nearest point of the wall faces to each boundary point
        pointField boundaryWallPoints;

        //- Water volume of the alpha field (per unit depth in 2D)
        scalar waterVolume;

        //- The lattice and which of its voxels lie inside the mesh
        sphDomainMask mask;
        //- The rank whose mesh holds each lattice point (-1 outside)
        labelList latticeRank;
        //- 1 for the lattice points that hold water (seeding only)
        List<char> water;

    // Constructors

        //- Seed with nLayers boundary layers. alpha may be null: then only
        //  the boundary particles and the mask are made (a restart).
        //  dict is the settings dictionary named in errors about dx; search
        //  locates the lattice points in the mesh (pointLocation).
        //  drawnBack: the wall patches that move by a displacement, and how
        //  far each goes back behind its faces at rest; the still walls'
        //  layers reach under the water that follows it (a piston's floor),
        //  and the corners beside it are the still walls'.
        sphSeeding
        (
            const fvMesh& mesh,
            const meshSearch& search,
            const dictionary& dict,
            const scalar dx,
            const label nLayers,
            const volScalarField* alpha,
            const Map<scalar>& drawnBack = Map<scalar>()
        );

    // Member Functions

        //- Box holding every lattice point (collapsed in the empty direction)
        boundBox latticeBox() const;

        //- Whether a water point of the lattice lies within radius of p
        bool nearWater(const point& p, const scalar radius) const;


private:

        scalar dx_;

        //- The inlets' buffer points, from the water beside each at the
        //  start
        void seedBuffers(const fvMesh& mesh, const volScalarField& alpha);
};

} // End namespace Foam

#endif
