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
#include "vector.H"

namespace Foam
{

class densityDiffusionModel
{
public:

    enum class model { none, molteni, fourtakas };
    static const Enum<model> names;

    model type;
    scalar delta;

    explicit densityDiffusionModel(const sphSettings& settings);
};


namespace sphPair
{

// Each policy gives the term of a fluid pair as weight x difference:
//     D_i += w_ij (rho_j - rho_i - rho^H_ji),
//     w_ij = 2 delta h c0 (r_ji . grad_i W_ij)/(r^2 + eta^2) V_j >= 0,
// so that the pair loop can also sum the weights (the diagonal the Verlet
// step needs, docs/method.md section 3a)

struct noDiffusion
{
    template<class T>
    inline T weight(const T, const T, const T, const T) const
    {
        return T(0);
    }

    template<class T>
    inline T difference
    (
        const T, const T, const T, const T, const T, const T, const T
    ) const
    {
        return T(0);
    }
};


struct molteniDiffusion
{
    //- 2 delta h c0
    scalar coef;
    scalar eta2;

    //- dDotGradW = r_ij . grad_i W_ij (<= 0)
    template<class T>
    inline T weight
    (
        const T dDotGradW, const T r2, const T mj, const T rhoj
    ) const
    {
        return T(coef)*(-dDotGradW)/(r2 + T(eta2))*(mj/rhoj);
    }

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
    public molteniDiffusion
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

} // End namespace Foam

#endif
