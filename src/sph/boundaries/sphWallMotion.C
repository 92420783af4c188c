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
    return autoPtr<sphWallMotion>::New(mesh, dict, wallPatches, emptyDir);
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
    emptyDir_(emptyDir)
{
    List<labelList> cells;
    read(mesh, dict, cells);
    assignPatches(mesh, wallPatches, cells);
}


Foam::sphWallMotion::~sphWallMotion()
{}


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
    else
    {
        FatalIOErrorInFunction(dict)
            << "motionSolver " << solver << ": sphFoam moves its walls with"
            << " the rigid motions of solidBody and multiSolidBodyMotionSolver"
            << " (OpenFOAM's solidBodyMotionFunctions); it cannot follow "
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
    const_cast<Time&>(time_).setTime(t, 0);
    return functions_[m].transformation();
}


void Foam::sphWallMotion::setReference(sphParticles& boundary) const
{
    boundary.r0 = boundary.r;
    boundary.wallPoint0 = boundary.wallPoint;
    boundary.uWall.setSize(boundary.size());
    boundary.uWall = Zero;
}


Foam::scalar Foam::sphWallMotion::place
(
    sphParticles& boundary,
    const scalar t
) const
{
    const label nM = functions_.size();
    List<septernion> T(nM), before(nM), after(nM);
    forAll(functions_, m)
    {
        T[m] = transformation(m, t);
        before[m] = transformation(m, t - deltaT);
        after[m] = transformation(m, t + deltaT);
    }

    sphParticles& B = boundary;
    const bool mdbc = B.wallPoint0.size() == B.size();
    const label nB = B.size();
    const label e = emptyDir_;
    scalar maxSpeed2 = 0;
    #pragma omp parallel for schedule(static) reduction(max:maxSpeed2)
    for (label i = 0; i < nB; ++i)
    {
        const label m = patchMotion(B.patch[i]);
        if (m < 0)
        {
            continue;
        }
        const point& r0 = B.r0[i];
        vector u =
            (after[m].transformPoint(r0) - before[m].transformPoint(r0))
           /(2*deltaT);
        point r = T[m].transformPoint(r0);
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
            point w = T[m].transformPoint(B.wallPoint0[i]);
            if (e >= 0) w[e] = B.wallPoint0[i][e];
            B.wallPoint[i] = w;
        }
        maxSpeed2 = max(maxSpeed2, magSqr(u));
    }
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
    return List<septernion>(std::move(frames));
}


void Foam::sphWallMotion::report(Ostream& os) const
{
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
