/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::modifiedDynamicBoundary

Description
    Modified dynamic boundary particles (English et al. 2021),
    `boundary mdbc;` (docs/method.md, section 7a). Each boundary particle b
    knows the nearest point w_b of the mesh's wall faces (from seeding);
    its ghost node x_b = 2 w_b - r_b lies in the fluid, mirrored through
    the wall. Every step, the pressure at x_b is fitted to first order from
    the fluid particles around it (sphPressureFit) and extrapolated to r_b:
        p_b = p(x_b) + grad p(x_b) . (r_b - x_b),
    which is exact for a linear (hydrostatic) pressure field, and
    rho_b = max(rho(p_b), rho0) by the equation of state. A dry ghost node
    gives rho0; an ill-conditioned fit the Shepard average of the fluid
    pressure. The velocity the particle carries is the fluid's at the
    ghost node mirrored about the wall's where it approaches the wall, the
    wall's own elsewhere. Nothing is integrated.

SourceFiles
    modifiedDynamicBoundary.C

\*---------------------------------------------------------------------------*/

#ifndef modifiedDynamicBoundary_H
#define modifiedDynamicBoundary_H

#include "sphBoundary.H"

namespace Foam
{

class modifiedDynamicBoundary
:
    public sphBoundary
{
public:

    //- Runtime type information
    TypeName("mdbc");

    explicit modifiedDynamicBoundary(const sphSettings& settings)
    :
        sphBoundary(settings)
    {}

    // Member Functions

        //- Every boundary particle needs its wall point
        void check(const sphParticles& boundary) const override;

        //- The ghost nodes lie twice a boundary particle's depth into the
        //  fluid, and their fits reach a support beyond
        label haloLayers
        (
            const sphParticles& boundary,
            const scalar support
        ) const override;

        //- Density and velocity from the ghost nodes
        void update(sphSystem& s) const override;

        //- None: the density is not integrated
        void densityRates(const sphSystem& s, sphRates& rates) const
            override;

        //- Nothing
        void advanceDensity
        (
            sphSystem&,
            const scalarField&,
            const scalar,
            const densityStep
        ) const override
        {}
};

} // End namespace Foam

#endif
