/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphWallPacking

Description
    Packs the fluid lattice next to inclined and curved walls before the
    run starts. A lattice of fluid particles meets a wall that follows the
    surface (sphWallSurface) with gaps from 0.5 dx to 1.5 dx; left so, the
    first steps push the particles into place and the tank rings with
    pressure waves of several per cent that take seconds to die out.

    The fluid particles within twice the kernel support of a surface
    particle are moved down the gradient of the kernel sum C = sum_j V W(r_ij),
    dr = -D grad C with D = h^2/4, every other particle fixed, for
    nIterations steps of at most dx/20: the packing the kernel sees
    becomes even, walls included. Particles within the support of the
    free surface (a lattice point in the mesh that holds no water) stay
    where they are, where C is not meant to be even.

    The packing runs on every rank over the whole lattice's water, so the
    positions are the same on any number of ranks; each rank then takes
    its own particles' positions. Nothing moves in a case without surface
    particles (walls along the lattice, curved walls in 3D).

SourceFiles
    sphWallPacking.C

\*---------------------------------------------------------------------------*/

#ifndef sphWallPacking_H
#define sphWallPacking_H

#include "sphSeeding.H"
#include "sphKernel.H"

namespace Foam
{

class sphWallPacking
{
public:

    //- Steps of the relaxation
    static constexpr label nIterations = 200;

    //- Pack the fluid points of S next to its surface particles
    static void pack(sphSeeding& S, const sphKernel& kernel, const scalar dx);
};

} // End namespace Foam

#endif
