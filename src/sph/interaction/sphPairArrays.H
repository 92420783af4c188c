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
    neighbours is one vector load per quantity. Each array holds lanes
    entries past the last particle (far away, massless, at rest with rho0),
    so a block that starts at the last particle reads inside the arrays.

    uRho is the velocity in the continuity equation: the fluid's own
    velocity, or for boundary particles their velocity (zero for dynamic
    boundaries, the mirrored normal velocity for mdbc) while their velocity
    in the momentum equation is zero (a wall at rest).

SourceFiles
    sphPairArrays.C

\*---------------------------------------------------------------------------*/

#ifndef sphPairArrays_H
#define sphPairArrays_H

#include "sphParticles.H"
#include "symmTensorField.H"

namespace Foam
{

class sphPairArrays
{
public:

    //- Neighbours per block of the pair loop: lane l of a block starting
    //  at j0 takes neighbour j0 + l, whatever the vector width, so the sums
    //  do not depend on the machine's alignment or the number of threads
    static constexpr label lanes = 8;

    scalarList x, y, z;
    scalarList ux, uy, uz;
    scalarList rho, p, pOverRho2, c, m;

    //- Copy the state of particles; u is zero for boundary particles
    //  (fluid false), whose velocity goes to uRho only
    void set(const sphParticles& P, const bool fluid, const scalar rho0);

    //- SPS stress tau/rho^2 by component (xx, xy, xz, yy, yz, zz), with
    //  the same padding; empty unless setStress was called
    scalarList tau[6];

    //- Copy the SPS stress of each particle (sps on only)
    void setStress(const UList<symmTensor>& tauOverRho2);

    //- Continuity velocity (the same storage as u for the fluid)
    const scalar* uRhoX() const { return uRho_[0]; }
    const scalar* uRhoY() const { return uRho_[1]; }
    const scalar* uRhoZ() const { return uRho_[2]; }

    //- Bytes held per particle
    static constexpr label bytesPerParticle()
    {
        return 14*sizeof(scalar);
    }

private:

    scalarList uRhoStore_[3];
    const scalar* uRho_[3] = {nullptr, nullptr, nullptr};
};

} // End namespace Foam

#endif
