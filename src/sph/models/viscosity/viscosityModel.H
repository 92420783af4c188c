/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::viscosityModel

Description
    The viscous term of the momentum equation, entry `viscosity`
    (docs/method.md, sections 6 and 6a):
        artificial: Monaghan's artificial viscosity, coefficient `alpha`
        laminar:    Morris et al. (1997) laminar viscosity in the form of
                    Lo & Shao (2002), with the kinematic viscosity nu of the
                    water in constant/transportProperties (interFoam's);
                    `sps on` adds the sub-particle-scale stress of
                    Dalrymple & Rogers (2006), section 6b
    Between fluid and wall particles either is multiplied by
    `wallViscosityFactor` (default 1; 0 leaves the wall free of viscous
    drag, as DualSPHysics' ViscoBoundFactor 0). And the pair policies the
    particle loop is instantiated with: the viscosity and the stress
    (sphPair::noStress, sphPair::spsStress). Each viscosity
    policy gives a scalar added to the pressure term (multiplying grad W)
    and a vector added to the acceleration; maxMu collects the term of
    Monaghan & Kos' viscous time-step condition.

SourceFiles
    viscosityModel.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModel_H
#define viscosityModel_H

#include "sphSettings.H"
#include "sphPairPolicy.H"
#include "vector.H"
#include "symmTensor.H"

namespace Foam
{

namespace sphPair
{

//- Monaghan (1992): Pi_ij = -alpha cbar mu_ij/rhobar for approaching pairs
struct artificialViscosity
{
    //- No term along v_ij (velocityFactor is zero)
    static constexpr bool velocityTerm = false;

    scalar alpha;
    scalar h;
    scalar eta2;

    template<class T>
    inline T scalarTerm
    (
        const T vr, const T r2, const T ci, const T cj, const T rhoi,
        const T rhoj, T& maxMu
    ) const
    {
        const T mu = T(h)*vr/(r2 + T(eta2));
        const T magMu = mu < T(0) ? -mu : mu;
        maxMu = maxMu > magMu ? maxMu : magMu;
        // Zero for separating pairs (vr >= 0), without a branch (the pair
        // loop is vectorised): the same bits as h min(vr, 0)/(r^2 + eta^2)
        // without its division
        const T muApproach = vr < T(0) ? mu : T(0);
        return T(-alpha)*(ci + cj)*muApproach/(rhoi + rhoj);
    }

    //- Scale the coefficient (the pairs with wall particles)
    void scale(const scalar f)
    {
        alpha *= f;
    }

    //- Factor of v_ij in the acceleration (none for this model)
    template<class T>
    inline T velocityFactor(const T, const T, const T, const T, const T)
    const
    {
        return T(0);
    }
};


//- Lo & Shao (2002): m_j 4 nu (r_ij . grad W)/((rho_i + rho_j)(r^2 + eta^2)) v_ij
struct laminarViscosity
{
    static constexpr bool velocityTerm = true;

    scalar fourNu;
    scalar h;
    scalar eta2;

    template<class T>
    inline T scalarTerm
    (
        const T vr, const T r2, const T, const T, const T, const T,
        T& maxMu
    ) const
    {
        const T mu = T(h)*vr/(r2 + T(eta2));
        const T magMu = mu < T(0) ? -mu : mu;
        maxMu = maxMu > magMu ? maxMu : magMu;
        return T(0);
    }

    //- Factor of v_ij in the acceleration
    template<class T>
    inline T velocityFactor
    (
        const T dDotGradW, const T r2, const T rhoi, const T rhoj,
        const T mj
    ) const
    {
        return mj*T(fourNu)*dDotGradW/((rhoi + rhoj)*(r2 + T(eta2)));
    }

    //- Scale the coefficient (the pairs with wall particles)
    void scale(const scalar f)
    {
        fourNu *= f;
    }
};

//- No stress term: the viscosity alone
struct noStress
:
    public readsNothing
{
    static constexpr bool active = false;

    template<bool FluidPair, class T>
    inline void add
    (
        const particle<T>&, const label, const T, const T, const T, const T,
        T&, T&, T&
    ) const
    {}
};


//- The SPS stress tau_i/rho_i^2 of each fluid particle (sphSpsStress,
//  handed to the pair loop in its pair arrays), added as
//  sum_j m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad W over fluid pairs
template<class Scalar>
struct spsStress
{
    static constexpr bool active = true;

    //- tau/rho^2 of the fluid particles by component (xx, xy, xz, yy,
    //  yz, zz)
    const Scalar* tau[6];

    template<class T>
    struct particle
    {
        T t[6];
    };

    template<class T>
    particle<T> load(const label i) const
    {
        particle<T> I;
        for (direction k = 0; k < 6; ++k)
        {
            I.t[k] = tau[k][i];
        }
        return I;
    }

    //- Fluid neighbour j's part of particle i's acceleration (accx, accy,
    //  accz), (gx, gy, gz) the gradient as corrected
    template<bool FluidPair, class T>
    inline void add
    (
        const particle<T>& I, const label j, const T mj,
        const T gx, const T gy, const T gz,
        T& accx, T& accy, T& accz
    ) const
    {
        if constexpr (FluidPair)
        {
            const T txx = I.t[0] + tau[0][j], txy = I.t[1] + tau[1][j];
            const T txz = I.t[2] + tau[2][j], tyy = I.t[3] + tau[3][j];
            const T tyz = I.t[4] + tau[4][j], tzz = I.t[5] + tau[5][j];
            accx += mj*(txx*gx + txy*gy + txz*gz);
            accy += mj*(txy*gx + tyy*gy + tyz*gz);
            accz += mj*(txz*gx + tyz*gy + tzz*gz);
        }
    }
};

} // End namespace sphPair


class viscosityModel
{
public:

    enum class model { artificial, laminar };
    static const Enum<model> names;

    model type;

    //- Artificial viscosity coefficient
    scalar alpha;

    //- Factor on the viscosity between fluid and wall particles (as
    //  DualSPHysics' ViscoBoundFactor; 1: the fluid's)
    scalar wallFactor;

    //- Kinematic viscosity of the water [m^2/s] (laminar; 0 otherwise)
    scalar nu;

    //- The SPS turbulence closure (laminar only)
    bool sps;

    //- Smagorinsky and Yoshizawa (Blin) constants of the SPS closure
    static constexpr scalar spsSmagorinsky = 0.12;
    static constexpr scalar spsBlin = 0.0066;

    //- Read `viscosity`, `alpha`, `wallViscosityFactor` and `sps`; laminar
    //  reads nu from transport
    //  (constant/transportProperties; may be null for artificial)
    viscosityModel
    (
        const sphSettings& settings,
        const dictionary* transport
    );

    //- The pair loop's terms for smoothing length h (eta^2 = 0.01 h^2)
    sphPair::artificialViscosity artificialTerm(const scalar h) const
    {
        return {alpha, h, 0.01*h*h};
    }

    sphPair::laminarViscosity laminarTerm(const scalar h) const
    {
        return {4*nu, h, 0.01*h*h};
    }
};


} // End namespace Foam

#endif
