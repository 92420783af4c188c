/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphOpenPatches.H"
#include "sphWallPatches.H"
#include "Time.H"
#include "volFields.H"
#include "sphInflow.H"
#include "Constant.H"

const Foam::wordList Foam::sphOpenPatches::outflowConditions
({
    "zeroGradient", "inletOutlet", "pressureInletOutletVelocity",
    "pressureInletVelocity", "outletPhaseMeanVelocity", "outletInlet",
    "fluxCorrectedVelocity", "advective", "waveTransmissive"
});


const Foam::wordList Foam::sphOpenPatches::inflowConditions
({
    "fixedValue", "uniformFixedValue", "flowRateInletVelocity",
    "variableHeightFlowRateInletVelocity", "surfaceNormalFixedValue",
    "cylindricalInletVelocity", "turbulentInlet", "waveVelocity"
});


namespace
{

//- Stop on an inlet's input sphFoam could never run (velocity out of the
//  domain, a flow rate through no area, no water at the start): the
//  errors the inlet will keep
void checkInlet
(
    const Foam::polyPatch& pp,
    const Foam::dictionary& U,
    const Foam::fileName& file,
    const Foam::volScalarField* alpha
)
{
    using namespace Foam;
    const word type(U.get<word>("type"));
    const vectorField n(pp.faceNormals());
    const scalar area = returnReduce(sum(mag(pp.faceAreas())), sumOp<scalar>());
    if (type == "fixedValue" && U.found("value"))
    {
        const vectorField value("value", U, pp.size());
        scalar outward = -GREAT;
        forAll(value, facei)
        {
            outward = max(outward, value[facei] & n[facei]);
        }
        reduce(outward, maxOp<scalar>());
        if (outward > 0)
        {
            FatalIOErrorInFunction(U)
                << "Open patch " << pp.name() << " of " << file.c_str()
                << ": its fixedValue velocity points out of the domain (U"
                << " along the outward normal " << outward << " m/s): an"
                << " inlet's velocity points into the water it brings"
                << exit(FatalIOError);
        }
    }
    if
    (
        (type == "flowRateInletVelocity" || type.starts_with("variableHeight"))
     && area <= 0
    )
    {
        FatalIOErrorInFunction(U)
            << "Open patch " << pp.name() << " of " << file.c_str()
            << " has a flow rate (" << type << ") and no area: a flow rate"
            << " needs faces to pass through" << exit(FatalIOError);
    }
    // Wetted at the start: the water of its cells (setFields); a variable
    // height's flow rate needs it as OpenFOAM's does (its velocity is the
    // flow rate over the wetted area)
    if (alpha)
    {
        scalar wet = 0;
        const labelUList& cells = pp.faceCells();
        forAll(cells, facei)
        {
            wet = max(wet, alpha->primitiveField()[cells[facei]]);
        }
        if (returnReduce(wet, maxOp<scalar>()) < 0.5)
        {
            FatalErrorInFunction
                << "Open patch " << pp.name() << " of " << file.c_str()
                << " brings water in (" << type << ") but no cell beside"
                << " it holds water at the start (" << alpha->name()
                << " below 0.5): give its cells water (setFields)"
                << exit(FatalError);
        }
    }
}

//- A uniform value of U's entry key ("uniform v" on every rank holding
//  faces of the patch: a processor folder's U lists none where its rank
//  holds none); false where it is not uniform
template<class Type>
bool uniformEntry
(
    const Foam::polyPatch& pp,
    const Foam::dictionary& U,
    const Foam::word& key,
    Type& value
)
{
    using namespace Foam;
    bool uniform = true;
    value = pTraits<Type>::min;
    if (pp.size())
    {
        ITstream& is = U.lookup(key);
        uniform = (word(is) == "uniform");
        if (uniform)
        {
            value = pTraits<Type>(is);
        }
    }
    reduce(uniform, andOp<bool>());
    reduce(value, maxOp<Type>());
    return uniform;
}


//- The law of an inlet's velocity from its U condition; false where
//  sphFoam cannot run it
bool readLaw
(
    const Foam::polyPatch& pp,
    const Foam::dictionary& U,
    Foam::sphInlet& inlet
)
{
    using namespace Foam;
    typedef sphInlet::law law;
    const word type(U.get<word>("type"));
    if (type == "fixedValue" || type == "surfaceNormalFixedValue")
    {
        vector value(Zero);
        if (type == "fixedValue")
        {
            if (!U.found("value") || !uniformEntry(pp, U, "value", value))
            {
                return false;
            }
        }
        else
        {
            // U = refValue times the outward normal
            scalar ref = 0;
            if (!uniformEntry(pp, U, "refValue", ref))
            {
                return false;
            }
            value = -ref*inlet.normal;
        }
        inlet.kind = law::velocity;
        inlet.velocity.reset(new Function1Types::Constant<vector>("U", value));
    }
    else if (type == "uniformFixedValue")
    {
        inlet.kind = law::velocity;
        inlet.velocity = Function1<vector>::New("uniformValue", U);
    }
    else if (type == "flowRateInletVelocity")
    {
        // Over the whole patch (OpenFOAM's: Q over the patch's area)
        inlet.kind = law::flowRate;
        inlet.massFlowRate = !U.found("volumetricFlowRate");
        inlet.flowRate = Function1<scalar>::New
        (
            inlet.massFlowRate ? "massFlowRate" : "volumetricFlowRate", U
        );
    }
    else if (type == "variableHeightFlowRateInletVelocity")
    {
        // Over the wetted part (OpenFOAM's: Q over the water's area)
        inlet.kind = law::wettedFlowRate;
        inlet.flowRate = Function1<scalar>::New("flowRate", U);
    }
    else
    {
        return false;
    }
    inlet.condition = type;
    return true;
}


//- A planar patch: the inlet's plane, from the face with the lowest
//  centre; false where the patch is not planar
bool planarInlet
(
    const Foam::polyPatch& pp,
    const Foam::scalar depth,
    Foam::sphInlet& inlet
)
{
    using namespace Foam;
    // The plane through the face with the lowest centre (by x, then y,
    // then z, over every rank's faces): the same bits however the mesh is
    // decomposed
    typedef FixedList<scalar, 6> faceKey;
    struct lowestOp
    {
        faceKey operator()(const faceKey& a, const faceKey& b) const
        {
            return b < a ? b : a;
        }
    };
    faceKey lowest(VGREAT);
    forAll(pp, facei)
    {
        const point& c = pp.faceCentres()[facei];
        const vector n(normalised(pp.faceAreas()[facei]));
        const faceKey key({c.x(), c.y(), c.z(), n.x(), n.y(), n.z()});
        lowest = lowestOp()(lowest, key);
    }
    reduce(lowest, lowestOp());
    const point centre(lowest[0], lowest[1], lowest[2]);
    const vector n(lowest[3], lowest[4], lowest[5]);
    // Planar: every face's centre on the plane and its normal along it
    scalar worst = 1;
    scalar off = 0;
    forAll(pp, facei)
    {
        const vector nf(normalised(pp.faceAreas()[facei]));
        worst = min(worst, nf & n);
        off = max(off, mag((pp.faceCentres()[facei] - centre) & n));
    }
    reduce(worst, minOp<scalar>());
    reduce(off, maxOp<scalar>());
    if (worst < 1 - 1e-6 || off > 1e-6*depth)
    {
        return false;
    }
    inlet.patch = pp.index();
    inlet.name = pp.name();
    inlet.origin = centre;
    inlet.normal = vector::zero - n;  // (no -0 in the log)
    inlet.depth = depth;
    return true;
}

} // End anonymous namespace


Foam::List<Foam::sphInlet> Foam::sphOpenPatches::check
(
    const polyMesh& mesh,
    const boolList& wall,
    const volScalarField* alpha,
    const scalar depth
)
{
    DynamicList<sphInlet> inlets;
    fileName file;
    const dictionary U(sphWallPatches::firstConditions(mesh, "U", &file));
    if (U.empty())
    {
        // A case without U: every open patch lets the water out
        return List<sphInlet>();
    }
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (wall[pp.index()] || pp.type() != polyPatch::typeName)
        {
            continue;
        }
        const dictionary* d = U.findDict(pp.name(), keyType::REGEX);
        const word type
        (
            d ? d->getOrDefault<word>("type", word::null) : word::null
        );
        if (outflowConditions.found(type))
        {
            continue;
        }
        const bool inflow = inflowConditions.found(type);
        if (inflow)
        {
            checkInlet(pp, *d, file, alpha);
            sphInlet inlet;
            if (planarInlet(pp, depth, inlet) && readLaw(pp, *d, inlet))
            {
                inlets.append(inlet);
                continue;
            }
        }
        FatalErrorInFunction
            << "Open patch " << pp.name() << " has "
            << (d ? "the condition " : "no condition") << type.c_str()
            << " on U in " << file.c_str()
            << (
                   inflow
                 ? ": water comes in through it, and sphFoam lets water in"
                   " only through a planar patch with a uniform velocity"
                   " (fixedValue, surfaceNormalFixedValue,"
                   " uniformFixedValue) or a flow rate"
                   " (flowRateInletVelocity,"
                   " variableHeightFlowRateInletVelocity)."
                 : ", which sphFoam cannot read as an outflow or a wall."
               )
            << nl << "    An open patch lets the water out; its U condition"
            << " one of " << outflowConditions << ". A wall is of type wall,"
            << " or a patch with one of " << sphWallPatches::wallConditions
            << " or fixedValue uniform (0 0 0)" << exit(FatalError);
    }
    return List<sphInlet>(std::move(inlets));
}
