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
        none
        molteni:   Molteni & Colagrossi (2009)
        fourtakas: Fourtakas et al. (2019): the hydrostatic part of the
                   density difference is subtracted, so that still water
                   stays still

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
    inline scalar weight
    (
        const scalar, const scalar, const scalar, const scalar
    ) const
    {
        return 0;
    }

    inline scalar difference
    (
        const scalar, const scalar, const vector&, const scalar
    ) const
    {
        return 0;
    }
};


struct molteniDiffusion
{
    //- 2 delta h c0
    scalar coef;
    scalar eta2;

    //- dDotGradW = r_ij . grad_i W_ij (<= 0)
    inline scalar weight
    (
        const scalar dDotGradW, const scalar r2, const scalar mj,
        const scalar rhoj
    ) const
    {
        return coef*(-dDotGradW)/(r2 + eta2)*(mj/rhoj);
    }

    inline scalar difference
    (
        const scalar rhoi, const scalar rhoj, const vector&, const scalar
    ) const
    {
        return rhoj - rhoi;
    }
};


//- The weights of molteni, the hydrostatic part taken out of the difference
struct fourtakasDiffusion
:
    public molteniDiffusion
{
    //- rho0 g
    vector rho0g;
    //- Series coefficients of (1 + x)^(1/gamma) - 1
    scalar a1, a2, a3, a4, a5;

    //- d = r_i - r_j; invBpi = 1/(B + p_i)
    inline scalar difference
    (
        const scalar rhoi, const scalar rhoj, const vector& d,
        const scalar invBpi
    ) const
    {
        const scalar x = -(rho0g & d)*invBpi;
        const scalar rhoH = rhoi*(x*(a1 + x*(a2 + x*(a3 + x*(a4 + x*a5)))));
        return rhoj - rhoi - rhoH;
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
