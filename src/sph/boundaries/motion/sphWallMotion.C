/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWallMotion.H"
#include "sphFloatingBodies.H"
#include "sphParticles.H"
#include "IOdictionary.H"
#include "solidBodyMotionFunction.H"
#include "cellSet.H"
#include "sphWallPatches.H"
#include "clockTime.H"
#include "triPointRef.H"
#include "barycentric2D.H"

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
    read(mesh, dict, wallPatches, cells);
    assignPatches(mesh, wallPatches, cells);
    if (functions_.empty() && !bodies_)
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
    const boolList& wallPatches,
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
    else if (solver == "rigidBodyMotion" || solver == "sixDoFRigidBodyMotion")
    {
        bodies_.reset
        (
            new sphFloatingBodies
            (
                sphBodyDynamics::New(solver, mesh, coeffs),
                mesh, coeffs, wallPatches, emptyDir_
            )
        );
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
            << " (OpenFOAM's solidBodyMotionFunctions), as the conditions"
            << " of pointDisplacement move the wall patches of a displacement"
            << " solver (displacementLaplacian, ...), or with the bodies of"
            << " rigidBodyMotion or sixDoFRigidBodyMotion that the water"
            << " moves; it cannot follow "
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
    if (bodies_)
    {
        forAll(patches, patchi)
        {
            const label b = bodies_->bodyOfPatch(patchi);
            if (b >= 0)
            {
                patchMotion_[patchi] = functions_.size() + b;
            }
        }
    }
}

Foam::septernion Foam::sphWallMotion::transformation
(
    const label m,
    const scalar t
) const
{
    if (m >= functions_.size())
    {
        return bodies_->at(m - functions_.size(), t).T;
    }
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
    if (bodies_)
    {
        bodies_->setReference(boundary);
    }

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
    // The floating bodies' velocity is their own
    List<sphFloatingBodies::pose> bodyPose(bodies_ ? bodies_->size() : 0);
    forAll(bodyPose, b)
    {
        bodyPose[b] = bodies_->at(b, t);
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
        if (m >= nM)
        {
            const sphFloatingBodies::pose& P = bodyPose[m - nM];
            r = P.T.transformPoint(r0);
            w = P.T.transformPoint(w);
            u = P.velocity(r);
        }
        else if (m >= 0)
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
    // Water where a floating body was seeded, once it has moved away, is
    // in the domain in the body's frame
    for (label b = 0; bodies_ && b < bodies_->size(); ++b)
    {
        frames.append(inv(bodies_->at(b, t).T));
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
    boundBox swept(box);
    const pointField corners(box.points());
    scalar largest = 0;
    for (label k = 0; k <= nSamples; ++k)
    {
        const scalar t = sampleTime(t0, t1, k);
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
    // The speed of motion m at the points r, largest over the samples
    auto fastest = [&](const label m, const UList<point>& r)
    {
        scalar largest = 0;
        for (label k = 0; k <= nSamples; ++k)
        {
            const scalar t = sampleTime(t0, t1, k);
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
        const scalar t = sampleTime(t0, t1, k);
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
    if (bodies_)
    {
        bodies_->report(os);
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

void Foam::sphWallMotion::advanceBodies
(
    const sphSystem& s,
    const scalar t0,
    const scalar t1
)
{
    const clockTime clock;
    bodies_->advance(s, t0, t1);
    seconds_ += clock.elapsedTime();
}

void Foam::sphWallMotion::writeBodies(const objectRegistry& db) const
{
    if (bodies_)
    {
        bodies_->write(db);
    }
}

// ************************************************************************* //
