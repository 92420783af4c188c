/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

// sphWallMotion: the absorbing walls (their set-up from
// constant/waveProperties, their motion from the water level in front of
// them, their state for an exact restart)

#include "sphWallMotion.H"
#include "sphFloatingBodies.H"
#include "sphParticles.H"
#include "IOdictionary.H"
#include "sphWallPatches.H"
#include "volFields.H"
#include "clockTime.H"
#include "fullPrecision.H"
#include "MinMax.H"
#include "fromEveryRank.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
    if (bodies_)
    {
        bodies_->writeState(state);
    }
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
    if (bodies_)
    {
        bodies_->readState(state);
    }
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

// ************************************************************************* //
