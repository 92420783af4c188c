/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWallMotion.H"
#include "sphParticles.H"
#include "solidBodyMotionFunction.H"
#include "cellSet.H"
#include "IOdictionary.H"
#include "valuePointPatchField.H"
#include "ListListOps.H"
#include "sphWallPatches.H"
#include "volFields.H"
#include "clockTime.H"
#include "triPointRef.H"
#include "barycentric2D.H"
#include "fullPrecision.H"
#include "MinMax.H"
#include "fromEveryRank.H"

namespace
{

//- The dynamicMeshDict of the case, if it has one
Foam::IOobject dynamicMeshDictIO(const Foam::fvMesh& mesh)
{
    return Foam::IOobject
    (
        "dynamicMeshDict",
        mesh.time().constant(),
        mesh,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE,
        false
    );
}

}


Foam::autoPtr<Foam::sphWallMotion> Foam::sphWallMotion::New
(
    const fvMesh& mesh,
    const boolList& wallPatches,
    const label emptyDir
)
{
    IOobject io(dynamicMeshDictIO(mesh));
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return nullptr;
    }
    const IOdictionary dict(io);
    const word meshType(dict.get<word>("dynamicFvMesh"));
    if (meshType == "staticFvMesh")
    {
        return nullptr;
    }
    if (meshType != "dynamicMotionSolverFvMesh")
    {
        FatalIOErrorInFunction(dict)
            << "dynamicFvMesh " << meshType << ": sphFoam moves its walls"
            << " as dynamicMotionSolverFvMesh moves the mesh (or keeps them"
            << " still with staticFvMesh); it cannot follow " << meshType
            << exit(FatalIOError);
    }
    autoPtr<sphWallMotion> motion
    (
        autoPtr<sphWallMotion>::New(mesh, dict, wallPatches, emptyDir)
    );
    if (!motion->moves())
    {
        return nullptr;
    }
    return motion;
}


Foam::sphWallMotion::sphWallMotion
(
    const fvMesh& mesh,
    const IOdictionary& dict,
    const boolList& wallPatches,
    const label emptyDir
)
:
    time_
    (
        mesh.time().rootPath(),
        mesh.time().caseName(),
        mesh.time().system(),
        mesh.time().constant(),
        false,
        false
    ),
    wholeMesh_(false),
    emptyDir_(emptyDir),
    firstTime_(-GREAT),
    keptTime_(-GREAT),
    keptNext_(0),
    seconds_(0)
{
    List<labelList> cells;
    read(mesh, dict, cells);
    assignPatches(mesh, wallPatches, cells);
    if (functions_.empty())
    {
        readDisplacement(mesh, dict, wallPatches);
    }
}


Foam::sphWallMotion::~sphWallMotion()
{}


void Foam::sphWallMotion::refuseDrivenMotion(const dictionary& dict)
{
    // drivenLinearMotion adds its velocity field (written by another
    // solver) times the step at every call: it has no transformation at a
    // given time that sphFoam could ask for
    const word function
    (
        dict.getOrDefault<word>("solidBodyMotionFunction", word::null)
    );
    if (function == "drivenLinearMotion")
    {
        const dictionary& coeffs =
            dict.optionalSubDict("drivenLinearMotionCoeffs");
        FatalIOErrorInFunction(dict)
            << "solidBodyMotionFunction drivenLinearMotion follows the"
            << " velocity field "
            << coeffs.getOrDefault<word>("CofGvelocity", word::null)
            << " that another solver writes at each step, adding it up call"
            << " by call: sphFoam, which places its walls at given times, cannot"
            << " follow it. It follows the functions of a time: linearMotion,"
            << " rotatingMotion, axisRotationMotion, oscillatingLinearMotion,"
            << " oscillatingRotatingMotion, SDA, multiMotion and"
            << " tabulated6DoFMotion" << exit(FatalIOError);
    }
    for (const entry& e : dict)
    {
        if (e.isDict())
        {
            refuseDrivenMotion(e.dict());
        }
    }
}


void Foam::sphWallMotion::read
(
    const fvMesh& mesh,
    const IOdictionary& dict,
    List<labelList>& cells
)
{
    // The solver's name and its coefficients as OpenFOAM's motionSolver
    // takes them
    const word solver
    (
        dict.getCompat<word>("motionSolver", {{"solver", -1612}})
    );
    const dictionary& coeffs = dict.optionalSubDict(solver + "Coeffs");
    refuseDrivenMotion(dict);

    if (solver == "solidBody")
    {
        const word zone(coeffs.getOrDefault<word>("cellZone", "none"));
        const word set(coeffs.getOrDefault<word>("cellSet", "none"));
        if (zone != "none" && set != "none")
        {
            FatalIOErrorInFunction(coeffs)
                << "Either cellZone or cellSet, not both" << exit(FatalIOError);
        }
        labelList moved;
        word what("mesh");
        if (zone != "none")
        {
            const label zonei = mesh.cellZones().findZoneID(zone);
            if (zonei < 0)
            {
                FatalIOErrorInFunction(coeffs)
                    << "cellZone " << zone << " is not in the mesh. Its"
                    << " cellZones: " << flatOutput(mesh.cellZones().names())
                    << exit(FatalIOError);
            }
            moved = mesh.cellZones()[zonei];
            what = "cellZone " + zone;
        }
        else if (set != "none")
        {
            moved = cellSet(mesh, set).sortedToc();
            what = "cellSet " + set;
        }
        functions_.setSize(1);
        functions_.set(0, solidBodyMotionFunction::New(coeffs, time_));
        moves_ = wordList(1, what);
        cells.setSize(1);
        // As OpenFOAM's solver: no cells on any rank moves the whole mesh
        wholeMesh_ = returnReduce(moved.size(), sumOp<label>()) == 0;
        cells[0] = std::move(moved);
        if (wholeMesh_)
        {
            moves_[0] = "mesh";
        }
    }
    else if (solver == "multiSolidBodyMotionSolver")
    {
        DynamicList<word> names;
        for (const entry& e : coeffs)
        {
            if (e.isDict())
            {
                names.append(e.keyword());
            }
        }
        functions_.setSize(names.size());
        moves_.setSize(names.size());
        cells.setSize(names.size());
        forAll(names, m)
        {
            const label zonei = mesh.cellZones().findZoneID(names[m]);
            if (zonei < 0)
            {
                FatalIOErrorInFunction(coeffs)
                    << "cellZone " << names[m] << " is not in the mesh. Its"
                    << " cellZones: " << flatOutput(mesh.cellZones().names())
                    << exit(FatalIOError);
            }
            functions_.set
            (
                m, solidBodyMotionFunction::New(coeffs.subDict(names[m]), time_)
            );
            moves_[m] = "cellZone " + names[m];
            cells[m] = mesh.cellZones()[zonei];
        }
    }
    else if (solver.starts_with("displacement"))
    {
        // The patches' displacement drives the mesh's: read in
        // assignPatches, which knows the walls
        return;
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "motionSolver " << solver << ": sphFoam moves its walls with"
            << " the rigid motions of solidBody and multiSolidBodyMotionSolver"
            << " (OpenFOAM's solidBodyMotionFunctions), or as the conditions"
            << " of pointDisplacement move the wall patches of a displacement"
            << " solver (displacementLaplacian, ...); it cannot follow "
            << solver << exit(FatalIOError);
    }
}


void Foam::sphWallMotion::assignPatches
(
    const fvMesh& mesh,
    const boolList& wallPatches,
    const List<labelList>& cells
)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    patchMotion_.setSize(patches.size(), -1);
    patchNames_ = patches.names();
    forAll(functions_, m)
    {
        if (m == 0 && wholeMesh_)
        {
            forAll(patches, patchi)
            {
                if (wallPatches[patchi]) patchMotion_[patchi] = 0;
            }
            continue;
        }
        const labelHashSet inMotion(cells[m]);
        forAll(patches, patchi)
        {
            if (!wallPatches[patchi])
            {
                continue;
            }
            const labelUList& owners = patches[patchi].faceCells();
            label nIn = 0;
            for (const label celli : owners)
            {
                nIn += inMotion.found(celli);
            }
            const label nFaces =
                returnReduce(owners.size(), sumOp<label>());
            reduce(nIn, sumOp<label>());
            if (nIn == 0)
            {
                continue;
            }
            if (nIn < nFaces || patchMotion_[patchi] >= 0)
            {
                FatalErrorInFunction
                    << "Wall patch " << patches[patchi].name() << " has "
                    << nIn << " of its " << nFaces << " faces on cells of "
                    << moves_[m]
                    << (patchMotion_[patchi] >= 0 ? " and others on another"
                        " motion's" : "")
                    << " (constant/dynamicMeshDict): sphFoam moves whole"
                    << " wall patches; split the patch where the motion ends"
                    << exit(FatalError);
            }
            patchMotion_[patchi] = m;
        }
    }
}


Foam::septernion Foam::sphWallMotion::transformation
(
    const label m,
    const scalar t
) const
{
    if (t <= firstTime_)
    {
        return septernion::I;
    }
    time_.setTime(t, 0);
    return functions_[m].transformation();
}


void Foam::sphWallMotion::setReference(sphParticles& boundary)
{
    boundary.r0 = boundary.r;
    boundary.wallPoint0 = boundary.wallPoint;
    boundary.uWall.setSize(boundary.size());
    boundary.uWall = Zero;

    // Each particle of a displaced patch follows the nearest piece of the
    // patch to its wall point
    followers_.clear();
    followerOf_.setSize(boundary.size() ? max(boundary.id) + 1 : 0);
    followerOf_ = -1;
    DynamicList<follower> found;
    forAll(boundary.r, i)
    {
        const label k = displacedPatches_.find(boundary.patch[i]);
        if (k < 0)
        {
            continue;
        }
        const point& w = boundary.wallPoint[i];
        follower best{k, -1, {1, 0, 0}};
        scalar bestD2 = GREAT;
        forAll(pieceCorners_[k], piece)
        {
            const pieceVectors& c = pieceCorners_[k][piece];
            scalar d2;
            FixedList<scalar, 3> weight;
            if (emptyDir_ >= 0)
            {
                // Along the segment, in the plane of the 2D case
                const vector ab = c[1] - c[0];
                vector aw = w - c[0];
                vector ab2 = ab;
                aw[emptyDir_] = 0;
                ab2[emptyDir_] = 0;
                const scalar l2 = magSqr(ab2);
                const scalar s =
                    l2 > 0 ? min(max((aw & ab2)/l2, 0.0), 1.0) : 0;
                d2 = magSqr(aw - s*ab2);
                weight = {1 - s, s, 0};
            }
            else
            {
                const triPointRef tri(c[0], c[1], c[2]);
                const point nearest(tri.nearestPoint(w).rawPoint());
                d2 = magSqr(nearest - w);
                const barycentric2D b(tri.pointToBarycentric(nearest));
                for (label j = 0; j < 3; ++j) weight[j] = max(b[j], 0.0);
                const scalar total = weight[0] + weight[1] + weight[2];
                for (scalar& x : weight) x /= total;
            }
            if (d2 < bestD2)
            {
                bestD2 = d2;
                best.piece = piece;
                best.weight = weight;
            }
        }
        if (best.piece < 0)
        {
            FatalErrorInFunction
                << "Boundary particle " << boundary.id[i] << " of displaced"
                << " patch " << patchNames_[boundary.patch[i]] << " finds no"
                << " face of it" << exit(FatalError);
        }
        followerOf_[boundary.id[i]] = found.size();
        found.append(best);
    }
    followers_.transfer(found);
}


Foam::scalar Foam::sphWallMotion::place
(
    sphParticles& boundary,
    const scalar t
) const
{
    const clockTime clock;
    const label nM = functions_.size();
    List<septernion> T(nM), before(nM), after(nM);
    forAll(functions_, m)
    {
        T[m] = transformation(m, t);
        before[m] = transformation(m, this->before(t));
        after[m] =
            this->after(t) == t ? T[m] : transformation(m, this->after(t));
    }

    // At t last: the frames of the cloud and the domain then ask for t
    const vectorField dAfter(followerDisplacement(t + deltaT));
    const vectorField d(followerDisplacement(t));

    sphParticles& B = boundary;
    const bool mdbc = B.wallPoint0.size() == B.size();
    const label nB = B.size();
    const label e = emptyDir_;
    const bool displaced = !followers_.empty();
    scalar maxSpeed2 = 0;
    #pragma omp parallel for schedule(static) reduction(max:maxSpeed2)
    for (label i = 0; i < nB; ++i)
    {
        const label m = patchMotion(B.patch[i]);
        const label f = displaced ? followerOf_[B.id[i]] : -1;
        const label a =
            B.patch[i] < absorberOf_.size() ? absorberOf_[B.patch[i]] : -1;
        if (m < 0 && f < 0 && a < 0)
        {
            continue;
        }
        const point& r0 = B.r0[i];
        vector u;
        point r;
        point w = B.wallPoint0[i];
        if (m >= 0)
        {
            u = (after[m].transformPoint(r0) - before[m].transformPoint(r0))
               /deltaT;
            r = T[m].transformPoint(r0);
            w = T[m].transformPoint(w);
        }
        else if (f >= 0)
        {
            u = (dAfter[f] - d[f])/deltaT;
            r = r0 + d[f];
            w += d[f];
        }
        else
        {
            const absorber& A = absorbers_[a];
            const label k = A.paddle(r0);
            u = A.U[k]*A.normal;
            r = r0 + A.at(k, t)*A.normal;
            w += A.at(k, t)*A.normal;
        }
        // A 2D case's particles stay in their plane
        if (e >= 0)
        {
            r[e] = r0[e];
            u[e] = 0;
        }
        B.r[i] = r;
        B.uWall[i] = u;
        // The dynamic boundaries' velocity in continuity (mdbc replaces
        // it by the fluid's mirrored about the wall's)
        B.u[i] = u;
        if (mdbc)
        {
            if (e >= 0) w[e] = B.wallPoint0[i][e];
            B.wallPoint[i] = w;
        }
        maxSpeed2 = max(maxSpeed2, magSqr(u));
    }
    seconds_ += clock.elapsedTime();
    return std::sqrt(maxSpeed2);
}


Foam::List<Foam::septernion> Foam::sphWallMotion::inverseFrames
(
    const scalar t
) const
{
    DynamicList<septernion> frames(functions_.size() + 1);
    if (!wholeMesh_)
    {
        frames.append(septernion::I);
    }
    forAll(functions_, m)
    {
        frames.append(inv(transformation(m, t)));
    }
    // Water that follows a displaced wall (a piston drawn back) is where
    // the domain would be shifted by its displacement
    for (const List<pieceVectors>& patchCorners : cornerDisplacements(t))
    {
        vector largest(Zero);
        for (const pieceVectors& corners : patchCorners)
        {
            for (const vector& v : corners)
            {
                if (magSqr(v) > magSqr(largest)) largest = v;
            }
        }
        frames.append(septernion(largest));
    }
    for (const absorber& a : absorbers_)
    {
        forAll(a.X, k)
        {
            frames.append(septernion(a.at(k, t)*a.normal));
        }
    }
    return List<septernion>(std::move(frames));
}


Foam::boundBox Foam::sphWallMotion::sweep
(
    const boundBox& box,
    const scalar t0,
    const scalar t1
) const
{
    const label nSamples = 1000;
    boundBox swept(box);
    const pointField corners(box.points());
    scalar largest = 0;
    for (label k = 0; k <= nSamples; ++k)
    {
        const scalar t = t0 + (t1 - t0)*k/nSamples;
        forAll(functions_, m)
        {
            const septernion T(transformation(m, t));
            for (const point& c : corners)
            {
                swept.add(T.transformPoint(c));
            }
        }
        largest = max(largest, largestDisplacement(t));
    }
    for (const absorber& a : absorbers_)
    {
        largest = max(largest, a.depthAlpha);
    }
    swept.min() -= vector::uniform(largest);
    swept.max() += vector::uniform(largest);
    if (emptyDir_ >= 0)
    {
        swept.min()[emptyDir_] = box.min()[emptyDir_];
        swept.max()[emptyDir_] = box.max()[emptyDir_];
    }
    return swept;
}


Foam::scalar Foam::sphWallMotion::largestSpeed
(
    const pointField& points,
    const labelList& patches,
    const scalar t0,
    const scalar t1,
    const scalar floor
) const
{
    const label nSamples = 1000;
    auto sampled = [&](const label k)
    {
        return t0 + (t1 - t0)*k/nSamples;
    };
    // The speed of motion m at the points r, largest over the samples
    auto fastest = [&](const label m, const UList<point>& r)
    {
        scalar largest = 0;
        for (label k = 0; k <= nSamples; ++k)
        {
            const scalar t = sampled(k);
            const septernion T0(transformation(m, before(t)));
            const septernion T1(transformation(m, after(t)));
            const label n = r.size();
            #pragma omp parallel for schedule(static) reduction(max:largest)
            for (label i = 0; i < n; ++i)
            {
                largest = max
                (
                    largest,
                    mag(T1.transformPoint(r[i]) - T0.transformPoint(r[i]))
                   /deltaT
                );
            }
        }
        return largest;
    };

    scalar largest = 0;
    forAll(functions_, m)
    {
        DynamicList<point> moved;
        forAll(points, i)
        {
            if (patchMotion(patches[i]) == m)
            {
                moved.append(points[i]);
            }
        }
        if (moved.empty())
        {
            continue;
        }
        const scalar bound =
            fastest(m, boundBox(moved, false).points());
        largest = max(largest, bound > floor ? fastest(m, moved) : bound);
    }

    for (label k = 0; k <= nSamples && displacedPatches_.size(); ++k)
    {
        const scalar t = sampled(k);
        // (copied: the kept times are overwritten by the next call)
        const List<List<pieceVectors>> ahead(cornerDisplacements(t + deltaT));
        const List<List<pieceVectors>>& now = cornerDisplacements(t);
        forAll(now, patch)
        {
            forAll(now[patch], piece)
            {
                for (label c = 0; c < 3; ++c)
                {
                    largest = max
                    (
                        largest,
                        mag(ahead[patch][piece][c] - now[patch][piece][c])
                       /deltaT
                    );
                }
            }
        }
    }
    return largest;
}


Foam::Map<Foam::scalar> Foam::sphWallMotion::drawnBack
(
    const scalar t0,
    const scalar t1
) const
{
    const label nSamples = 1000;
    scalarField back(displacedPatches_.size(), Zero);
    for (label k = 0; k <= nSamples && back.size(); ++k)
    {
        const scalar t = t0 + (t1 - t0)*k/nSamples;
        const List<List<pieceVectors>>& corners = cornerDisplacements(t);
        forAll(corners, patch)
        {
            forAll(corners[patch], piece)
            {
                const vector& n = pieceNormal_[patch][piece];
                for (const vector& d : corners[patch][piece])
                {
                    back[patch] = max(back[patch], d & n);
                }
            }
        }
    }
    Map<scalar> result;
    forAll(displacedPatches_, patch)
    {
        result.insert(displacedPatches_[patch], back[patch]);
    }
    // An absorbing wall goes out by at most the still depth (else the run
    // stops: absorb)
    for (const absorber& a : absorbers_)
    {
        result.insert(a.patch, a.depthAlpha);
    }
    return result;
}


Foam::scalar Foam::sphWallMotion::largestMove
(
    const pointField& points,
    const scalar t
) const
{
    // The rigid motions just after t: at the first time they are the
    // identity by definition (transformation)
    scalar largest = 0;
    forAll(functions_, m)
    {
        const septernion T(transformation(m, after(t)));
        for (const point& r : points)
        {
            largest = max(largest, mag(T.transformPoint(r) - r));
        }
    }
    largest = max(largest, largestDisplacement(t));
    for (const absorber& a : absorbers_)
    {
        forAll(a.X, k)
        {
            largest = max(largest, mag(a.at(k, t)));
        }
    }
    return largest;
}


void Foam::sphWallMotion::readDisplacement
(
    const fvMesh& mesh,
    const IOdictionary& dict,
    const boolList& wallPatches
)
{
    // The libraries of the point conditions: OpenFOAM's wave conditions
    // in libwaveModels (interFoam links it), the displacement solvers'
    // own (uniformFixedValue, ...) in libfvMotionSolvers, and those the
    // dictionary names, as OpenFOAM's motionSolver loads them
    time_.libs().open(fileName("libwaveModels.so"), false);
    time_.libs().open(fileName("libfvMotionSolvers.so"), false);
    time_.libs().open(dict, "motionSolverLibs");

    // The case's first time, where pointDisplacement is
    const instantList times(Time::findTimes(mesh.time().path()));
    word first("0");
    for (const instant& t : times)
    {
        if (t.name() != mesh.time().constant())
        {
            first = t.name();
            break;
        }
    }
    time_.setTime(instant(first), 0);
    restMesh_.reset
    (
        new fvMesh
        (
            IOobject
            (
                polyMesh::defaultRegion, time_.timeName(), time_,
                IOobject::MUST_READ
            )
        )
    );
    restG_.reset
    (
        new uniformDimensionedVectorField
        (
            IOobject
            (
                "g", time_.constant(), *restMesh_, IOobject::MUST_READ,
                IOobject::NO_WRITE
            )
        )
    );
    IOobject io
    (
        "pointDisplacement", first, *restMesh_, IOobject::MUST_READ,
        IOobject::NO_WRITE, false
    );
    if (!io.typeHeaderOk<pointVectorField>(true))
    {
        FatalIOErrorInFunction(dict)
            << "The displacement motion solver of this dictionary needs "
            << io.objectPath() << ", which the case does not have"
            << exit(FatalIOError);
    }
    displacement_.reset
    (
        new pointVectorField(io, pointMesh::New(*restMesh_))
    );

    // Which walls move: those whose condition sets their points' values,
    // unless it holds them at zero; those whose points slide stand still
    const wordList sliding({"zeroGradient", "slip", "fixedNormalSlip"});
    DynamicList<label> moving;
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const boolList absorbingPatches(sphWallPatches::absorbing(mesh));
    absorberOf_.setSize(patches.size(), -1);
    forAll(patches, patchi)
    {
        const pointPatchVectorField& pf =
            displacement_->boundaryField()[patchi];
        const word& type = pf.type();
        const bool sets = isA<valuePointPatchField<vector>>(pf);
        const bool still =
            sliding.found(type)
         || (
                type == "fixedValue"
             && returnReduce
                (
                    max(mag(static_cast<const vectorField&>
                    (
                        refCast<const valuePointPatchField<vector>>(pf)
                    ))),
                    maxOp<scalar>()
                ) == 0
            );
        if (wallPatches[patchi] && absorbingPatches[patchi] && still)
        {
            addAbsorber(patchi, first);
            continue;
        }
        if (!wallPatches[patchi])
        {
            if (type == "waveMaker")
            {
                FatalIOErrorInFunction(dict)
                    << "waveMaker on patch " << patches[patchi].name()
                    << " of " << io.objectPath() << ", which is not a wall:"
                    << " the paddle must be a wall (type wall, or a wall"
                    << " condition on U such as movingWallVelocity)"
                    << exit(FatalIOError);
            }
            continue;
        }
        if (still)
        {
            continue;
        }
        if (!sets)
        {
            FatalIOErrorInFunction(dict)
                << "Wall patch " << patches[patchi].name() << " has the "
                << type << " condition in " << io.objectPath() << ": sphFoam"
                << " moves walls whose condition sets their points (waveMaker,"
                << " uniformFixedValue, fixedValue, ...) and keeps still those"
                << " that slide " << sliding << exit(FatalIOError);
        }
        moving.append(patchi);
        patchMotion_[patchi] = -1;
    }
    displacedPatches_.transfer(moving);
    collectPieces();
}


void Foam::sphWallMotion::addAbsorber
(
    const label patchi,
    const word& firstTime
)
{
    const polyPatch& pp = restMesh_->boundaryMesh()[patchi];
    // Its plane and extent, over every rank's faces; in 3D its extent
    // along it, horizontally
    vector area(sum(pp.faceAreas()));
    reduce(area, sumOp<vector>());
    const vector n(normalised(area));
    const vector up(-normalised(restG_->value()));
    const vector along(emptyDir_ < 0 ? normalised(up ^ n) : vector(Zero));
    scalar plane = -GREAT, lo = GREAT, hi = -GREAT;
    scalar first = GREAT, last = -GREAT;
    for (const point& x : pp.localPoints())
    {
        plane = max(plane, n & x);
        lo = min(lo, up & x);
        hi = max(hi, up & x);
        first = min(first, along & x);
        last = max(last, along & x);
    }
    reduce(plane, maxOp<scalar>());
    reduce(lo, minOp<scalar>());
    reduce(hi, maxOp<scalar>());
    reduce(first, minOp<scalar>());
    reduce(last, maxOp<scalar>());

    // The still depth at it, as OpenFOAM's wave models take the level: the
    // wetted share of the patch (alpha of its cells) times its height
    const IOdictionary waveProperties
    (
        IOobject
        (
            "waveProperties", time_.constant(), *restMesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    const dictionary& waveDict = waveProperties.subDict(pp.name());
    const word alphaName
    (
        waveDict.getOrDefault<word>("alpha", "alpha.water")
    );
    // Paddles side by side along it, as OpenFOAM's condition splits it
    // (one in 2D)
    const label nPaddle =
        emptyDir_ < 0
      ? waveDict.getCheckOrDefault<label>("nPaddle", 1, labelMinMax::ge(1))
      : 1;
    const volScalarField alpha
    (
        IOobject
        (
            alphaName, firstTime, *restMesh_, IOobject::MUST_READ,
            IOobject::NO_WRITE, false
        ),
        *restMesh_
    );
    const scalarField alphaC
    (
        alpha.boundaryField()[patchi].patchInternalField()
    );
    const scalarField magSf(mag(pp.faceAreas()));
    scalar wetted = sum(magSf*alphaC), total = sum(magSf);
    reduce(wetted, sumOp<scalar>());
    reduce(total, sumOp<scalar>());

    absorber a;
    a.patch = patchi;
    a.normal = n;
    a.plane = plane;
    a.along = along;
    a.start = first;
    a.width = (last - first)/nPaddle;
    a.depthAlpha = total > 0 ? (hi - lo)*wetted/total : 0;
    a.depth0.setSize(nPaddle, -1);
    a.X.setSize(nPaddle, 0);
    a.U.setSize(nPaddle, 0);
    a.tRef = time_.value();
    absorberOf_[patchi] = absorbers_.size();
    absorbers_.append(a);
}


void Foam::sphWallMotion::absorb
(
    const sphParticles& fluid,
    const vector& g,
    const scalar dx,
    const scalar t
)
{
    // The level at 4 dx in front of the wall: the particles' volumes
    // weighted by a bump phi(s) = 15/(16 b) (1 - ((s - 4 dx)/b)^2)^2 of
    // their distance s from it, b = 3 dx (its integral 1: the column's
    // height, as an integral of the water fraction along a vertical line
    // there would give it). Smooth, so that particles passing do not jump
    // it, and off the wall, so that the gap the wall keeps between itself
    // and the water does not change it.
    const clockTime clock;
    const scalar s0 = 4*dx;
    const scalar b = 3*dx;
    for (absorber& a : absorbers_)
    {
        const label nPaddle = a.X.size();
        scalarList X(nPaddle);
        forAll(X, k)
        {
            X[k] = a.at(k, t);
        }
        DynamicList<label> ids;
        DynamicList<label> paddles;
        DynamicList<scalar> shares;
        forAll(fluid.r, i)
        {
            if (fluid.halo.size() && fluid.halo[i]) continue;
            const label k = a.paddle(fluid.r[i]);
            const scalar face = a.plane + X[k];
            const scalar q = (face - (a.normal & fluid.r[i]) - s0)/b;
            if (mag(q) < 1)
            {
                ids.append(fluid.id[i]);
                paddles.append(k);
                shares.append
                (
                    15/(16*b)*sqr(1 - sqr(q))*fluid.m[i]/fluid.rho[i]
                );
            }
        }
        // Every rank's, summed in the order of the ids; in 3D the
        // volume over the paddle's width
        const labelList idList(fromEveryRank<label>(ids));
        const labelList paddleList(fromEveryRank<label>(paddles));
        const scalarList shareList(fromEveryRank<scalar>(shares));
        scalarField level(nPaddle, Zero);
        for (const label j : sortedOrder(idList))
        {
            level[paddleList[j]] += shareList[j];
        }
        if (emptyDir_ < 0)
        {
            level /= a.width;
        }

        a.tRef = t;
        forAll(level, k)
        {
            if (a.depth0[k] < 0)
            {
                a.depth0[k] = level[k];
            }
            a.X[k] = X[k];
            // Outward where the water stands above its still depth
            a.U[k] =
                level[k] > 0
              ? (level[k] - a.depth0[k])*std::sqrt(mag(g)/level[k])
              : 0;

            if (mag(X[k]) > a.depthAlpha)
            {
                FatalErrorInFunction
                    << "The absorbing wall " << patchNames_[a.patch]
                    << (nPaddle > 1 ? " (paddle " + Foam::name(k) + ")" : "")
                    << " has moved " << X[k] << " m along its normal at"
                    << " time " << t << ", beyond the " << a.depthAlpha
                    << " m the floor was seeded to reach behind it (the still"
                    << " depth there): the waves it takes up are too high for"
                    << " it" << exit(FatalError);
            }
        }
    }
    seconds_ += clock.elapsedTime();
}


void Foam::sphWallMotion::writeState(dictionary& state) const
{
    if (absorbers_.empty())
    {
        return;
    }
    // (a list added to a dictionary is written to tokens at the default
    // precision)
    const fullPrecision precision;
    dictionary walls;
    for (const absorber& a : absorbers_)
    {
        dictionary d;
        d.add("depth0", a.depth0);
        d.add("X", a.X);
        d.add("U", a.U);
        d.add("time", a.tRef);
        walls.add(patchNames_[a.patch], d);
    }
    state.add("absorbingWalls", walls);
}


void Foam::sphWallMotion::readState(const dictionary& state)
{
    if (absorbers_.empty())
    {
        return;
    }
    const dictionary& walls = state.subDict("absorbingWalls");
    for (absorber& a : absorbers_)
    {
        const dictionary& d = walls.subDict(patchNames_[a.patch]);
        a.depth0 = d.get<scalarList>("depth0");
        a.X = d.get<scalarList>("X");
        a.U = d.get<scalarList>("U");
        a.tRef = d.get<scalar>("time");
        if (a.X.size() != a.depth0.size() || a.U.size() != a.depth0.size())
        {
            FatalIOErrorInFunction(d)
                << "The absorbing wall " << patchNames_[a.patch] << " has "
                << a.depth0.size() << " paddles in the restart state, "
                << "not as many as its nPaddle in constant/waveProperties"
                << exit(FatalIOError);
        }
    }
}


void Foam::sphWallMotion::collectPieces()
{
    const label nP = displacedPatches_.size();
    piecePoints_.setSize(nP);
    pieceCorners_.setSize(nP);
    pieceNormal_.setSize(nP);
    forAll(displacedPatches_, k)
    {
        const polyPatch& pp =
            restMesh_->boundaryMesh()[displacedPatches_[k]];
        const pointField& local = pp.localPoints();
        DynamicList<pieceLabels> mine(pp.size());
        DynamicList<vector> normals(pp.size());
        forAll(pp.localFaces(), facei)
        {
            const face& f = pp.localFaces()[facei];
            const vector n(normalised(pp.faceAreas()[facei]));
            if (emptyDir_ >= 0)
            {
                // The face's points on its lower side in the empty
                // direction (a one-cell-thick mesh's face has two there)
                scalar lo = GREAT;
                for (const label pi : f) lo = min(lo, local[pi][emptyDir_]);
                DynamicList<label> side(2);
                for (const label pi : f)
                {
                    if (local[pi][emptyDir_] < lo + SMALL) side.append(pi);
                }
                if (side.size() == 2)
                {
                    mine.append(pieceLabels({side[0], side[1], side[1]}));
                    normals.append(n);
                }
            }
            else
            {
                for (label j = 1; j + 1 < f.size(); ++j)
                {
                    mine.append(pieceLabels({f[0], f[j], f[j + 1]}));
                    normals.append(n);
                }
            }
        }
        piecePoints_[k].transfer(mine);

        // Every rank's pieces, in rank order
        List<pieceVectors> corners(piecePoints_[k].size());
        forAll(corners, piece)
        {
            for (label j = 0; j < 3; ++j)
            {
                corners[piece][j] = local[piecePoints_[k][piece][j]];
            }
        }
        pieceCorners_[k] = fromEveryRank<pieceVectors>(corners);
        pieceNormal_[k] = fromEveryRank<vector>(normals);
    }
}


const Foam::List<Foam::List<Foam::sphWallMotion::pieceVectors>>&
Foam::sphWallMotion::cornerDisplacements(const scalar t) const
{
    for (label k = 0; k < nKeptTimes; ++k)
    {
        if (t == keptTime_[k] && kept_[k].size() == displacedPatches_.size())
        {
            return kept_[k];
        }
    }
    const label slot = keptNext_;
    keptNext_ = (keptNext_ + 1) % nKeptTimes;
    List<List<pieceVectors>>& corners = kept_[slot];
    time_.setTime(t, 0);
    corners.setSize(displacedPatches_.size());
    forAll(displacedPatches_, k)
    {
        pointPatchVectorField& pf =
            displacement_->boundaryFieldRef()[displacedPatches_[k]];
        pf.updateCoeffs();
        const vectorField values
        (
            static_cast<const vectorField&>
            (
                refCast<const valuePointPatchField<vector>>(pf)
            )
        );
        // Clears the condition's updated flag for the next time
        pf.evaluate();

        List<pieceVectors> mine(piecePoints_[k].size());
        forAll(mine, piece)
        {
            for (label j = 0; j < 3; ++j)
            {
                mine[piece][j] = values[piecePoints_[k][piece][j]];
            }
        }
        corners[k] = fromEveryRank<pieceVectors>(mine);
    }
    keptTime_[slot] = t;
    return corners;
}


Foam::scalar Foam::sphWallMotion::largestDisplacement(const scalar t) const
{
    scalar largest = 0;
    for (const List<pieceVectors>& patchCorners : cornerDisplacements(t))
    {
        for (const pieceVectors& corners : patchCorners)
        {
            for (const vector& d : corners)
            {
                largest = max(largest, mag(d));
            }
        }
    }
    return largest;
}


Foam::vectorField Foam::sphWallMotion::followerDisplacement
(
    const scalar t
) const
{
    vectorField d(followers_.size(), Zero);
    if (followers_.empty())
    {
        return d;
    }
    const List<List<pieceVectors>>& corners = cornerDisplacements(t);
    forAll(followers_, f)
    {
        const follower& p = followers_[f];
        const pieceVectors& c = corners[p.patch][p.piece];
        d[f] = p.weight[0]*c[0] + p.weight[1]*c[1] + p.weight[2]*c[2];
    }
    return d;
}


void Foam::sphWallMotion::report(Ostream& os) const
{
    for (const absorber& a : absorbers_)
    {
        os  << "Wall patch " << patchNames_[a.patch] << " absorbs the waves"
            << " (waveVelocity, shallowWaterAbsorption): it moves along its"
            << " normal at (level - still level) sqrt(g/level), the level in"
            << " front of it from the particles (still depth "
            << a.depthAlpha << " m by alpha)";
        if (a.X.size() > 1)
        {
            os  << ", in " << a.X.size() << " paddles side by side along it"
                << " (nPaddle in constant/waveProperties), each by its level";
        }
        os  << nl;
    }
    for (const label patchi : displacedPatches_)
    {
        os  << "Wall patch " << patchNames_[patchi] << " moves as its "
            << displacement_->boundaryField()[patchi].type()
            << " condition in pointDisplacement moves its points" << nl;
    }
    forAll(functions_, m)
    {
        os  << "Wall motion " << functions_[m].type() << " of the "
            << moves_[m] << " (constant/dynamicMeshDict)";
        DynamicList<word> mine;
        forAll(patchMotion_, patchi)
        {
            if (patchMotion_[patchi] == m) mine.append(patchNames_[patchi]);
        }
        os  << ", wall patches " << flatOutput(mine) << nl;
    }
}
