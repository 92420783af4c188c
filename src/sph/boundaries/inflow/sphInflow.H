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

    The inlet's velocity is set at the start of every step (update), by the
    law of the case's U condition: a velocity in time (fixedValue,
    uniformFixedValue), or a flow rate through the patch's whole area
    (flowRateInletVelocity) or its wetted part (variableHeight-
    FlowRateInletVelocity). The wetted part of a variable-height inlet
    follows the water in front of it: its buffer lies behind the whole
    patch, and a buffer particle above the water's surface there has no
    mass (no other particle sees it and it brings nothing in); one that the
    rising water wets takes the particles' mass and the hydrostatic density
    below the surface. Its wetted area is the wetted buffer's volume over
    the buffer's depth, so that the buffer brings the flow rate whatever
    the rows of particles the surface cuts.

SourceFiles
    sphInflow.C

\*---------------------------------------------------------------------------*/

#ifndef sphInflow_H
#define sphInflow_H

#include "sphParticles.H"
#include "taitEquationOfState.H"
#include "Function1.H"
#include "List.H"
#include "word.H"
#include "point.H"

namespace Foam
{

class sphRates;
class polyMesh;

//- An inlet: a planar open patch that brings water into the domain
class sphInlet
{
public:

    //- How its velocity is given: the case's U condition
    enum class law { velocity, flowRate, wettedFlowRate };

    label patch;
    word name;
    //- The U condition it was read from
    word condition;
    //- A point of the patch's plane, and its unit normal into the domain
    point origin;
    vector normal;
    //- Depth of the buffer behind the patch
    scalar depth;

    law kind;
    //- The velocity in time (law velocity)
    autoPtr<Function1<vector>> velocity;
    //- The flow rate in time (the other laws): volume per time, or mass
    //  per time (massFlowRate) to divide by the water's density
    autoPtr<Function1<scalar>> flowRate;
    bool massFlowRate;

    //- Its velocity now, and (wetted flow rate) the height of the water's
    //  surface at it
    vector U;
    scalar surface;

    sphInlet();

    //- Copies clone the laws (OpenFOAM's List copies by assignment, which
    //  an autoPtr would take the law away from the list copied)
    sphInlet(const sphInlet& inlet);
    void operator=(const sphInlet& inlet);

    //- Signed distance of p from the plane, positive in the domain
    scalar distance(const point& p) const { return (p - origin) & normal; }
};


class sphInflow
{
    //- The inlets, and the inlet of each patch index (-1: none)
    List<sphInlet> inlets_;
    labelList inletOf_;

    //- Each inlet's area (summed in one order on any ranks) and its
    //  highest point's height
    scalarField area_;
    scalarField top_;

    //- Up (against gravity), its magnitude, the lattice spacing, the
    //  particles' mass and volume (a 2D mesh's thickness times their
    //  area) and the equation of state (a wetted buffer particle's mass
    //  and density)
    vector up_;
    scalar magG_;
    scalar dx_;
    scalar mass_;
    scalar volume_;
    taitEquationOfState eos_;

    //- The height of the water's surface in front of inlet k: the top of
    //  the highest particle of the domain within its depth
    scalar measureSurface(const sphParticles& fluid, const label k) const;

    //- A variable-height inlet's wetted area: its wetted buffer's volume
    //  over its depth (the volume it brings as it moves by its depth)
    scalar wettedArea(const sphParticles& fluid, const label k) const;

public:

    //- The next id to give a created particle (the same on every rank)
    label nextId;

    sphInflow
    (
        const List<sphInlet>& inlets,
        const polyMesh& mesh,
        const vector& g,
        const scalar dx,
        const scalar mass,
        const scalar volume,
        const taitEquationOfState& eos
    );

    //- The inlet of patch (or nullptr)
    const sphInlet* inletOf(const label patch) const
    {
        return
            patch >= 0 && patch < inletOf_.size() && inletOf_[patch] >= 0
          ? &inlets_[inletOf_[patch]] : nullptr;
    }

    //- Whether an inlet's buffer lies behind its whole patch (wetted as
    //  the water at it rises) rather than behind its wetted faces
    static bool wholePatch(const sphInlet& inlet)
    {
        return inlet.kind == sphInlet::law::wettedFlowRate;
    }

    //- At time t (the start of a step): each inlet's velocity from its
    //  law, its buffer particles at it; a variable-height inlet's buffer
    //  wetted below the water's surface in front of it. Stops when a
    //  velocity points out of the domain or a variable-height inlet has
    //  no water in front of it
    void update(sphParticles& fluid, const scalar t);

    //- The buffer particles' rates: no acceleration, the inlet's velocity
    void impose(const sphParticles& fluid, sphRates& rates) const;

    //- The buffer particles with mass that crossed into the domain join
    //  the fluid, a new one behind each (one without mass goes back
    //  itself); returns how many joined (over all ranks) and sets mass to
    //  theirs (summed in id order)
    label admit(sphParticles& fluid, scalar& mass);

    //- A line for the log: each inlet's velocity (and surface)
    void report(Ostream& os) const;
};

} // End namespace Foam

#endif
