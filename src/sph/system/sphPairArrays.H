/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphPairArrays

Description
    What the pair loop reads of one particle set, one flat array per
    component (structure of arrays), so that a block of lanes consecutive
    neighbours is one vector load per quantity.

    The pair arithmetic is in pairScalar: single precision (twice the
    lanes per vector), unless built with -DSPHFOAM_DOUBLE_PAIRS; the state
    the time scheme advances stays in double, and the rates are summed in
    double per particle (docs/method.md, section 13). Positions are taken
    relative to the grid's origin (so their single-precision spacing is
    that of the domain's size, not of the coordinates'), and densities also
    as rho - rho0 (so a density difference keeps its digits).

    Each array holds lanes entries past the last particle (far away,
    massless, at rest with rho0), so a block that starts at the last
    particle reads inside the arrays.

    u is the particles' velocity. The pair loop uses a boundary particle's
    u only in the continuity equation (the wall's velocity for dynamic
    boundaries, the mirrored normal velocity for mdbc); in the momentum
    equation it takes the wall's velocity uw, or the wall at rest where the
    walls stand still.

SourceFiles
    sphPairArrays.C

\*---------------------------------------------------------------------------*/

#ifndef sphPairArrays_H
#define sphPairArrays_H

#include "sphParticles.H"
#include "symmTensorField.H"
#include "point.H"

namespace Foam
{

#ifdef SPHFOAM_DOUBLE_PAIRS
typedef double pairScalar;
#else
typedef float pairScalar;
#endif

class sphPairArrays
{
public:

    typedef List<pairScalar> pairList;

    //- Neighbours per block of the pair loop: one 32-byte vector (the
    //  width GCC takes for it, also with AVX-512; 16-lane blocks were 26 %
    //  slower, with more lanes outside the support). Lane l of a block
    //  starting at j0 takes neighbour j0 + l whatever the machine's vector
    //  width, so the sums depend neither on it nor on the alignment or the
    //  number of threads
    static constexpr label lanes = 32/sizeof(pairScalar);

    pairList x, y, z;
    pairList ux, uy, uz;
    pairList rho, rhoMinusRho0, p, pOverRho2, c, m;

    //- Boundary particles of moving walls: the wall's velocity by
    //  component; empty where the walls stand still
    pairList uwx, uwy, uwz;

    //- SPS stress tau/rho^2 by component (xx, xy, xz, yy, yz, zz); empty
    //  unless setStress was called
    pairList tau[6];

    //- Copy the state of particles, positions relative to origin
    void set(const sphParticles& P, const scalar rho0, const point& origin);

    //- Copy the wall velocity of boundary particles (none where the
    //  walls stand still: uWall empty)
    void setWallVelocity(const sphParticles& B);

    //- Copy the SPS stress of each particle (sps on only)
    void setStress(const UList<symmTensor>& tauOverRho2);

    //- Bytes held
    double byteSize() const;

};

} // End namespace Foam

#endif
