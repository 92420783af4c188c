/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

// sphWallMotion: the walls moved by 0/pointDisplacement (the patches'
// pieces, their corners' displacement by OpenFOAM's conditions, the
// boundary particles that follow them, how far a paddle goes back)

#include "sphWallMotion.H"
#include "sphParticles.H"
#include "IOdictionary.H"
#include "valuePointPatchField.H"
#include "sphWallPatches.H"
#include "volFields.H"
#include "triPointRef.H"
#include "fromEveryRank.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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

Foam::Map<Foam::scalar> Foam::sphWallMotion::drawnBack
(
    const scalar t0,
    const scalar t1
) const
{
    scalarField back(displacedPatches_.size(), Zero);
    for (label k = 0; k <= nSamples && back.size(); ++k)
    {
        const scalar t = sampleTime(t0, t1, k);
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

// ************************************************************************* //
