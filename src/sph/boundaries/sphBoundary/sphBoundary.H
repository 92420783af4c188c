/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphBoundary

Description
    The wall boundary treatment, entry `boundary` of constant/sphProperties
    (docs/method.md, sections 7 and 7a), a run-time selectable family:
        dbc   dynamic boundary particles (dynamicBoundary, the default)
        mdbc  modified dynamic boundary particles (modifiedDynamicBoundary)

    A member owns everything its kind does with the boundary particles:
    what it needs of them (check), how deep a rank's halo must reach
    (haloLayers), their density and the velocity they carry into the pair
    loop before the pressures are derived (update), their density rates
    (densityRates) and how those are integrated (advanceDensity), the force
    of the fluid on them (forces) and the wall pressure measured from it
    (wallPressure). The motion of the walls (sphWallMotion) places the
    particles and sets their wall velocity, which is also the velocity they
    carry unless the member's update replaces it.

    The members are called once per step, outside the pair loop; the pair
    loop sees only the boundary particles' state.

SourceFiles
    sphBoundary.C
    sphBoundaryForces.C

\*---------------------------------------------------------------------------*/

#ifndef sphBoundary_H
#define sphBoundary_H

#include "sphSettings.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "scalarField.H"
#include "vectorField.H"
#include "point.H"

namespace Foam
{

class sphSystem;
class sphRates;
class sphParticles;

class sphBoundary
{
public:

    //- Which density one step of a time scheme starts from
    enum class densityStep
    {
        //- rho + dt drho/dt; the previous density becomes rho (Verlet's
        //  Euler step, the symplectic predictor)
        fromCurrent,
        //- rho_prev + dt drho/dt; the previous density becomes rho
        //  (Verlet's leapfrog step)
        fromPrevious,
        //- rho_prev + dt drho/dt; the previous density kept (the
        //  symplectic corrector)
        correct
    };

    //- Runtime type information
    TypeName("sphBoundary");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphBoundary,
        settings,
        (const sphSettings& settings),
        (settings)
    );

    // Constructors

        explicit sphBoundary(const sphSettings&) {}

    // Selectors

        //- Select by the `boundary` entry (default dbc)
        static autoPtr<sphBoundary> New(const sphSettings& settings);

    //- Destructor
    virtual ~sphBoundary() = default;

    // Member Functions

        //- Check the seeded or read boundary particles carry what this
        //  treatment needs (a FatalError if not)
        virtual void check(const sphParticles& boundary) const;

        //- Layers of cells (one kernel support wide) a rank's halo must
        //  reach for this treatment's sums: 2 (the rates of the first halo
        //  layer are then complete, and what they take from the
        //  neighbours' neighbours: the kernel gradient correction, the SPS
        //  stress)
        virtual label haloLayers
        (
            const sphParticles& boundary,
            const scalar support
        ) const;

        //- Before the pressures are derived: the boundary particles'
        //  density and velocity from the fluid around them, where the
        //  treatment takes them from there (nothing for dbc)
        virtual void update(sphSystem& s) const = 0;

        //- The boundary particles' density rates, rates.drhodtBoundary
        //  (sized)
        virtual void densityRates(const sphSystem& s, sphRates& rates) const
            = 0;

        //- Advance the boundary particles' densities over dt
        virtual void advanceDensity
        (
            sphSystem& s,
            const scalarField& drhodt,
            const scalar dt,
            const densityStep from
        ) const = 0;

        //- Force of the fluid on each listed boundary particle (pressure
        //  and artificial viscosity, the reaction of the symmetric form;
        //  in list order)
        virtual void forces
        (
            const sphSystem& s,
            const labelUList& particles,
            vectorField& force
        ) const;

        //- The same for every boundary particle
        void forces(const sphSystem& s, vectorField& force) const;

        //- Whether x lies on a wall (within dx/2 of the wall of its
        //  nearest boundary particle); if so, p is the water's pressure on
        //  it there, as a transducer measures it (sphWallPressure)
        virtual bool wallPressure
        (
            const sphSystem& s,
            const point& x,
            scalar& p
        ) const;
};

} // End namespace Foam

#endif
