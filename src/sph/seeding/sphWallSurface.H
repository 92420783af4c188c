/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphWallSurface

Description
    Boundary particles that follow the inclined and curved walls. A wall
    along a lattice axis gets lattice boundary particles (the lattice is
    then exact); behind any other wall face a lattice is a staircase whose
    particles are not dx apart along the wall and not in columns along its
    normal.

    2D: the wall faces that are not along a lattice axis are chained into
    pieces (split where the wall turns by more than maxTurn, and where it
    meets a wall along the lattice), each piece is sampled at a spacing
    near dx along its length, and nLayers particles are placed under each
    sample along the wall normal, at (k + 1/2) dx. On a curved piece the
    normal is interpolated between the bisectors at the faces' joints, so
    that the layers fan out without gaps.

    3D: the wall faces that are not along a lattice axis are grouped into
    planes (normals within maxPlaneTurn, offsets within a hundredth of
    dx); each plane at least minPlaneWidth wide both ways is sampled on a
    square grid of spacing near dx in its own axes (one of them the lattice
    axis most nearly in the plane, so that a wall extruded along an axis
    keeps the lattice's rows along it), with nLayers particles under each
    sample along the normal. Curved walls in 3D (many narrow planes) keep
    the lattice.

    A particle is kept only where its nearest wall face is one of its own
    piece's and it lies outside the mesh: at a corner where the solid is
    convex the layers of two walls overlap, and each keeps its own side.
    Where the solid is concave (the wedge behind a corner) the seeding
    fills from the lattice (see sphSeeding).

    The faces are gathered from every rank and ordered by their points, so
    the particles, their order and their ids are the same on any number
    of ranks.

SourceFiles
    sphWallSurface.C
    sphWallSurface2D.C
    sphWallSurface3D.C

\*---------------------------------------------------------------------------*/

#ifndef sphWallSurface_H
#define sphWallSurface_H

#include "polyMesh.H"
#include "meshSearch.H"
#include "indexedOctree.H"
#include "treeDataPoint.H"
#include "treeDataEdge.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"

namespace Foam
{

class sphWallSurface
{
public:

    //- Largest turn between two wall faces of one piece (2D) [degrees]
    static constexpr scalar maxTurn = 15;

    //- Largest turn between two wall faces of one plane (3D) [degrees]
    static constexpr scalar maxPlaneTurn = 1;

    //- Narrowest plane that gets surface particles (3D), in dx
    static constexpr scalar minPlaneWidth = 2;

    //- Whether a wall with normal n is a plane of the lattice (within
    //  maxPlaneTurn: a snappyHexMesh wall along an axis is not exactly so)
    static bool alongLattice(const vector& n);

    // Results

        //- The boundary particles, their points on the wall and patches
        pointField points;
        pointField wallPoints;
        labelList patches;

    // Constructors

        //- The surface particles of the mesh's wall patches (a flag per
        //  patch); plane is the lattice plane's coordinate in the empty
        //  direction of a 2D case (emptyDir < 0: a 3D case)
        sphWallSurface
        (
            const polyMesh& mesh,
            const meshSearch& search,
            const boolList& wallPatches,
            const label emptyDir,
            const scalar plane,
            const scalar dx,
            const label nLayers
        );

        //- Not copyable: the search holds a reference to the points
        sphWallSurface(const sphWallSurface&) = delete;
        void operator=(const sphWallSurface&) = delete;

    // Member Functions

        //- Whether the surface particles cover p: its nearest wall point
        //  lies on a piece, not at one of the piece's ends or edges
        //  (behind a corner the lattice fills)
        bool covers(const point& p) const;

        //- Whether a surface particle lies closer than radius to p
        bool near(const point& p, const scalar radius) const;


private:

    // 2D: chains of wall segments

        //- Place the particles along the inclined lines of a 2D case
        void followLines
        (
            const polyMesh& mesh,
            const meshSearch& search,
            const label emptyDir,
            const scalar plane,
            const scalar dx,
            const label nLayers
        );

        //- The wall faces of every rank as segments (two points each) and
        //  the search over them
        pointField edgePoints_;
        edgeList edges_;
        autoPtr<indexedOctree<treeDataEdge>> edgeTree_;
        scalar reach2_ = 0;
        scalar tolerance_ = 0;

        //- Piece of each segment (-1: along the lattice), the next and
        //  previous segment of its piece (-1: none)
        labelList pieceOf_;
        labelList next_;
        labelList prev_;

    // 3D: planes of wall faces

        //- Place the particles on the inclined planes of a 3D case
        void followPlanes
        (
            const polyMesh& mesh,
            const meshSearch& search,
            const scalar dx,
            const label nLayers
        );

        //- The wall faces of every rank as triangles, the search over
        //  them, the plane of each triangle (-1: none) and the planes'
        //  normals (out of the fluid)
        autoPtr<triSurface> faces_;
        autoPtr<triSurfaceSearch> faceSearch_;
        labelList planeOf_;
        List<vector> planeNormal_;

    //- Which patches are walls
    const boolList& wallPatches_;

    //- Search over the surface particles
    autoPtr<indexedOctree<treeDataPoint>> tree_;

    //- Build the search over the particles and say how many there are
    void finish(const scalar dx, const label nPieces, const char* what);
};

} // End namespace Foam

#endif
