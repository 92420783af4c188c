/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSeeding.H"
#include "sphParticles.H"
#include "sphWallSurface.H"
#include "sphSolidSurfaces.H"
#include "meshSearch.H"
#include "treeDataFace.H"
#include "indexedOctree.H"
#include "sphWallPatches.H"
#include "sphOpenPatches.H"
#include "fromEveryRank.H"
#include "emptyPolyPatch.H"
#include "IFstream.H"

namespace
{

//- Memory the machine can still give, in bytes (0 if unknown)
double availableMemory()
{
    Foam::IFstream is("/proc/meminfo");
    if (!is.good())
    {
        return 0;
    }
    std::string line;
    while (is.getLine(line))
    {
        if (line.compare(0, 13, "MemAvailable:") == 0)
        {
            return 1024.0*std::stod(line.substr(13));
        }
    }
    return 0;
}


//- The nearest wall face (and open face) of a lattice point; combined
//  over ranks: the nearest wall, the lower rank's on a tie (ranks are
//  combined in order)
struct nearestWall
{
    Foam::scalar dWall2 = Foam::VGREAT;
    Foam::scalar dOpen2 = Foam::VGREAT;
    Foam::point wallPoint = Foam::Zero;
    Foam::vector normal = Foam::Zero;
    Foam::label patch = -1;

    struct combine
    {
        void operator()(nearestWall& x, const nearestWall& y) const
        {
            if (y.dWall2 < x.dWall2)
            {
                x.dWall2 = y.dWall2;
                x.wallPoint = y.wallPoint;
                x.normal = y.normal;
                x.patch = y.patch;
            }
            x.dOpen2 = Foam::min(x.dOpen2, y.dOpen2);
        }
    };

    // (OpenFOAM's list output tests for uniform lists)
    bool operator==(const nearestWall& o) const
    {
        return
            dWall2 == o.dWall2 && dOpen2 == o.dOpen2
         && wallPoint == o.wallPoint && normal == o.normal
         && patch == o.patch;
    }
    bool operator!=(const nearestWall& o) const { return !(*this == o); }
};

Foam::Ostream& operator<<(Foam::Ostream& os, const nearestWall& w)
{
    return os << w.dWall2 << w.dOpen2 << w.wallPoint << w.normal << w.patch;
}

Foam::Istream& operator>>(Foam::Istream& is, nearestWall& w)
{
    return is >> w.dWall2 >> w.dOpen2 >> w.wallPoint >> w.normal >> w.patch;
}

//- Dilate a lattice mask by k voxels along direction d (a running max)
void dilate
(
    Foam::List<char>& mask,
    const Foam::labelVector& n,
    const Foam::direction d,
    const Foam::label k
)
{
    using Foam::label;
    const label stride = d == 0 ? 1 : (d == 1 ? n.x() : n.x()*n.y());
    const Foam::List<char> src(mask);
    const label total = n.x()*n.y()*n.z();
    for (label idx = 0; idx < total; ++idx)
    {
        if (src[idx])
        {
            continue;
        }
        const label ijk[3] =
            { idx % n.x(), (idx/n.x()) % n.y(), idx/(n.x()*n.y()) };
        for (label s = -k; s <= k && !mask[idx]; ++s)
        {
            const label c = ijk[d] + s;
            if (s != 0 && c >= 0 && c < n[d] && src[idx + s*stride])
            {
                mask[idx] = 1;
            }
        }
    }
}

}


namespace Foam
{
namespace
{

//- The stages of seeding a mesh, in the order the sphSeeding constructor
//  takes them, each reading what the earlier ones made: the results are
//  the seeding's own members (by reference, under their names), the rest
//  is what one stage hands the next
class seedingStages
{
    // The seeding's results
    sphDomainMask& mask;
    labelList& latticeRank;
    List<char>& water;
    label& emptyDir;
    scalar& depth;
    scalar& waterVolume;
    const label nDims;
    const boolList& wallPatches;
    pointField& boundaryPoints;
    labelList& boundaryPatches;
    pointField& boundaryWallPoints;
    labelList& boundaryIds;
    pointField& fluidPoints;
    labelList& fluidIds;

    // The inputs
    const fvMesh& mesh;
    const meshSearch& search;
    const dictionary& dict;
    const scalar dx;
    const label nLayers;
    const volScalarField* alpha;
    const Map<scalar>& drawnBack;
    const boundBox& bb;
    const Vector<label>& solD;

    // Handed between the stages
    scalar farthestBack = 0;
    label margin = 0;
    label nPoints = 0;
    //- The mesh cell of each lattice point (-1 outside this rank's mesh)
    labelList cellOf;
    autoPtr<sphSolidSurfaces> solidsPtr;
    //- Water set by setFields inside the wall surfaces (lattice points)
    label nSolidWater = 0;
    List<char> inside, nearInside, nearOutside, nearSwept;
    DynamicList<label> displacedFaces, stillFaces, stillFacePatch;
    treeBoundBox overall;
    //- The lattice points near a wall, and their nearest walls
    DynamicList<label> nearWallPoints;
    List<nearestWall> nearest, nearestStill;
    scalar halfDiag2 = 0;
    scalar searchRadius2 = 0;

public:

    seedingStages
    (
        sphSeeding& S,
        const fvMesh& mesh,
        const meshSearch& search,
        const dictionary& dict,
        const scalar dx,
        const label nLayers,
        const volScalarField* alpha,
        const Map<scalar>& drawnBack
    )
    :
        mask(S.mask),
        latticeRank(S.latticeRank),
        water(S.water),
        emptyDir(S.emptyDir),
        depth(S.depth),
        waterVolume(S.waterVolume),
        nDims(S.nDims),
        wallPatches(S.wallPatches),
        boundaryPoints(S.boundaryPoints),
        boundaryPatches(S.boundaryPatches),
        boundaryWallPoints(S.boundaryWallPoints),
        boundaryIds(S.boundaryIds),
        fluidPoints(S.fluidPoints),
        fluidIds(S.fluidIds),
        mesh(mesh),
        search(search),
        dict(dict),
        dx(dx),
        nLayers(nLayers),
        alpha(alpha),
        drawnBack(drawnBack),
        bb(mesh.bounds()),
        solD(mesh.solutionD())
    {}

    //- Wall patches are needed
    void checkWallPatches() const;

    //- How far the lattice reaches past the mesh
    void findMargin();

    //- The lattice over the mesh, if there is memory for it
    void sizeLattice();

    //- The cell and rank of every lattice point
    void locateLattice();

    //- Lattice points inside the wall surfaces are solid
    void cutSolids();

    //- Which points are inside, and the layers around the inside
    void markLayers();

    //- The outside points under the water behind displaced walls
    void sweepDisplacedWalls();

    //- The nearest wall and open faces of the points near a wall
    void findNearestWalls();

    //- The wall surfaces, where nearer than the wall patches
    void takeNearerSurfaces();

    //- The boundary particles: lattice points behind the walls, then the
    //  particles that follow inclined walls
    void placeBoundary();

    //- The fluid particles, the water points and the water volume
    void seedWater();
};


void seedingStages::checkWallPatches() const
{
    // Wall patches are needed: they hold the fluid. One without faces on
    // any rank holds nothing (a misspelt or emptied patch of the mesh's
    // dictionary): said, and the run goes on with the others
    bool anyWall = false;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        anyWall = anyWall || wallPatches[pp.index()];
        if
        (
            wallPatches[pp.index()]
         && returnReduce(pp.size(), sumOp<label>()) == 0
        )
        {
            WarningInFunction
                << "Wall patch " << pp.name() << " of "
                << mesh.boundaryMesh().objectPath().c_str()
                << " has no faces: no"
                << " boundary particles stand behind it. Check its faces"
                << " in system/blockMeshDict (or the mesh generator's"
                << " dictionary)" << endl;
        }
    }
    if (!anyWall)
    {
        FatalErrorInFunction
            << "No wall patch in " << mesh.boundaryMesh().objectPath()
            << nl << "    Patches: " << mesh.boundaryMesh().names() << nl
            << "    types: " << mesh.boundaryMesh().types() << nl
            << "    sphFoam puts boundary particles behind walls: patches of"
            << " type wall, or of type patch with a wall condition on U in"
            << " the first time folder (fixedValue uniform (0 0 0) or one of "
            << sphWallPatches::wallConditions << "). Set the type of the"
            << " solid walls to wall in system/blockMeshDict"
            << exit(FatalError);
    }
}


void seedingStages::findMargin()
{
    // The lattice reaches past the mesh by the boundary layers, and by as
    // far as a displaced wall goes back behind it
    farthestBack = 0;
    forAllConstIters(drawnBack, iter)
    {
        farthestBack = max(farthestBack, iter.val());
    }
    margin = nLayers + label(std::ceil(farthestBack/dx - 1e-6));
}


void seedingStages::sizeLattice()
{
    mask.n = labelVector(1, 1, 1);
    for (direction d = 0; d < 3; ++d)
    {
        const scalar span = bb.max()[d] - bb.min()[d];
        if (solD[d] == -1)
        {
            emptyDir = d;
            depth = span;
            mask.origin[d] = bb.min()[d];
            mask.spacing[d] = span;
        }
        else
        {
            mask.origin[d] = bb.min()[d] - margin*dx;
            mask.spacing[d] = dx;
            const double count =
                std::ceil(span/dx - 1e-6) + 2.0*margin;
            if (count > 1e9)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'dx' is " << dx << ": the mesh spans " << span
                    << " m, which would be " << count << " particles across"
                    << exit(FatalIOError);
            }
            mask.n[d] = label(count);
        }
    }

    // Is there memory for the lattice and the particles? Say so before
    // allocating anything.
    {
        const double nLattice = double(mask.n.x())*mask.n.y()*mask.n.z();
        const double bytes =
            nLattice*(sizeof(label) + 3*sizeof(char))
          + nLattice*(sphParticles::bytesPerParticle() + 8*sizeof(scalar));
        const double avail = availableMemory();
        if (nLattice > 0.5*labelMax || (avail > 0 && bytes > 0.8*avail))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'dx' is " << dx << ": the seeding lattice over the"
                << " mesh would have " << nLattice << " points (about "
                << bytes/1e9 << " GB with the particles), more than this"
                << " machine can hold (" << avail/1e9 << " GB available)."
                << nl << "    Use a larger dx" << exit(FatalIOError);
        }
    }

    nPoints = mask.size();
    mask.states.setSize(nPoints, sphDomainMask::OUTSIDE);
}


void seedingStages::locateLattice()
{
    // Cell of every lattice point, by the solver's search (one octree
    // for the seeding and the cloud writes)
    const boundBox meshBox(mesh.points(), false);
    cellOf.setSize(nPoints, -1);
    for (label k = 0; k < mask.n.z(); ++k)
    for (label j = 0; j < mask.n.y(); ++j)
    for (label i = 0; i < mask.n.x(); ++i)
    {
        const point c = mask.centre(i, j, k);
        label celli = search.findCell(c);
        // A lattice point on a mesh edge or vertex (a mesh finer than dx
        // and aligned with the lattice) can fail the face test of every
        // cell around it by round-off: look again a hair away, in a fixed
        // order, so the seeding stays deterministic
        for (label t = 0; celli < 0 && t < 3 && meshBox.contains(c); ++t)
        {
            vector nudge(Zero);
            nudge[t] = 1e-6*dx;
            celli = search.findCell(c + nudge);
        }
        // A lattice point on a plane of the mesh's bounding box (a box
        // whose span is an odd number of half spacings) lies on its wall:
        // it takes the cell inside, whatever the round-off of the mesh's
        // points says (so it is water where the water reaches the wall)
        for (direction d = 0; d < 3; ++d)
        {
            const scalar toMin = c[d] - meshBox.min()[d];
            const scalar toMax = meshBox.max()[d] - c[d];
            if (solD[d] != -1 && min(mag(toMin), mag(toMax)) < 1e-6*dx)
            {
                vector inward(Zero);
                inward[d] = mag(toMin) < mag(toMax) ? 1e-6*dx : -1e-6*dx;
                celli = search.findCell(c + inward);
            }
        }
        cellOf[mask.index(i, j, k)] = celli;
    }

    // The rank holding each lattice point (the highest where two do):
    // every rank sees the whole domain's lattice, so the boundary
    // particles and the mask are the same on every rank as in serial
    latticeRank.setSize(nPoints);
    forAll(latticeRank, idx)
    {
        latticeRank[idx] = cellOf[idx] >= 0 ? Pstream::myProcNo() : -1;
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(latticeRank, maxEqOp<label>());
        Pstream::listCombineScatter(latticeRank);
    }
}


void seedingStages::cutSolids()
{
    // Lattice points inside the wall surfaces (obstacles not cut out of
    // the mesh) are solid: outside the domain, as behind a wall patch.
    // Every rank has the surfaces and the whole lattice.
    solidsPtr.reset(new sphSolidSurfaces(mesh, dict));
    const sphSolidSurfaces& solids = solidsPtr();
    nSolidWater = 0;
    if (!solids.empty())
    {
        DynamicList<label> inMesh;
        forAll(latticeRank, idx)
        {
            if (latticeRank[idx] >= 0)
            {
                inMesh.append(idx);
            }
        }
        pointField points(inMesh.size());
        forAll(inMesh, i)
        {
            points[i] = mask.centre(inMesh[i]);
        }
        const List<char> solid = solids.inside(points);
        label nSolid = 0;
        forAll(inMesh, i)
        {
            const label idx = inMesh[i];
            if (solid[i])
            {
                // The water the surfaces displace, counted where this
                // rank holds the cell (once over all ranks)
                if
                (
                    alpha && latticeRank[idx] == Pstream::myProcNo()
                 && (*alpha)[cellOf[idx]] > 0.5
                )
                {
                    ++nSolidWater;
                }
                latticeRank[idx] = -1;
                ++nSolid;
            }
        }
        Info<< "    " << nSolid << " lattice points of the mesh lie inside"
            << " them" << endl;
    }
}


void seedingStages::markLayers()
{
    inside.setSize(nPoints);
    forAll(inside, idx)
    {
        inside[idx] = latticeRank[idx] >= 0;
    }

    // Outside points within nLayers of the inside (Chebyshev distance, so
    // corners are filled) and inside points next to the outside
    nearInside = inside;
    List<char> outside(inside);
    forAll(outside, idx)
    {
        outside[idx] = !inside[idx];
    }
    nearOutside = outside;
    for (direction d = 0; d < 3; ++d)
    {
        if (solD[d] != -1)
        {
            dilate(nearInside, mask.n, d, nLayers);
            dilate(nearOutside, mask.n, d, 1);
        }
    }

    // Wall faces of the patches that move by a displacement, and of those
    // that stand still or move rigidly
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!wallPatches[pp.index()] || isA<emptyPolyPatch>(pp))
        {
            continue;
        }
        const bool displaced = drawnBack.found(pp.index());
        forAll(pp, i)
        {
            (displaced ? displacedFaces : stillFaces).append(pp.start() + i);
            if (!displaced) stillFacePatch.append(pp.index());
        }
    }
    overall = treeBoundBox(mesh.points());
    overall.inflate(1e-4);
}


void seedingStages::sweepDisplacedWalls()
{
    // Where water follows a displaced wall drawn back: the outside points
    // behind its faces (their foot on a face, not its edge) within the
    // distance it goes back. The still walls' layers reach under them.
    nearSwept.setSize(nPoints, char(0));
    if (!drawnBack.empty())
    {
        const indexedOctree<treeDataFace> displacedTree
        (
            treeDataFace(false, mesh, displacedFaces), overall, 8, 10, 3.0
        );
        const scalar reach2 = sqr(farthestBack + 1e-6*dx);
        forAll(inside, idx)
        {
            if (inside[idx] || displacedFaces.empty()) continue;
            const point p = mask.centre(idx);
            const pointIndexHit hit = displacedTree.findNearest(p, reach2);
            if (!hit.hit()) continue;
            const label facei = displacedFaces[hit.index()];
            const vector n = normalised(mesh.faceAreas()[facei]);
            const vector v = p - hit.hitPoint();
            const scalar back = v & n;
            const label patchi = mesh.boundaryMesh().whichPatch(facei);
            if
            (
                back > 0 && mag(v - back*n) < 1e-6*dx
             && back <= drawnBack[patchi] + 1e-6*dx
            )
            {
                nearSwept[idx] = 1;
            }
        }
        if (Pstream::parRun())
        {
            Pstream::listCombineGather(nearSwept, maxEqOp<char>());
            Pstream::listCombineScatter(nearSwept);
        }
        forAll(inside, idx)
        {
            if (inside[idx]) nearSwept[idx] = 1;
        }
        for (direction d = 0; d < 3; ++d)
        {
            if (solD[d] != -1)
            {
                dilate(nearSwept, mask.n, d, nLayers);
            }
        }
        forAllConstIters(drawnBack, iter)
        {
            Info<< "    wall patch " << mesh.boundaryMesh()[iter.key()].name()
                << " goes back up to " << iter.val() << " m: the still"
                << " walls reach under the water behind it" << endl;
        }
    }
}


void seedingStages::findNearestWalls()
{
    // Nearest wall and nearest open boundary face (empty and coupled
    // patches excluded): a point behind a wall is nearer to a wall face
    // than to any open face, and a face within half a voxel diagonal
    // cuts the voxel
    DynamicList<label> wallFaces;
    DynamicList<label> wallFacePatch;
    DynamicList<label> openFaces;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<emptyPolyPatch>(pp) || pp.coupled())
        {
            continue;
        }
        const bool wall = wallPatches[pp.index()];
        DynamicList<label>& faces = wall ? wallFaces : openFaces;
        forAll(pp, i)
        {
            faces.append(pp.start() + i);
            if (wall) wallFacePatch.append(pp.index());
        }
    }
    const indexedOctree<treeDataFace> wallTree
    (
        treeDataFace(false, mesh, wallFaces), overall, 8, 10, 3.0
    );
    const indexedOctree<treeDataFace> openTree
    (
        treeDataFace(false, mesh, openFaces), overall, 8, 10, 3.0
    );

    halfDiag2 = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (solD[d] != -1) halfDiag2 += sqr(0.5*dx);
    }
    searchRadius2 = sqr((nLayers + 1)*dx + farthestBack)*nDims;

    // The nearest wall and open faces of the lattice points near a wall,
    // among this rank's faces; in parallel the nearest over all ranks
    forAll(inside, idx)
    {
        if (inside[idx] ? nearOutside[idx] : (nearInside[idx] || nearSwept[idx]))
        {
            nearWallPoints.append(idx);
        }
    }
    nearest.setSize(nearWallPoints.size());
    // Beside a displaced wall: the nearest of the other walls
    nearestStill.setSize(drawnBack.empty() ? 0 : nearest.size());
    const indexedOctree<treeDataFace> stillTree
    (
        treeDataFace
        (
            false, mesh, drawnBack.empty() ? labelList() : labelList(stillFaces)
        ),
        overall, 8, 10, 3.0
    );
    forAll(nearWallPoints, n)
    {
        const point p = mask.centre(nearWallPoints[n]);
        nearestWall& w = nearest[n];
        const pointIndexHit wall =
            wallFaces.empty()
          ? pointIndexHit()
          : wallTree.findNearest(p, searchRadius2);
        const pointIndexHit open =
            openFaces.empty()
          ? pointIndexHit()
          : openTree.findNearest(p, searchRadius2);
        if (wall.hit())
        {
            w.dWall2 = magSqr(wall.hitPoint() - p);
            w.wallPoint = wall.hitPoint();
            w.normal = normalised(mesh.faceAreas()[wallFaces[wall.index()]]);
            w.patch = wallFacePatch[wall.index()];
        }
        if (nearestStill.size() && stillFaces.size())
        {
            const pointIndexHit still = stillTree.findNearest(p, searchRadius2);
            if (still.hit())
            {
                nearestWall& s = nearestStill[n];
                s.dWall2 = magSqr(still.hitPoint() - p);
                s.wallPoint = still.hitPoint();
                s.normal =
                    normalised(mesh.faceAreas()[stillFaces[still.index()]]);
                s.patch = stillFacePatch[still.index()];
            }
        }
        if (open.hit())
        {
            w.dOpen2 = magSqr(open.hitPoint() - p);
        }
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(nearest, nearestWall::combine());
        Pstream::listCombineScatter(nearest);
        Pstream::listCombineGather(nearestStill, nearestWall::combine());
        Pstream::listCombineScatter(nearestStill);
    }
}


void seedingStages::takeNearerSurfaces()
{
    // The wall surfaces, where nearer than the wall patches and within
    // the mesh's bounds (an obstacle's STL may reach through the floor:
    // that part is not a wall the water meets); their particles are
    // numbered as patches after the mesh's
    const sphSolidSurfaces& solids = solidsPtr();
    if (!solids.empty())
    {
        treeBoundBox wetBox(bb);
        wetBox.inflate(1e-9);
        pointField points(nearWallPoints.size());
        forAll(nearWallPoints, n)
        {
            points[n] = mask.centre(nearWallPoints[n]);
        }
        List<pointIndexHit> hits;
        labelList surface;
        solids.nearest(points, searchRadius2, hits, surface);
        forAll(nearest, n)
        {
            const scalar d2 =
                surface[n] < 0 || !wetBox.contains(hits[n].hitPoint())
              ? VGREAT
              : magSqr(hits[n].hitPoint() - points[n]);
            if (d2 < nearest[n].dWall2)
            {
                nearest[n].dWall2 = d2;
                nearest[n].wallPoint = hits[n].hitPoint();
                nearest[n].patch = mesh.boundaryMesh().size() + surface[n];
            }
        }
    }
}


void seedingStages::placeBoundary()
{
    forAll(inside, idx)
    {
        mask.states[idx] =
            inside[idx] ? sphDomainMask::INSIDE : sphDomainMask::OUTSIDE;
    }

    // Behind inclined and curved walls of a 2D case the boundary
    // particles follow the wall; the lattice fills the rest (walls along
    // it, and the corners), not closer than dx/2 to the surface particles
    const sphWallSurface surface
    (
        mesh, search, wallPatches, emptyDir,
        mask.centre(0)[max(emptyDir, label(0))], dx, nLayers
    );
    DynamicList<point> boundary;
    DynamicList<label> boundaryPatch;
    DynamicList<point> boundaryWallPoint;
    DynamicList<label> boundaryId;
    forAll(nearWallPoints, n)
    {
        const label idx = nearWallPoints[n];
        if (min(nearest[n].dWall2, nearest[n].dOpen2) < halfDiag2)
        {
            mask.states[idx] = sphDomainMask::CUT;
        }
        else if
        (
            !inside[idx] && nearest[n].dOpen2 < VGREAT
         && nearest[n].dOpen2 <= nearest[n].dWall2
        )
        {
            // Water here went out through the open patch (at a corner,
            // as near to it as to the wall: over the wall's top)
            mask.states[idx] = sphDomainMask::PAST_OPEN;
        }
        nearestWall w = nearest[n];
        if (!drawnBack.empty() && !inside[idx])
        {
            const point p = mask.centre(idx);
            const vector v = p - w.wallPoint;
            const bool behindFace = mag(v - (v & w.normal)*w.normal) < 1e-6*dx;
            if (w.patch >= 0 && drawnBack.found(w.patch))
            {
                // The displaced wall keeps its layers behind its faces;
                // the corners beside it are the still walls'
                if (behindFace && !nearInside[idx])
                {
                    continue;
                }
                if (!behindFace && nearestStill[n].patch >= 0)
                {
                    w.dWall2 = nearestStill[n].dWall2;
                    w.wallPoint = nearestStill[n].wallPoint;
                    w.normal = nearestStill[n].normal;
                    w.patch = nearestStill[n].patch;
                }
            }
            // A still wall's layer under the water behind a displaced
            // wall, past the still wall's edge: its foot on the wall's
            // plane
            if
            (
                w.patch >= 0 && !drawnBack.found(w.patch) && !nearInside[idx]
            )
            {
                w.wallPoint = p - ((p - w.wallPoint) & w.normal)*w.normal;
            }
        }
        if
        (
            !inside[idx] && w.patch >= 0 && w.dWall2 < w.dOpen2*(1 - 1e-9)
         && !surface.covers(mask.centre(idx))
         && !surface.near(mask.centre(idx), 0.5*dx)
        )
        {
            boundary.append(mask.centre(idx));
            boundaryPatch.append(w.patch);
            boundaryWallPoint.append(w.wallPoint);
            boundaryId.append(idx);
        }
    }

    // The surface particles after the lattice's, numbered after the
    // lattice points
    forAll(surface.points, i)
    {
        boundary.append(surface.points[i]);
        boundaryPatch.append(surface.patches[i]);
        boundaryWallPoint.append(surface.wallPoints[i]);
        boundaryId.append(nPoints + i);
    }

    boundaryPoints.transfer(boundary);
    boundaryPatches.transfer(boundaryPatch);
    boundaryWallPoints.transfer(boundaryWallPoint);
    boundaryIds.transfer(boundaryId);
}


void seedingStages::seedWater()
{
    // Fluid where this rank holds the lattice point (once over all ranks)
    DynamicList<point> fluid;
    DynamicList<label> fluidId;
    labelVector fluidMin(labelMax, labelMax, labelMax);
    labelVector fluidMax(-1, -1, -1);
    for (label k = 0; alpha && k < mask.n.z(); ++k)
    for (label j = 0; j < mask.n.y(); ++j)
    for (label i = 0; i < mask.n.x(); ++i)
    {
        const label idx = mask.index(i, j, k);
        if
        (
            latticeRank[idx] == Pstream::myProcNo()
         && (*alpha)[cellOf[idx]] > 0.5
        )
        {
            fluid.append(mask.centre(i, j, k));
            fluidId.append(idx);
            const labelVector ijk(i, j, k);
            fluidMin = min(fluidMin, ijk);
            fluidMax = max(fluidMax, ijk);
        }
    }

    // Which lattice points hold water, on every rank
    if (alpha)
    {
        water.setSize(nPoints, 0);
        for (const label idx : fluidId)
        {
            water[idx] = 1;
        }
        if (Pstream::parRun())
        {
            Pstream::listCombineGather(water, maxEqOp<char>());
            Pstream::listCombineScatter(water);
        }
    }

    fluidPoints.transfer(fluid);
    fluidIds.transfer(fluidId);

    if (alpha)
    {
        const scalarField& V = mesh.V();
        forAll(V, celli)
        {
            waterVolume += (*alpha)[celli]*V[celli];
        }
        reduce(waterVolume, sumOp<scalar>());
        waterVolume /= depth;
        // Less the water set inside the wall surfaces (by lattice points:
        // the cells do not know the surfaces)
        if (!solidsPtr->empty())
        {
            const scalar displaced =
                returnReduce(nSolidWater, sumOp<label>())
               *std::pow(dx, nDims);
            Info<< "    water set inside them " << displaced
                << (nDims == 2 ? " m^2" : " m^3") << " (by lattice points),"
                << " not counted in the water volume" << endl;
            waterVolume -= displaced;
        }
        reduce(fluidMin, minOp<labelVector>());
        reduce(fluidMax, maxOp<labelVector>());

        if (returnReduce(fluidPoints.size(), sumOp<label>()) == 0)
        {
            FatalIOErrorInFunction(dict)
                << "No fluid particle: no lattice point of spacing dx = "
                << dx << " falls in a cell with " << alpha->name()
                << " > 0.5 (water volume " << waterVolume << ")."
                << " Use a smaller dx" << exit(FatalIOError);
        }

        const label minAcross = 4;
        for (direction d = 0; d < 3; ++d)
        {
            const label across = fluidMax[d] - fluidMin[d] + 1;
            if (solD[d] != -1 && across < minAcross)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'dx' is " << dx << ": the water is only "
                    << across << " particle(s) across in direction "
                    << vector::componentNames[d] << "; at least " << minAcross
                    << " are needed. Use dx <= "
                    << (across*dx)/minAcross << exit(FatalIOError);
            }
        }
    }
}

}
}


Foam::polyMesh::cellDecomposition Foam::sphSeeding::pointLocation
(
    const polyMesh& mesh
)
{
    // Face planes are exact for convex cells with flat faces (blockMesh
    // boxes) and an order of magnitude faster; OpenFOAM's tet
    // decomposition is exact for any polyhedron (snappyHexMesh's concave
    // or warped cells)
    labelHashSet concave;
    labelHashSet warped;
    mesh.checkConcaveCells(false, &concave);
    mesh.checkFaceFlatness(false, 1 - 1e-9, &warped);
    const label nConcave = returnReduce(concave.size(), sumOp<label>());
    const label nWarped = returnReduce(warped.size(), sumOp<label>());
    if (nConcave == 0 && nWarped == 0)
    {
        Info<< "Points located in the mesh's cells by their face planes"
            << " (convex cells, flat faces)" << endl;
        return polyMesh::FACE_PLANES;
    }
    Info<< "Points located in the mesh's cells by OpenFOAM's tet"
        << " decomposition (" << nConcave << " concave cells, "
        << nWarped << " warped faces)" << endl;
    return polyMesh::CELL_TETS;
}


Foam::sphSeeding::sphSeeding
(
    const fvMesh& mesh,
    const meshSearch& search,
    const dictionary& dict,
    const scalar dx,
    const label nLayers,
    const volScalarField* alpha,
    const Map<scalar>& drawnBack
)
:
    nDims(mesh.nSolutionD()),
    emptyDir(-1),
    depth(1),
    wallPatches(sphWallPatches::select(mesh)),
    waterVolume(0),
    dx_(dx)
{
    if (nDims < 2)
    {
        FatalErrorInFunction
            << "The mesh of " << mesh.time().path() << " has "
            << nDims << " solution direction(s): sphFoam runs 2D meshes"
            << " (one cell thick, empty front and back) and 3D meshes"
            << exit(FatalError);
    }

    seedingStages stages
    (
        *this, mesh, search, dict, dx, nLayers, alpha, drawnBack
    );
    stages.checkWallPatches();
    inlets = sphOpenPatches::check(mesh, wallPatches, alpha, nLayers*dx);
    stages.findMargin();
    stages.sizeLattice();
    stages.locateLattice();
    stages.cutSolids();
    stages.markLayers();
    stages.sweepDisplacedWalls();
    stages.findNearestWalls();
    stages.takeNearerSurfaces();
    stages.placeBoundary();
    stages.seedWater();
    if (alpha)
    {
        seedBuffers(mesh, *alpha);
    }
}


void Foam::sphSeeding::seedBuffers
(
    const fvMesh& mesh,
    const volScalarField& alpha
)
{
    // Behind each inlet, within its depth, the lattice points whose foot on
    // the patch lies on a face with water in its cell (on any face for an
    // inlet wetted as the water rises): on the master (the first exchange
    // hands them to their owners)
    DynamicList<point> points;
    DynamicList<label> ids;
    DynamicList<label> patches;
    for (const sphInlet& inlet : inlets)
    {
        const polyPatch& pp = mesh.boundaryMesh()[inlet.patch];
        DynamicList<pointField> mine;
        forAll(pp, facei)
        {
            if
            (
                sphInflow::wholePatch(inlet)
             || alpha[pp.faceCells()[facei]] > 0.5
            )
            {
                mine.append(pp[facei].points(mesh.points()));
            }
        }
        const List<pointField> wet(fromEveryRank(mine));
        if (!Pstream::master())
        {
            continue;
        }
        const scalar tol = 1e-9*dx_;
        for (label idx = 0; idx < mask.size(); ++idx)
        {
            const point c = mask.centre(idx);
            const scalar d = inlet.distance(c);
            if (!(d < 0 && d > -inlet.depth))
            {
                continue;
            }
            const point foot = c - d*inlet.normal;
            bool onWetFace = false;
            for (const pointField& f : wet)
            {
                // Inside the (convex) face: left of every edge about its
                // outward normal (OpenFOAM's order of a face's points)
                bool inside = true;
                forAll(f, k)
                {
                    const vector edge = f[f.fcIndex(k)] - f[k];
                    if (((edge ^ (foot - f[k])) & inlet.normal) > tol*mag(edge))
                    {
                        inside = false;
                        break;
                    }
                }
                if (inside)
                {
                    onWetFace = true;
                    break;
                }
            }
            if (onWetFace)
            {
                points.append(c);
                ids.append(idx);
                patches.append(inlet.patch);
            }
        }
    }
    bufferPoints.transfer(points);
    bufferIds.transfer(ids);
    bufferPatches.transfer(patches);
}


bool Foam::sphSeeding::nearWater(const point& p, const scalar radius) const
{
    // The water points within radius, from the lattice (on every rank the
    // same answer as a search of all fluid particles)
    label lo[3], hi[3];
    for (direction d = 0; d < 3; ++d)
    {
        const scalar s = (p[d] - mask.origin[d])/mask.spacing[d];
        const label reach = label(d) == emptyDir ? 0 : label(radius/dx_) + 1;
        lo[d] = max(label(0), label(std::floor(s)) - reach);
        hi[d] = min(mask.n[d] - 1, label(std::floor(s)) + reach);
    }
    const scalar r2 = sqr(radius);
    for (label k = lo[2]; k <= hi[2]; ++k)
    for (label j = lo[1]; j <= hi[1]; ++j)
    for (label i = lo[0]; i <= hi[0]; ++i)
    {
        if
        (
            water[mask.index(i, j, k)]
         && magSqr(mask.centre(i, j, k) - p) < r2
        )
        {
            return true;
        }
    }
    return false;
}


Foam::boundBox Foam::sphSeeding::latticeBox() const
{
    point lo = mask.origin;
    point hi = mask.origin;
    for (direction d = 0; d < 3; ++d)
    {
        if (label(d) == emptyDir)
        {
            lo[d] = hi[d] = mask.origin[d] + 0.5*mask.spacing[d];
        }
        else
        {
            hi[d] += mask.n[d]*mask.spacing[d];
        }
    }
    return boundBox(lo, hi);
}
