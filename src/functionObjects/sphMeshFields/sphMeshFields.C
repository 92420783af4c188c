/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphMeshFields.H"
#include "sphSampling.H"
#include "sphWallMotion.H"
#include "sphDecomposition.H"
#include "timeControlFunctionObject.H"
#include "uniformDimensionedFields.H"
#include "zeroGradientFvPatchFields.H"
#include "PstreamBuffers.H"
#include "HashSet.H"

namespace
{

using namespace Foam;

//- Whether control c runs at the coming call of the function objects (as
//  Foam::timeControl::execute decides, without its side effects; a clock
//  or cpu time control always)
bool acts(const Foam::timeControl& c, const Time& t)
{
    switch (c.control())
    {
        case Foam::timeControl::ocNone:
        case Foam::timeControl::ocOnEnd:
            return false;
        case Foam::timeControl::ocTimeStep:
        {
            const label n = label(c.interval());
            return n <= 1 || t.timeIndex() % n == 0;
        }
        case Foam::timeControl::ocWriteTime:
            return t.writeTime();
        case Foam::timeControl::ocRunTime:
        case Foam::timeControl::ocAdjustableRunTime:
            return
                label
                (
                    (t.value() - t.startTime().value() + 0.5*t.deltaTValue())
                   /c.interval()
                ) > c.executionIndex();
        default:
            return true;
    }
}


//- Whether the function object of this type and dictionary reads fields
//  only when it writes: OpenFOAM's samplers do nothing in execute(),
//  whose control runs at every step unless set
bool readsOnWrite(const word& type, const dictionary& dict)
{
    static const wordHashSet writeOnly
    {
        "probes", "patchProbes", "sets", "fieldMinMax", "volFieldValue",
        "surfaceFieldValue", "writeObjects"
    };
    return
        writeOnly.found(type)
     || (type == "surfaces" && !dict.getOrDefault("sampleOnExecute", false));
}


//- The density of the second phase of constant/transportProperties (0 if
//  it names none)
scalar secondPhaseDensity(const fvMesh& mesh)
{
    const IOdictionary dict
    (
        IOobject
        (
            "transportProperties",
            mesh.time().constant(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );
    wordList phases;
    if
    (
        dict.readIfPresent("phases", phases) && phases.size() == 2
     && dict.isDict(phases[1]) && dict.subDict(phases[1]).found("rho")
    )
    {
        return dimensionedScalar("rho", dimDensity, dict.subDict(phases[1]))
            .value();
    }
    return 0;
}


template<class Type>
GeometricField<Type, fvPatchField, volMesh> registered
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims
)
{
    return GeometricField<Type, fvPatchField, volMesh>
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensioned<Type>(dims, Zero),
        zeroGradientFvPatchField<Type>::typeName
    );
}

}


bool Foam::sphMeshFields::isProjectType(const word& type)
{
    // The SPH measurements read the particles; the VOF twins interFoam's
    // field, and stay inactive in an SPH run
    return
        type.starts_with("sph")
     || type == "interfaceHeight" || type == "surgeFront"
     || type == "waterVolume";
}


Foam::sphMeshFields::sphMeshFields(const fvMesh& mesh, const sphSystem& system)
:
    mesh_(mesh),
    system_(system),
    alpha_(registered<scalar>(mesh, system.params.alphaField, dimless)),
    U_(registered<vector>(mesh, "U", dimVelocity)),
    p_(registered<scalar>(mesh, "p", dimPressure)),
    pRgh_(registered<scalar>(mesh, "p_rgh", dimPressure)),
    rho_(registered<scalar>(mesh, "rho", dimDensity)),
    rhoAir_(secondPhaseDensity(mesh)),
    ghRef_(0),
    updated_(-1)
{
    const uniformDimensionedScalarField hRef
    (
        IOobject
        (
            "hRef",
            mesh.time().constant(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        ),
        dimensionedScalar("hRef", dimLength, Zero)
    );
    ghRef_ = -mag(system.g)*hRef.value();
}


bool Foam::sphMeshFields::needed() const
{
    const Time& t = mesh_.time();
    const functionObjectList& list = t.functionObjects();
    for (label i = 0; i < list.size(); ++i)
    {
        const functionObject& fo = list[i];
        const auto* tc = isA<functionObjects::timeControl>(fo);
        if (!tc)
        {
            // Not wrapped in a time control: runs at every call
            if (!isProjectType(fo.type()))
            {
                return true;
            }
            continue;
        }
        const word& type = tc->filter().type();
        if
        (
            !isProjectType(type)
         && (
                acts(tc->writeControl(), t)
             || (
                    !readsOnWrite(type, tc->dict())
                 && acts(tc->executeControl(), t)
                )
            )
        )
        {
            return true;
        }
    }
    return false;
}


void Foam::sphMeshFields::update()
{
    const Time& t = mesh_.time();
    if (updated_ == t.timeIndex() || !needed())
    {
        return;
    }
    compute();
    updated_ = t.timeIndex();
}


void Foam::sphMeshFields::compute()
{
    const sphSystem& s = system_;

    // Where each cell centre is now
    septernion toWorld(septernion::I);
    if (s.wallMotion && s.wallMotion->wholeMesh())
    {
        toWorld = inv(s.wallMotion->inverseFrames(s.wallTime)[0]);
    }
    const vectorField& C = mesh_.C();
    pointField x(C.size());
    forAll(C, celli)
    {
        x[celli] = toWorld.transformPoint(C[celli]);
    }

    List<sphSampling::sample> values(x.size());
    if (!s.decomposition)
    {
        forAll(x, celli)
        {
            values[celli] = sphSampling::interpolate(s, x[celli]);
        }
    }
    else
    {
        // Each point to the rank owning its place, the values back
        const label nRanks = Pstream::nProcs();
        List<DynamicList<label>> asked(nRanks);
        forAll(x, celli)
        {
            asked[s.decomposition->owner(x[celli])].append(celli);
        }
        PstreamBuffers questions(Pstream::commsTypes::nonBlocking);
        forAll(asked, rank)
        {
            UOPstream os(rank, questions);
            os << pointField(UIndirectList<point>(x, asked[rank]));
        }
        questions.finishedSends();
        PstreamBuffers answers(Pstream::commsTypes::nonBlocking);
        for (label rank = 0; rank < nRanks; ++rank)
        {
            UIPstream is(rank, questions);
            const pointField points(is);
            List<sphSampling::sample> found(points.size());
            forAll(points, k)
            {
                found[k] = sphSampling::interpolate(s, points[k]);
            }
            UOPstream os(rank, answers);
            os << sphSampling::pack(found);
        }
        answers.finishedSends();
        for (label rank = 0; rank < nRanks; ++rank)
        {
            UIPstream is(rank, answers);
            const scalarField packed(is);
            forAll(asked[rank], k)
            {
                values[asked[rank][k]] = sphSampling::unpack(packed, k);
            }
        }
    }

    forAll(values, celli)
    {
        const sphSampling::sample& v = values[celli];
        const scalar a = v.waterFraction;
        const scalar rho = a*v.rho + (1 - a)*rhoAir_;
        alpha_[celli] = a;
        U_[celli] = v.U;
        p_[celli] = v.p;
        rho_[celli] = rho;
        pRgh_[celli] = v.p - rho*((s.g & x[celli]) - ghRef_);
    }
    for (volScalarField* f : {&alpha_, &p_, &pRgh_, &rho_})
    {
        f->correctBoundaryConditions();
    }
    U_.correctBoundaryConditions();
}
