/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWallSurface.H"
#include "unitConversion.H"


bool Foam::sphWallSurface::alongLattice(const vector& n)
{
    static const scalar cosTurn = std::cos(degToRad(maxPlaneTurn));
    return cmptMax(cmptMag(n)) > cosTurn*mag(n);
}


Foam::sphWallSurface::sphWallSurface
(
    const polyMesh& mesh,
    const meshSearch& search,
    const boolList& wallPatches,
    const label emptyDir,
    const scalar plane,
    const scalar dx,
    const label nLayers
)
:
    wallPatches_(wallPatches)
{
    if (emptyDir >= 0)
    {
        followLines(mesh, search, emptyDir, plane, dx, nLayers);
    }
    else
    {
        followPlanes(mesh, search, dx, nLayers);
    }
}


void Foam::sphWallSurface::finish
(
    const scalar dx,
    const label nPieces,
    const char* what
)
{
    Info<< "Boundary particles along inclined or curved walls: "
        << points.size() << " in " << nPieces << " " << what << endl;

    if (points.size())
    {
        treeBoundBox pointBox(points);
        pointBox.min() -= vector::uniform(dx);
        pointBox.max() += vector::uniform(dx);
        tree_.reset
        (
            new indexedOctree<treeDataPoint>
            (
                treeDataPoint(points), pointBox, 8, 10, 3.0
            )
        );
    }
}


bool Foam::sphWallSurface::covers(const point& p) const
{
    if (faceSearch_.valid())
    {
        // Covered where the nearest wall point is the foot of the normal
        // to one of the planes through p (not on the plane's edge)
        const pointIndexHit hit =
            faceSearch_->tree().findNearest(p, reach2_);
        if (!hit.hit() || planeOf_[hit.index()] < 0)
        {
            return false;
        }
        const vector d = p - hit.hitPoint();
        return (d & planeNormal_[planeOf_[hit.index()]]) > 0.999*mag(d);
    }
    if (!edgeTree_.valid())
    {
        return false;
    }
    const pointIndexHit hit = edgeTree_->findNearest(p, reach2_);
    if (!hit.hit() || pieceOf_[hit.index()] < 0)
    {
        return false;
    }
    // Nearest to an end of the segment: covered where the piece goes on
    // through that end (the layers fan out across the joint), not at the
    // piece's own ends (a corner)
    const label s = hit.index();
    if (mag(hit.hitPoint() - edgePoints_[2*s]) < tolerance_)
    {
        return prev_[s] >= 0;
    }
    if (mag(hit.hitPoint() - edgePoints_[2*s + 1]) < tolerance_)
    {
        return next_[s] >= 0;
    }
    return true;
}


bool Foam::sphWallSurface::near(const point& p, const scalar radius) const
{
    return tree_.valid() && tree_->findNearest(p, sqr(radius)).hit();
}
