/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphInflow

Description
    Water that comes in through inlets (docs/method.md, section 11): a
    buffer of fluid particles behind each inlet patch, as deep as the
    boundary layers, moving at the inlet's velocity. They take part in the
    pair loop as fluid (the water in front of the inlet has its support
    full), but impose sets their acceleration to zero and their position
    rate to the inlet's velocity, so every time scheme moves them by U dt.
    A buffer particle that has crossed the patch's plane joins the fluid
    (created), and a new one takes its place at the back of the buffer,
    with its velocity, density and mass, and the next id. The ids are given
    in the order of the crossing particles' ids over all ranks, the same on
    any number of ranks and threads.

SourceFiles
    sphInflow.C

\*---------------------------------------------------------------------------*/

#ifndef sphInflow_H
#define sphInflow_H

#include "sphParticles.H"
#include "List.H"
#include "word.H"
#include "point.H"

namespace Foam
{

class sphRates;

//- An inlet: a planar open patch with a velocity into the domain
struct sphInlet
{
    label patch;
    word name;
    //- Velocity of the water it brings
    vector U;
    //- A point of the patch's plane, and its unit normal into the domain
    point origin;
    vector normal;
    //- Depth of the buffer behind the patch
    scalar depth;

    //- Signed distance of p from the plane, positive in the domain
    scalar distance(const point& p) const { return (p - origin) & normal; }
};


class sphInflow
{
    //- The inlets, and the inlet of each patch index (-1: none)
    List<sphInlet> inlets_;
    labelList inletOf_;

public:

    //- The next id to give a created particle (the same on every rank)
    label nextId;

    sphInflow(const List<sphInlet>& inlets, const label nPatches);

    const List<sphInlet>& inlets() const { return inlets_; }

    //- The inlet of patch (or nullptr)
    const sphInlet* inletOf(const label patch) const
    {
        return
            patch >= 0 && patch < inletOf_.size() && inletOf_[patch] >= 0
          ? &inlets_[inletOf_[patch]] : nullptr;
    }

    //- The buffer particles' rates: no acceleration, the inlet's velocity
    void impose(const sphParticles& fluid, sphRates& rates) const;

    //- The buffer particles that crossed into the domain join the fluid,
    //  a new one behind each; returns how many (over all ranks) and sets
    //  mass to theirs (summed in id order)
    label admit(sphParticles& fluid, scalar& mass);
};

} // End namespace Foam

#endif
