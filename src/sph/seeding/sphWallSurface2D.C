/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWallSurface.H"
#include "unitConversion.H"
#include "fromEveryRank.H"
#include <algorithm>
#include <map>

namespace
{

//- A wall face of a 2D case as a segment in the lattice plane, from a to
//  b, the wall normal (out of the fluid) on its right
struct wallSegment
{
    Foam::point a;
    Foam::point b;
    Foam::label patch;
};

}


namespace Foam
{
namespace
{

//- The normal on the right of a segment from a to b, in the lattice plane
//  of directions u and v
vector rightNormal
(
    const point& a,
    const point& b,
    const direction u,
    const direction v
)
{
    vector n(Zero);
    n[u] = b[v] - a[v];
    n[v] = a[u] - b[u];
    return normalised(n);
}


//- Every rank's wall faces of a 2D case as segments in the lattice plane
//  (at plane along emptyDir), the fluid on their left, ordered by their
//  points; none if every wall runs along the lattice
List<wallSegment> gatherSegments
(
    const polyMesh& mesh,
    const boolList& wallPatches,
    const label emptyDir,
    const scalar plane
)
{
    const direction u = (emptyDir + 1) % 3;
    const direction v = (emptyDir + 2) % 3;

    // This rank's wall faces as segments: each face spans the empty
    // direction, its points on the front side are the segment's ends
    const scalar mid =
        0.5*(mesh.bounds().min()[emptyDir] + mesh.bounds().max()[emptyDir]);
    DynamicList<wallSegment> mine;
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
            DynamicList<point> ends(2);
            for (const label pointi : mesh.faces()[facei])
            {
                point q = mesh.points()[pointi];
                if (q[emptyDir] < mid)
                {
                    q[emptyDir] = plane;
                    ends.append(q);
                }
            }
            if (ends.size() != 2)
            {
                FatalErrorInFunction
                    << "Wall face " << facei << " of patch " << pp.name()
                    << " has " << ends.size() << " points on the front of"
                    << " the 2D mesh, not 2: a 2D mesh is one cell thick"
                    << " with every wall face spanning it" << exit(FatalError);
            }
            vector area(mesh.faceAreas()[facei]);
            area[emptyDir] = 0;
            wallSegment s{ends[0], ends[1], pp.index()};
            if ((rightNormal(s.a, s.b, u, v) & area) < 0)
            {
                std::swap(s.a, s.b);
            }
            anyInclined = anyInclined || !sphWallSurface::alongLattice(rightNormal(s.a, s.b, u, v));
            mine.append(s);
        }
    }
    // Walls all along the lattice (boxes): nothing to gather or place
    if (!returnReduce(anyInclined, orOp<bool>()))
    {
        return List<wallSegment>();
    }

    // Every rank's, ordered by their points (the same on any number of
    // ranks: every face is on one rank)
    List<point> ends;
    labelList owners;
    {
        List<point> e(2*mine.size());
        labelList o(mine.size());
        forAll(mine, i)
        {
            e[2*i] = mine[i].a;
            e[2*i + 1] = mine[i].b;
            o[i] = mine[i].patch;
        }
        ends = fromEveryRank(e);
        owners = fromEveryRank(o);
    }
    List<wallSegment> segs(owners.size());
    forAll(segs, i)
    {
        segs[i] = wallSegment{ends[2*i], ends[2*i + 1], owners[i]};
    }
    auto before = [&](const point& p, const point& q)
    {
        return p[u] < q[u] || (p[u] == q[u] && p[v] < q[v]);
    };
    std::sort
    (
        segs.begin(), segs.end(),
        [&](const wallSegment& x, const wallSegment& y)
        {
            return before(x.a, y.a) || (x.a == y.a && before(x.b, y.b));
        }
    );
    return segs;
}


//- The pieces: chains of consecutive inclined segments in the lattice
//  plane of directions u and v (next and prev of each segment in its
//  piece, -1 for none; pieceOf each segment's piece, -1 along the
//  lattice; closed: whether a piece is a loop)
void chainPieces
(
    const List<wallSegment>& segs,
    const direction u,
    const direction v,
    const List<vector>& normal,
    const List<bool>& inclined,
    labelList& next,
    labelList& prev,
    labelList& pieceOf,
    DynamicList<labelList>& pieces,
    DynamicList<bool>& closed
)
{
    // Consecutive inclined segments that turn by at most maxTurn belong
    // to one piece
    typedef std::pair<scalar, scalar> key;
    auto keyOf = [&](const point& p) { return key(p[u], p[v]); };
    std::map<key, label> startsAt;
    forAll(segs, s)
    {
        startsAt.emplace(keyOf(segs[s].a), s);
    }
    const scalar cosMaxTurn = std::cos(degToRad(sphWallSurface::maxTurn));
    const label nSegs = segs.size();
    next.setSize(nSegs, -1);
    prev.setSize(nSegs, -1);
    forAll(segs, s)
    {
        const auto iter = startsAt.find(keyOf(segs[s].b));
        if (iter == startsAt.end())
        {
            continue;
        }
        const label t = iter->second;
        if
        (
            inclined[s] && inclined[t] && t != s
         && (normal[s] & normal[t]) >= cosMaxTurn
        )
        {
            next[s] = t;
            prev[t] = s;
        }
    }
    pieceOf.setSize(nSegs, -1);
    auto walk = [&](const label first)
    {
        DynamicList<label> chain;
        label s = first;
        do
        {
            pieceOf[s] = pieces.size();
            chain.append(s);
            s = next[s];
        } while (s >= 0 && s != first);
        closed.append(s == first);
        pieces.append(labelList(std::move(chain)));
    };
    forAll(segs, s)
    {
        if (inclined[s] && prev[s] < 0)
        {
            walk(s);
        }
    }
    forAll(segs, s)
    {
        // What is left are closed loops
        if (inclined[s] && pieceOf[s] < 0)
        {
            walk(s);
        }
    }
}


//- Candidate particles: each piece sampled at a spacing near dx, nLayers
//  of them under each sample; their wall points, pieces, patches and
//  depths
void samplePieces
(
    const List<wallSegment>& segs,
    const List<vector>& normal,
    const UList<labelList>& pieces,
    const UList<bool>& closed,
    const scalar dx,
    const label nLayers,
    DynamicList<point>& cand,
    DynamicList<point>& candWall,
    DynamicList<label>& candPiece,
    DynamicList<label>& candPatch,
    DynamicList<scalar>& candDepth
)
{
    // Each piece sampled at a spacing near dx, with nLayers under each
    // sample along the normal interpolated between the joints' bisectors
    forAll(pieces, piecei)
    {
        const labelList& chain = pieces[piecei];
        const label m = chain.size();
        List<vector> joint(m + 1);
        for (label j = 1; j < m; ++j)
        {
            joint[j] = normalised(normal[chain[j - 1]] + normal[chain[j]]);
        }
        if (closed[piecei])
        {
            joint[0] = joint[m] =
                normalised(normal[chain[m - 1]] + normal[chain[0]]);
        }
        else
        {
            joint[0] = normal[chain[0]];
            joint[m] = normal[chain[m - 1]];
        }
        scalarList start(m + 1, scalar(0));
        for (label j = 0; j < m; ++j)
        {
            const wallSegment& sg = segs[chain[j]];
            start[j + 1] = start[j] + mag(sg.b - sg.a);
        }
        const label nSamples = max(label(1), label(std::round(start[m]/dx)));
        const scalar ds = start[m]/nSamples;
        label j = 0;
        for (label i = 0; i < nSamples; ++i)
        {
            const scalar s = (i + 0.5)*ds;
            while (j < m - 1 && s > start[j + 1])
            {
                ++j;
            }
            const wallSegment& sg = segs[chain[j]];
            const scalar f = (s - start[j])/(start[j + 1] - start[j]);
            const point w = sg.a + f*(sg.b - sg.a);
            const vector n = normalised((1 - f)*joint[j] + f*joint[j + 1]);
            for (label k = 0; k < nLayers; ++k)
            {
                const scalar depth = (k + 0.5)*dx;
                cand.append(w + depth*n);
                candWall.append(w);
                candPiece.append(piecei);
                candPatch.append(sg.patch);
                candDepth.append(depth);
            }
        }
    }
}

} // End anonymous namespace
} // End namespace Foam


void Foam::sphWallSurface::followLines
(
    const polyMesh& mesh,
    const meshSearch& search,
    const label emptyDir,
    const scalar plane,
    const scalar dx,
    const label nLayers
)
{
    const List<wallSegment> segs
    (
        gatherSegments(mesh, wallPatches_, emptyDir, plane)
    );
    if (segs.empty())
    {
        return;
    }
    const direction u = (emptyDir + 1) % 3;
    const direction v = (emptyDir + 2) % 3;
    const label nSegs = segs.size();
    List<vector> normal(nSegs);
    List<bool> inclined(nSegs);
    forAll(segs, s)
    {
        normal[s] = rightNormal(segs[s].a, segs[s].b, u, v);
        inclined[s] = !alongLattice(normal[s]);
    }

    DynamicList<labelList> pieces;
    DynamicList<bool> closed;
    chainPieces
    (
        segs, u, v, normal, inclined, next_, prev_, pieceOf_, pieces, closed
    );
    if (pieces.empty())
    {
        return;
    }
    const labelList& pieceOf = pieceOf_;

    DynamicList<point> cand;
    DynamicList<point> candWall;
    DynamicList<label> candPiece;
    DynamicList<label> candPatch;
    DynamicList<scalar> candDepth;
    samplePieces
    (
        segs, normal, pieces, closed, dx, nLayers,
        cand, candWall, candPiece, candPatch, candDepth
    );

    // Kept where the nearest wall is the candidate's own piece, about as
    // far as its depth (not through a thin solid or past a convex one's
    // centre), and outside the mesh on every rank
    edgePoints_.setSize(2*nSegs);
    edges_.setSize(nSegs);
    forAll(segs, s)
    {
        edgePoints_[2*s] = segs[s].a;
        edgePoints_[2*s + 1] = segs[s].b;
        edges_[s] = edge(2*s, 2*s + 1);
    }
    treeBoundBox box(edgePoints_);
    box.min() -= vector::uniform((nLayers + 1)*dx);
    box.max() += vector::uniform((nLayers + 1)*dx);
    edgeTree_.reset
    (
        new indexedOctree<treeDataEdge>
        (
            treeDataEdge(false, edges_, edgePoints_, identity(nSegs)),
            box, 8, 10, 3.0
        )
    );
    const indexedOctree<treeDataEdge>& edgeTree = edgeTree_();
    reach2_ = sqr((nLayers + 1)*dx);
    tolerance_ = 1e-6*dx;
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
    DynamicList<point> kept;
    DynamicList<point> keptWall;
    DynamicList<label> keptPatch;
    const scalar reach2 = sqr((nLayers + 1)*dx);
    forAll(cand, c)
    {
        const pointIndexHit hit = edgeTree.findNearest(cand[c], reach2);
        if
        (
            !inMesh[c] && hit.hit()
         && pieceOf[hit.index()] == candPiece[c]
         && mag(hit.hitPoint() - cand[c]) > 0.9*candDepth[c]
        )
        {
            kept.append(cand[c]);
            keptWall.append(candWall[c]);
            keptPatch.append(candPatch[c]);
        }
    }
    points.transfer(kept);
    wallPoints.transfer(keptWall);
    patches.transfer(keptPatch);
    finish(dx, pieces.size(), "piece(s)");
}


