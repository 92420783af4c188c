/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/
/*---------------------------------------------------------------------------*\
Description
    Particle systems for the unit tests: lattices and random sets of fluid
    particles in a box, without a mesh.

\*---------------------------------------------------------------------------*/

#ifndef sphTestSystems_H
#define sphTestSystems_H

#include "sphSystem.H"
#include "sphStep.H"
#include "sphTimeSchemes.H"
#include "sphDensityFilters.H"
#include "IStringStream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "Random.H"
#include "sphPairArrays.H"
#include <limits>

namespace Foam
{
namespace sphTest
{

//- Relative tolerance of a rate from the pair loop against the same sum
//  done by hand in double: a hundred round-offs of the pair arithmetic
//  (single precision unless built with SPHFOAM_DOUBLE_PAIRS), and no
//  looser than 1e-12
constexpr scalar pairTolerance =
    100*std::numeric_limits<pairScalar>::epsilon() > 1e-12
  ? 100*std::numeric_limits<pairScalar>::epsilon() : 1e-12;

//- A dictionary read from its text
inline dictionary parse(const string& text)
{
    IStringStream is(text);
    return dictionary(is);
}

//- Settings as constant/sphProperties would give them: the source paper's
//  plain scheme (the project's etc/caseDicts/paperScheme, docs/
//  validation.md), whose answers the tests compute by hand, so that they do not
//  move with the project's defaults; then the given entries, which replace
//  the scheme's
inline dictionary settings(const string& entries)
{
    const fileName scheme
    (
        getEnv("SPHFOAM_PROJECT_DIR")/"etc"/"caseDicts"/"paperScheme"
    );
    IFstream is(scheme);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot read " << scheme << " (source etc/bashrc first)"
            << exit(FatalError);
    }
    dictionary dict(is);
    dict.merge(parse(entries));
    return dict;
}

//- n^nDims fluid particles of spacing dx from the origin (z = 0 in 2D),
//  density rho0 and mass rho0 dx^nDims; jitter (fraction of dx) moves
//  each particle at random, and random velocities of size uMax are given
inline sphParticles lattice
(
    const label nDims,
    const label n,
    const scalar dx,
    const scalar rho0,
    const scalar jitter = 0,
    const scalar uMax = 0,
    const label seed = 1
)
{
    Random rnd(seed);
    const label nz = nDims == 3 ? n : 1;
    sphParticles p;
    p.setSize(n*n*nz);
    label k = 0;
    for (label iz = 0; iz < nz; ++iz)
    for (label iy = 0; iy < n; ++iy)
    for (label ix = 0; ix < n; ++ix)
    {
        point r((ix + 0.5)*dx, (iy + 0.5)*dx, nDims == 3 ? (iz + 0.5)*dx : 0);
        vector u(Zero);
        for (label d = 0; d < nDims; ++d)
        {
            r[d] += jitter*dx*(rnd.sample01<scalar>() - 0.5);
            u[d] = uMax*(2*rnd.sample01<scalar>() - 1);
        }
        p.r[k] = r;
        p.u[k] = u;
        p.uPrev[k] = u;
        p.rho[k] = rho0*(1 + 0.01*jitter*(rnd.sample01<scalar>() - 0.5));
        p.rhoPrev[k] = p.rho[k];
        p.m[k] = rho0*std::pow(dx, nDims);
        p.id[k] = k;
        ++k;
    }
    return p;
}

//- Box holding a lattice of n particles of spacing dx
inline boundBox latticeBox(const label nDims, const label n, const scalar dx)
{
    return boundBox
    (
        point(-dx, -dx, nDims == 3 ? -dx : 0),
        point((n + 1)*dx, (n + 1)*dx, nDims == 3 ? (n + 1)*dx : 0)
    );
}

} // End namespace sphTest
} // End namespace Foam

#endif
