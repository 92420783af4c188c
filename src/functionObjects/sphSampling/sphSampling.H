/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::sphSampling

Description
    What the SPH function objects need of a sphFoam run: the particles, found
    in the mesh registry (none in a run of another solver, such as interFoam
    on the same controlDict: the function object then says so once and does
    nothing), and the values at a point.

    interpolate() gives the values at a point from the fluid particles with
    kernel-normalised (Shepard) sums; where less than half of the support in
    the fluid domain is wet, the values fade to zero instead (no spikes from
    a lone droplet). It also gives the water fraction: the fluid's share of
    the kernel support that lies in the fluid domain,
    min(1, sum_f V W/(1 - sum_b V W)), f the fluid and b the boundary
    particles.

    Next to a wall (boundary particles within the kernel support of the
    point, sum_b V W > 0.1) the pressure is the first-order fit of the
    fluid pressure at the point itself (sphLinearFit, the fit the modified
    dynamic boundaries use), not an average faded by the wall layers
    (docs/method.md, section 12). sphProbes reads pressure on a wall as the
    force on it per area instead (sphWallPressure), unless told to use
    this fit.

SourceFiles
    sphSampling.C

\*---------------------------------------------------------------------------*/

#ifndef sphSampling_H
#define sphSampling_H

#include "sphSystem.H"
#include "sphParticleCount.H"
#include "functionObject.H"
#include "fvMesh.H"

namespace Foam
{
namespace sphSampling
{
    //- Values of the particles at a point
    struct sample
    {
        scalar waterFraction;
        scalar p;
        vector U;
        scalar rho;
    };

    //- The particles of the run, or nullptr (said once, through warned)
    const sphSystem* find
    (
        const objectRegistry& obr,
        const functionObject& fo,
        bool& warned
    );

    //- The running system's particle count (find must have found it)
    const sphParticleCount& count(const objectRegistry& obr);

    //- Values at point x
    sample interpolate(const sphSystem& s, const point& x);

    //- Whether this rank evaluates samples at x: the rank owning x's
    //  cell of the neighbour grid, whose particles and halos hold every
    //  neighbour of x (always in serial)
    bool evaluates(const sphSystem& s, const point& x);

    //- Samples as scalars (sampleWidth each), to send, and back
    constexpr label sampleWidth = 6;
    scalarField pack(const UList<sample>& values);
    sample unpack(const scalarField& packed, const label i);

    //- In parallel: every rank's values, each set on the one rank that
    //  evaluated it and zero elsewhere, summed into every rank's list
    //  (exact: the other terms are zeros)
    void share(List<sample>& values);

    //- Sum of values over the particles P (halos left out) in an order
    //  that does not depend on the decomposition: per cell of the
    //  neighbour grid cells (whose particles are on one rank, by id), then
    //  the cells in order. The same bits on any number of ranks.
    template<class Type>
    Type sumByCell
    (
        const cellLinkedList& cells,
        const sphParticles& P,
        const UList<Type>& values
    )
    {
        List<Type> partial(cells.cellStart().size() - 1, Zero);
        forAll(values, i)
        {
            if (!P.halo[i])
            {
                partial[P.cell[i]] += values[i];
            }
        }
        if (Pstream::parRun())
        {
            // Each cell's sum from its rank, zeros from the others
            Pstream::listCombineGather(partial, plusEqOp<Type>());
        }
        Type total = Zero;
        for (const Type& v : partial)
        {
            total += v;
        }
        Pstream::scatter(total);
        return total;
    }
}
}

#endif
