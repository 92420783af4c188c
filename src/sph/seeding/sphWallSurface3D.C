/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWallSurface.H"
#include "unitConversion.H"
#include "fromEveryRank.H"
#include <algorithm>

namespace
{

//- x, then y, then z
bool lexLess(const Foam::point& p, const Foam::point& q)
{
    return
        p.x() < q.x()
     || (p.x() == q.x() && (p.y() < q.y() || (p.y() == q.y() && p.z() < q.z())));
}

//- A wall face of any rank: its points, from its smallest one on (so that
//  it reads the same on any decomposition), and its patch
struct gatheredFace
{
    Foam::label start;
    Foam::label size;
    Foam::label patch;
};

//- An inclined plane of wall faces
struct wallPlane
{
    Foam::vector refNormal;
    Foam::scalar refOffset;
    Foam::vector area = Foam::Zero;
    Foam::vector areaCentre = Foam::Zero;
    Foam::scalar magArea = 0;
};

}


namespace Foam
{
namespace
{

//- Every rank's wall faces (their points from each face's smallest one,
//  ordered by their points: the same on any number of ranks); false, and
//  nothing gathered, if every wall runs along the lattice
bool gatherFaces
(
    const polyMesh& mesh,
    const boolList& wallPatches,
    pointField& facePoints,
    List<gatheredFace>& faces
)
{
    // This rank's wall faces, each from its smallest point on
    DynamicList<point> myPoints;
    DynamicList<label> mySizes;
    DynamicList<label> myPatches;
    bool anyInclined = false;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!wallPatches[pp.index()])
        {
            continue;
        }
        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            const face& f = mesh.faces()[facei];
            label first = 0;
            forAll(f, j)
            {
                if (lexLess(mesh.points()[f[j]], mesh.points()[f[first]]))
                {
                    first = j;
                }
            }
            forAll(f, j)
            {
                myPoints.append(mesh.points()[f[(first + j) % f.size()]]);
            }
            mySizes.append(f.size());
            myPatches.append(pp.index());
            anyInclined =
                anyInclined || !sphWallSurface::alongLattice(mesh.faceAreas()[facei]);
        }
    }
    // Walls all along the lattice (boxes): nothing to gather or place
    if (!returnReduce(anyInclined, orOp<bool>()))
    {
        return false;
    }

    // Every rank's, ordered by their points (the same on any number of
    // ranks: every face is on one rank)
    facePoints = fromEveryRank<point>(myPoints);
    const labelList sizes(fromEveryRank<label>(mySizes));
    const labelList facePatches(fromEveryRank<label>(myPatches));
    faces.setSize(sizes.size());
    {
        label at = 0;
        forAll(faces, i)
        {
            faces[i] = gatheredFace{at, sizes[i], facePatches[i]};
            at += sizes[i];
        }
    }
    std::sort
    (
        faces.begin(), faces.end(),
        [&](const gatheredFace& x, const gatheredFace& y)
        {
            for (label j = 0; j < min(x.size, y.size); ++j)
            {
                const point& p = facePoints[x.start + j];
                const point& q = facePoints[y.start + j];
                if (p != q)
                {
                    return lexLess(p, q);
                }
            }
            return x.size < y.size;
        }
    );
    return true;
}


//- The inclined faces grouped into planes (planeOfFace: -1 for a face
//  along the lattice)
void groupPlanes
(
    const List<gatheredFace>& faces,
    const pointField& facePoints,
    const scalar offsetTolerance,
    DynamicList<wallPlane>& planes,
    labelList& planeOfFace
)
{
    // Area vector (out of the fluid) and centre of each face
    const label nFaces = faces.size();
    List<vector> faceArea(nFaces, Zero);
    List<point> faceCentre(nFaces, Zero);
    forAll(faces, fi)
    {
        const gatheredFace& f = faces[fi];
        for (label j = 0; j < f.size; ++j)
        {
            const point& a = facePoints[f.start + j];
            const point& b = facePoints[f.start + (j + 1) % f.size];
            faceArea[fi] += 0.5*(a ^ b);
            faceCentre[fi] += a/f.size;
        }
    }

    // Inclined faces grouped into planes, each joining the first plane
    // whose normal and offset it shares
    const scalar cosTurn =
        std::cos(degToRad(sphWallSurface::maxPlaneTurn));
    planeOfFace.setSize(nFaces, -1);
    forAll(faces, fi)
    {
        const vector& A = faceArea[fi];
        if (mag(A) < VSMALL || sphWallSurface::alongLattice(A))
        {
            continue;
        }
        const vector n = normalised(A);
        label pi = 0;
        for (; pi < planes.size(); ++pi)
        {
            const wallPlane& P = planes[pi];
            if
            (
                (n & P.refNormal) > cosTurn
             && mag((faceCentre[fi] & P.refNormal) - P.refOffset)
              < offsetTolerance
            )
            {
                break;
            }
        }
        if (pi == planes.size())
        {
            wallPlane P;
            P.refNormal = n;
            P.refOffset = faceCentre[fi] & n;
            planes.append(P);
        }
        wallPlane& P = planes[pi];
        P.area += A;
        P.areaCentre += mag(A)*faceCentre[fi];
        P.magArea += mag(A);
        planeOfFace[fi] = pi;
    }
}


//- Each plane's normal N, axes e1 and e2 in it, offset along N and
//  extent lo to hi along the axes
void planeFrames
(
    const UList<wallPlane>& planes,
    const List<gatheredFace>& faces,
    const pointField& facePoints,
    const labelList& planeOfFace,
    List<vector>& N,
    List<vector>& e1,
    List<vector>& e2,
    scalarList& offset,
    List<vector2D>& lo,
    List<vector2D>& hi
)
{
    // Each plane's axes: e1 the lattice axis most nearly in the plane,
    // made normal to it, e2 across; its extent along them
    const label nPlanes = planes.size();
    N.setSize(nPlanes);
    e1.setSize(nPlanes);
    e2.setSize(nPlanes);
    offset.setSize(nPlanes);
    lo.setSize(nPlanes, vector2D(VGREAT, VGREAT));
    hi.setSize(nPlanes, vector2D(-VGREAT, -VGREAT));
    forAll(planes, pi)
    {
        N[pi] = normalised(planes[pi].area);
        offset[pi] = (planes[pi].areaCentre/planes[pi].magArea) & N[pi];
        direction d = 0;
        for (direction c = 1; c < 3; ++c)
        {
            if (mag(N[pi][c]) < mag(N[pi][d]))
            {
                d = c;
            }
        }
        vector axis(Zero);
        axis[d] = 1;
        e1[pi] = normalised(axis - N[pi][d]*N[pi]);
        e2[pi] = N[pi] ^ e1[pi];
    }
    forAll(faces, fi)
    {
        const label pi = planeOfFace[fi];
        if (pi < 0)
        {
            continue;
        }
        for (label j = 0; j < faces[fi].size; ++j)
        {
            const point& p = facePoints[faces[fi].start + j];
            const vector2D ab(p & e1[pi], p & e2[pi]);
            lo[pi] = min(lo[pi], ab);
            hi[pi] = max(hi[pi], ab);
        }
    }
}


//- Candidate particles: each used plane sampled on a grid of spacing near
//  dx, nLayers of them under each sample; their planes (as used numbers
//  them) and depths
void samplePlanes
(
    const labelList& used,
    const List<vector>& N,
    const List<vector>& e1,
    const List<vector>& e2,
    const scalarList& offset,
    const List<vector2D>& lo,
    const List<vector2D>& hi,
    const scalar dx,
    const label nLayers,
    DynamicList<point>& cand,
    DynamicList<label>& candPlane,
    DynamicList<scalar>& candDepth
)
{
    // Each plane sampled on a grid of spacing near dx, with nLayers under
    // each sample along the normal
    forAll(used, pi)
    {
        if (used[pi] < 0)
        {
            continue;
        }
        const vector2D L = hi[pi] - lo[pi];
        const label na = max(label(1), label(std::round(L.x()/dx)));
        const label nb = max(label(1), label(std::round(L.y()/dx)));
        for (label i = 0; i < na; ++i)
        for (label j = 0; j < nb; ++j)
        {
            const point w =
                (lo[pi].x() + (i + 0.5)*L.x()/na)*e1[pi]
              + (lo[pi].y() + (j + 0.5)*L.y()/nb)*e2[pi]
              + offset[pi]*N[pi];
            for (label k = 0; k < nLayers; ++k)
            {
                const scalar depth = (k + 0.5)*dx;
                cand.append(w + depth*N[pi]);
                candPlane.append(used[pi]);
                candDepth.append(depth);
            }
        }
    }
}

} // End anonymous namespace
} // End namespace Foam


void Foam::sphWallSurface::followPlanes
(
    const polyMesh& mesh,
    const meshSearch& search,
    const scalar dx,
    const label nLayers
)
{
    pointField facePoints;
    List<gatheredFace> faces;
    if (!gatherFaces(mesh, wallPatches_, facePoints, faces))
    {
        // Walls all along the lattice (boxes): nothing to place
        return;
    }
    const scalar offsetTolerance = 0.01*dx;
    DynamicList<wallPlane> planes;
    labelList planeOfFace;
    groupPlanes(faces, facePoints, offsetTolerance, planes, planeOfFace);
    const label nPlanes = planes.size();
    List<vector> N, e1, e2;
    scalarList offset;
    List<vector2D> lo, hi;
    planeFrames
    (
        planes, faces, facePoints, planeOfFace, N, e1, e2, offset, lo, hi
    );

    // Planes narrower than minPlaneWidth (the facets of a curved wall)
    // keep the lattice; the others are numbered in order
    labelList used(nPlanes, -1);
    label nUsed = 0;
    forAll(planes, pi)
    {
        const vector2D L = hi[pi] - lo[pi];
        if (min(L.x(), L.y()) >= minPlaneWidth*dx)
        {
            used[pi] = nUsed++;
        }
    }
    if (nUsed == 0)
    {
        Info<< "Boundary particles along inclined or curved walls: none"
            << " (the " << nPlanes << " inclined plane(s) are narrower than "
            << minPlaneWidth << " dx: the lattice stands behind them)"
            << endl;
        return;
    }
    planeNormal_.setSize(nUsed);
    forAll(planes, pi)
    {
        if (used[pi] >= 0)
        {
            planeNormal_[used[pi]] = N[pi];
        }
    }

    // The faces as triangles, for the nearest wall of any point, with
    // the plane (-1: none) and the patch of each
    DynamicList<label> patchOfTri;
    {
        List<labelledTri> tris;
        DynamicList<labelledTri> all;
        DynamicList<label> planeOfTri;
        forAll(faces, fi)
        {
            const gatheredFace& f = faces[fi];
            const label pi = planeOfFace[fi] < 0 ? -1 : used[planeOfFace[fi]];
            for (label j = 1; j + 1 < f.size; ++j)
            {
                all.append
                (
                    labelledTri(f.start, f.start + j, f.start + j + 1, 0)
                );
                planeOfTri.append(pi);
                patchOfTri.append(f.patch);
            }
        }
        tris.transfer(all);
        planeOf_.transfer(planeOfTri);
        faces_.reset(new triSurface(tris, facePoints));
        faceSearch_.reset(new triSurfaceSearch(faces_()));
    }
    // Lattice points behind a plane lie up to nLayers dx along each axis
    // from the wall
    reach2_ = 3*sqr((nLayers + 1)*dx);

    DynamicList<point> cand;
    DynamicList<label> candPlane;
    DynamicList<scalar> candDepth;
    samplePlanes
    (
        used, N, e1, e2, offset, lo, hi, dx, nLayers,
        cand, candPlane, candDepth
    );

    // Kept where the nearest wall point is the foot of the candidate on
    // its own plane (not past the plane's edge, not through a thin solid)
    // and outside the mesh on every rank
    DynamicList<char> inMesh(cand.size());
    for (const point& c : cand)
    {
        inMesh.append(search.findCell(c) >= 0);
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(inMesh, maxEqOp<char>());
        Pstream::listCombineScatter(inMesh);
    }
    const indexedOctree<treeDataTriSurface>& tree = faceSearch_->tree();
    const scalar candReach2 = sqr((nLayers + 1)*dx);
    DynamicList<point> kept;
    DynamicList<point> keptWall;
    DynamicList<label> keptPatch;
    forAll(cand, c)
    {
        if (inMesh[c])
        {
            continue;
        }
        const pointIndexHit hit = tree.findNearest(cand[c], candReach2);
        if
        (
            hit.hit() && planeOf_[hit.index()] == candPlane[c]
         && mag(mag(hit.hitPoint() - cand[c]) - candDepth[c])
          < offsetTolerance
        )
        {
            kept.append(cand[c]);
            keptWall.append(hit.hitPoint());
            keptPatch.append(patchOfTri[hit.index()]);
        }
    }
    points.transfer(kept);
    wallPoints.transfer(keptWall);
    patches.transfer(keptPatch);
    finish(dx, nUsed, "plane(s)");
}


// ************************************************************************* //
