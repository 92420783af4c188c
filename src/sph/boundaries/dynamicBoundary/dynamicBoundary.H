/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::dynamicBoundary

Description
    Dynamic boundary particles (Crespo et al. 2007), `boundary dbc;`
    (docs/method.md, section 7): the boundary particles take the continuity
    equation over their fluid neighbours,
        drho_b/dt = sum_j m_j (u_b - v_j) . grad_b W_bj,
    u_b their wall's velocity (zero for a still wall), and are integrated
    with the fluid's scheme, never below rho0; the pressure follows from
    the equation of state as the fluid's does.

SourceFiles
    dynamicBoundary.C

\*---------------------------------------------------------------------------*/

#ifndef dynamicBoundary_H
#define dynamicBoundary_H

#include "sphBoundary.H"

namespace Foam
{

class dynamicBoundary
:
    public sphBoundary
{
public:

    //- Runtime type information
    TypeName("dbc");

    explicit dynamicBoundary(const sphSettings& settings)
    :
        sphBoundary(settings)
    {}

    // Member Functions

        //- Nothing: the density is integrated
        void update(sphSystem&) const override {}

        //- The continuity equation over the fluid neighbours
        void densityRates(const sphSystem& s, sphRates& rates) const
            override;

        //- rho = max(base + dt drho/dt, rho0)
        void advanceDensity
        (
            sphSystem& s,
            const scalarField& drhodt,
            const scalar dt,
            const densityStep from
        ) const override;
};

} // End namespace Foam

#endif
