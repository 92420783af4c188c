/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::densityDiffusionModel

Description
    A diffusive term in the continuity equation against the pressure noise
    of WCSPH (docs/method.md, section 3a), entry `densityDiffusion` with
    coefficient `delta` (default 0.1):
        none:      the source paper's scheme
        molteni:   Molteni & Colagrossi (2009)
        fourtakas: Fourtakas et al. (2019): the hydrostatic part of the
                   density difference is subtracted, so that still water
                   stays still (the default)

    Between fluid particles i and j (r_ji = r_j - r_i):
        D_i += delta h c0 sum_j 2 (rho_j - rho_i - rho^H_ji)
               (r_ji . grad_i W_ij)/(r^2 + eta^2) V_j
    with rho^H_ji = 0 (molteni) or the hydrostatic density difference of
    the Tait equation of state (fourtakas):
        rho^H_ji = rho(p_i + rho0 g . r_ji) - rho_i
                 = rho_i ((1 + x)^(1/gamma) - 1),  x = rho0 g . r_ji/(B + p_i),
    evaluated by its series to x^5 (x is about 1e-3 between neighbours), so
    that it vanishes to round-off in water at rest.

SourceFiles
    densityDiffusionModel.C

\*---------------------------------------------------------------------------*/

#ifndef densityDiffusionModel_H
#define densityDiffusionModel_H

#include "sphSettings.H"
#include "sphPairPolicy.H"
#include "vector.H"

namespace Foam
{

namespace sphPair
{

// Each policy gives the term of a fluid pair as weight x difference:
//     D_i += w_ij (rho_j - rho_i - rho^H_ji),
//     w_ij = 2 delta h c0 (r_ji . grad_i W_ij)/(r^2 + eta^2) V_j >= 0,
// and sums the weights per particle (the diagonal the Verlet step needs,
// docs/method.md section 3a)

struct noDiffusion
:
    public readsNothing
{
    static constexpr bool active = false;

    template<class T, label L>
    struct sums {};

    template<bool FluidPair, class T, label L>
    inline void add
    (
        sums<T, L>&, const label, const particle<T>&, const bool,
        const T, const T, const T, const T, const T, const T, const T,
        const T, const T, const T, T&
    ) const
    {}

    template<class T, label L>
    scalar diagonal(const sums<T, L>&) const
    {
        return 0;
    }
};


//- The weights and their sums; Difference (derived from it) gives the
//  density difference
template<class Difference>
struct weightedDiffusion
{
    static constexpr bool active = true;

    //- 2 delta h c0
    scalar coef;
    scalar eta2;
    //- 1/(B + p_i) of the fluid particles
    const scalar* invBp;

    template<class T>
    struct particle
    {
        T invBp;
    };

    template<class T>
    particle<T> load(const label i) const
    {
        return {T(invBp[i])};
    }

    template<class T, label L>
    struct sums
    {
        T diag[L] = {};
    };

    //- dDotGradW = r_ij . grad_i W_ij (<= 0)
    template<class T>
    inline T weight
    (
        const T dDotGradW, const T r2, const T mj, const T rhoj
    ) const
    {
        return T(coef)*(-dDotGradW)/(r2 + T(eta2))*(mj/rhoj);
    }

    //- Fluid neighbour j's term added to dr (lane l, in: within the
    //  support); drhoi, drhoj: rho - rho0; (dx, dy, dz) = r_i - r_j
    template<bool FluidPair, class T, label L>
    inline void add
    (
        sums<T, L>& S, const label l, const particle<T>& I, const bool in,
        const T dDotGradW, const T r2, const T mj, const T rhoj,
        const T rhoi, const T drhoi, const T drhoj,
        const T dx, const T dy, const T dz, T& dr
    ) const
    {
        if constexpr (FluidPair)
        {
            // d masked too: the padding's distance would overflow the
            // hydrostatic series (0*inf)
            const T w = weight(dDotGradW, r2, mj, rhoj);
            const T mx = in ? dx : T(0), my = in ? dy : T(0);
            const T mz = in ? dz : T(0);
            dr +=
                w
               *static_cast<const Difference&>(*this).difference
                (
                    rhoi, drhoi, drhoj, mx, my, mz, I.invBp
                );
            S.diag[l] += w;
        }
    }

    //- sum_j w_ij of the particle
    template<class T, label L>
    scalar diagonal(const sums<T, L>& S) const
    {
        return laneSum(S.diag);
    }
};


struct molteniDiffusion
:
    public weightedDiffusion<molteniDiffusion>
{
    //- drhoi, drhoj: rho - rho0 (a density difference from them is exact)
    template<class T>
    inline T difference
    (
        const T, const T drhoi, const T drhoj, const T, const T, const T,
        const T
    ) const
    {
        return drhoj - drhoi;
    }
};


//- The weights of molteni, the hydrostatic part taken out of the difference
struct fourtakasDiffusion
:
    public weightedDiffusion<fourtakasDiffusion>
{
    //- rho0 g, by component (plain scalars vectorise in the pair loop)
    scalar rho0gx, rho0gy, rho0gz;
    //- Series coefficients of (1 + x)^(1/gamma) - 1
    scalar a1, a2, a3, a4, a5;

    //- drhoi, drhoj: rho - rho0; (dx, dy, dz) = r_i - r_j;
    //  invBpi = 1/(B + p_i)
    template<class T>
    inline T difference
    (
        const T rhoi, const T drhoi, const T drhoj,
        const T dx, const T dy, const T dz, const T invBpi
    ) const
    {
        const T x = -(T(rho0gx)*dx + T(rho0gy)*dy + T(rho0gz)*dz)*invBpi;
        const T rhoH =
            rhoi*(x*(T(a1) + x*(T(a2) + x*(T(a3) + x*(T(a4) + x*T(a5))))));
        return drhoj - drhoi - rhoH;
    }

    //- Coefficients for the Tait exponent gamma
    void setSeries(const scalar gamma)
    {
        const scalar e = 1/gamma;
        a1 = e;
        a2 = a1*(e - 1)/2;
        a3 = a2*(e - 2)/3;
        a4 = a3*(e - 3)/4;
        a5 = a4*(e - 4)/5;
    }
};

} // End namespace sphPair


class densityDiffusionModel
{
public:

    enum class model { none, molteni, fourtakas };
    static const Enum<model> names;

    model type;
    scalar delta;

    explicit densityDiffusionModel(const sphSettings& settings);

    //- The pair loop's term of kind Term (molteni, fourtakas) for smoothing
    //  length h and sound speed c0 (eta^2 = 0.01 h^2), from the fluid
    //  particles' 1/(B + p); fourtakas' rho0 g and series are set after
    template<class Term>
    Term pairTerm(const scalar h, const scalar c0, const scalar* invBp) const
    {
        Term term;
        term.coef = 2*delta*h*c0;
        term.eta2 = 0.01*h*h;
        term.invBp = invBp;
        return term;
    }

    sphPair::fourtakasDiffusion fourtakasTerm
    (
        const scalar h,
        const scalar c0,
        const scalar* invBp,
        const vector& rho0g,
        const scalar gamma
    ) const
    {
        auto term = pairTerm<sphPair::fourtakasDiffusion>(h, c0, invBp);
        term.rho0gx = rho0g.x();
        term.rho0gy = rho0g.y();
        term.rho0gz = rho0g.z();
        term.setSeries(gamma);
        return term;
    }
};


} // End namespace Foam

#endif
