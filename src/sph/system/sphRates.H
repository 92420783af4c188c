/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphRates

Description
    The rates of one force evaluation, and the time-step limits they imply.

\*---------------------------------------------------------------------------*/

#ifndef sphRates_H
#define sphRates_H

#include "vectorField.H"
#include "scalarField.H"
#include "symmTensorField.H"
#include "sphPairArrays.H"

namespace Foam
{

class sphRates
{
public:
    //- Fluid acceleration (with gravity)
    vectorField dudt;
    //- Fluid velocity of the position update (XSPH corrected)
    vectorField drdt;
    //- Density rates of fluid and boundary particles (the boundary's
    //  only with dynamic boundary particles)
    scalarField drhodtFluid;
    scalarField drhodtBoundary;
    //- With density diffusion: sum_j w_ij of each fluid particle, the
    //  weight of its own density in its diffusion term (empty without)
    scalarField diffusionDiagonal;
    //- min_i sqrt(h/|dudt_i|) and min_i h/(c_i + max_j |h v_ij.r_ij/(r_ij^2+eta^2)|)
    scalar dtForce;
    scalar dtViscous;
    //- Workspace: tau_i/rho_i^2 of the SPS closure (sps on only)
    symmTensorField spsStress;
    //- Workspace: the fluid's and the boundary's state as the pair loop
    //  reads it (filled by sphInteraction::computeRates)
    sphPairArrays fluidArrays;
    sphPairArrays boundaryArrays;

    //- Bytes held, workspace included
    double byteSize() const
    {
        return
            double(dudt.size() + drdt.size())*sizeof(vector)
          + double
            (
                drhodtFluid.size() + drhodtBoundary.size()
              + diffusionDiagonal.size()
            )*sizeof(scalar)
          + double(spsStress.size())*sizeof(symmTensor)
          + fluidArrays.byteSize() + boundaryArrays.byteSize();
    }

    void setSize(const label nFluid, const label nBoundary)
    {
        dudt.setSize(nFluid);
        drdt.setSize(nFluid);
        drhodtFluid.setSize(nFluid);
        drhodtBoundary.setSize(nBoundary);
    }
};

} // End namespace Foam

#endif
