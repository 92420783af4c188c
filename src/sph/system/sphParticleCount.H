/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphParticleCount

Description
    The count of a run's fluid particles, over all ranks: seeded at the
    first time, created since (by inflow), and removed since, lost (left
    the mesh through a wall) or gone out (through an outflow). The cloud
    of any time holds seeded + created - lost - out of them, which a
    restart checks; the run's state carries the count, and the mass of
    each kind (per unit depth in a 2D case, as the particles' masses), each
    summed in the order of the particles' ids so that any number of ranks
    gives the same bits.

\*---------------------------------------------------------------------------*/

#ifndef sphParticleCount_H
#define sphParticleCount_H

#include "dictionary.H"

namespace Foam
{

class sphParticleCount
{
public:

    label seeded = 0;
    label created = 0;
    label lost = 0;
    label out = 0;
    //- The inlets' buffer particles (in the cloud, not in the domain)
    label buffer = 0;

    scalar massCreated = 0;
    scalar massLost = 0;
    scalar massOut = 0;

    //- The fluid particles there are now
    label expected() const
    {
        return seeded + created - lost - out + buffer;
    }

    //- Into the run's state
    void write(dictionary& state) const
    {
        state.add("nFluidInitial", seeded);
        state.add("nCreated", created);
        state.add("nLost", lost);
        state.add("nOut", out);
        state.add("nBuffer", buffer);
        state.add("massCreated", massCreated);
        state.add("massLost", massLost);
        state.add("massOut", massOut);
    }

    //- From the run's state (a state without inflow or outflow counts
    //  has none)
    void read(const dictionary& state)
    {
        seeded = state.get<label>("nFluidInitial");
        created = state.getOrDefault<label>("nCreated", 0);
        lost = state.get<label>("nLost");
        out = state.getOrDefault<label>("nOut", 0);
        buffer = state.getOrDefault<label>("nBuffer", 0);
        massCreated = state.getOrDefault<scalar>("massCreated", 0);
        massLost = state.getOrDefault<scalar>("massLost", 0);
        massOut = state.getOrDefault<scalar>("massOut", 0);
    }

    //- What the count is made of, for messages
    string sum() const
    {
        string s = Foam::name(seeded) + " seeded";
        if (created) s += ", " + Foam::name(created) + " created";
        s += ", " + Foam::name(lost) + " lost";
        if (out) s += ", " + Foam::name(out) + " gone out";
        if (buffer) s += ", " + Foam::name(buffer) + " in inlet buffers";
        return s;
    }
};

} // End namespace Foam

#endif
