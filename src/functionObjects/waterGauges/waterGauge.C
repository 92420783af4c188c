/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "waterGauge.H"
#include "functionObjectTools.H"
#include "uniformDimensionedFields.H"
#include "IOmanip.H"

Foam::functionObjects::waterGauge::waterGauge
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    nPoints_(1000),
    up_(0, 1, 0),
    fixedLocations_(true),
    restUp_(0, 1, 0),
    warnedOutside_(false),
    search_(mesh_, polyMesh::FACE_PLANES)
{
    read(dict);
}


bool Foam::functionObjects::waterGauge::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    dict.readEntry("locations", locations_);
    nPoints_ = dict.getOrDefault<label>("nPoints", 1000);
    if (nPoints_ < 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'nPoints' is " << nPoints_ << ": allowed is nPoints"
            << " >= 10" << exit(FatalIOError);
    }
    fixedLocations_ = dict.getOrDefault<bool>("fixedLocations", true);

    const uniformDimensionedVectorField g
    (
        IOobject
        (
            "g",
            time_.constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    if (mag(g.value()) <= 0)
    {
        FatalErrorInFunction
            << type() << ' ' << name() << " measures along gravity, but g in "
            << g.objectPath() << " is zero" << exit(FatalError);
    }
    up_ = -g.value()/mag(g.value());

    makeLines(septernion::I, true);
    heightFile_.clear();
    positionFile_.clear();
    return true;
}


void Foam::functionObjects::waterGauge::makeLines
(
    const septernion& T,
    const bool asRead
)
{
    // As read, a gauge with no boundary below is an error; later, a gauge
    // fixed in space that the moving tank has left reads no water
    const boundBox& bb = mesh_.bounds();
    const scalar big = 2*bb.mag();
    const scalar tiny = 1e-9*bb.mag();
    restUp_ = fixedLocations_ ? T.r().invTransform(up_) : up_;
    restLocations_.setSize(locations_.size());
    lower_.setSize(locations_.size());
    upper_.setSize(locations_.size());

    forAll(locations_, i)
    {
        point L =
            fixedLocations_ ? T.invTransformPoint(locations_[i]) : locations_[i];
        // 2D: on the middle plane, off the empty faces
        const Vector<label>& solD = mesh_.solutionD();
        for (direction d = 0; d < 3; ++d)
        {
            if (solD[d] == -1) L[d] = 0.5*(bb.min()[d] + bb.max()[d]);
        }
        restLocations_[i] = L;

        if (!firstBoundaryHit(L + tiny*restUp_, L - big*restUp_, lower_[i]))
        {
            if (asRead)
            {
                FatalErrorInFunction
                    << type() << ' ' << name() << ": location "
                    << locations_[i] << " has no boundary below it along"
                    << " gravity" << exit(FatalError);
            }
            if (!warnedOutside_)
            {
                WarningInFunction
                    << type() << ' ' << name() << ": location "
                    << locations_[i] << " (fixed in space) is outside the"
                    << " moving tank at time " << time_.timeName()
                    << ": it reads no water while it is" << endl;
                warnedOutside_ = true;
            }
            lower_[i] = L;
            upper_[i] = L;
            continue;
        }
        if
        (
            !firstBoundaryHit
            (
                lower_[i] + tiny*restUp_, lower_[i] + big*restUp_, upper_[i]
            )
        )
        {
            upper_[i] = lower_[i];
        }
    }
}


bool Foam::functionObjects::waterGauge::firstBoundaryHit
(
    const point& start,
    const point& end,
    point& hit
) const
{
    // This rank's first hit on a face of the domain's boundary (the faces
    // between ranks are not), then the nearest over the ranks
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    scalar distance = GREAT;
    point p = Zero;
    // On the line itself: the intersection's coordinates across the line
    // carry the round-off of the face's triangles, which differ with the
    // decomposition
    const vector along = normalised(end - start);
    for (const pointIndexHit& h : search_.intersections(start, end))
    {
        if (!patches[patches.whichPatch(h.index())].coupled())
        {
            distance = (h.hitPoint() - start) & along;
            p = start + distance*along;
            break;
        }
    }
    const scalar nearest = returnReduce(distance, minOp<scalar>());
    if (nearest >= GREAT)
    {
        return false;
    }
    // The point of the lowest rank that has the nearest, to all (exact:
    // the other ranks add zeros)
    label from = distance == nearest ? Pstream::myProcNo() : Pstream::nProcs();
    reduce(from, minOp<label>());
    if (from != Pstream::myProcNo())
    {
        p = Zero;
    }
    hit = returnReduce(p, sumOp<vector>());
    return true;
}


void Foam::functionObjects::waterGauge::openFiles()
{
    heightFile_ = functionObjectTools::newFile(*this, time_, "height.dat");
    positionFile_ = functionObjectTools::newFile(*this, time_, "position.dat");

    for (OFstream* os : {heightFile_.get(), positionFile_.get()})
    {
        *os << "# Interface height (" << type() << ")" << nl;
        forAll(locations_, i)
        {
            *os << "# Location " << i << ' ' << locations_[i] << nl;
        }
    }
    *heightFile_ << "# Time";
    *positionFile_ << "# Time";
    forAll(locations_, i)
    {
        *heightFile_ << tab << "hB" << i << tab << "hL" << i;
        *positionFile_ << tab << "position" << i;
    }
    *heightFile_ << endl;
    *positionFile_ << endl;
}


bool Foam::functionObjects::waterGauge::write()
{
    if (!ready())
    {
        return true;
    }
    if (!heightFile_)
    {
        openFiles();
    }

    OFstream& height = *heightFile_;
    OFstream& position = *positionFile_;
    height << time_.timeOutputValue();
    position << time_.timeOutputValue();

    // The lines are in the frame of the mesh as read; a moving tank takes
    // them where it is (and a gauge fixed in space is cut by it there)
    const bool moving = tankMoves();
    const septernion T(moving ? tankFrame() : septernion::I);
    if (moving && fixedLocations_)
    {
        makeLines(T, false);
    }
    auto place = [&](const point& x)
    {
        return moving ? T.transformPoint(x) : x;
    };

    // Every point's fraction from the one rank that has it (zero on the
    // others), then summed along each line in order: the same on any
    // number of ranks
    scalarField fraction(locations_.size()*nPoints_);
    forAll(locations_, i)
    {
        const vector line = upper_[i] - lower_[i];
        for (label k = 0; k < nPoints_; ++k)
        {
            fraction[i*nPoints_ + k] =
                waterFraction(place(lower_[i] + ((k + 0.5)/nPoints_)*line));
        }
    }
    functionObjectTools::sumOverRanks(fraction);

    forAll(locations_, i)
    {
        const scalar length = mag(upper_[i] - lower_[i]);
        scalar hB = 0;
        for (label k = 0; k < nPoints_; ++k)
        {
            hB += fraction[i*nPoints_ + k];
        }
        hB *= length/nPoints_;
        const scalar hL = hB - ((restLocations_[i] - lower_[i]) & restUp_);

        height << tab << hB << tab << hL;
        position << tab << place(lower_[i] + hB*restUp_);
    }
    height << endl;
    position << endl;
    return true;
}
