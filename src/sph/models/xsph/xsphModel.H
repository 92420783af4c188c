/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::xsphModel

Description
    XSPH (docs/method.md, section 8): entry `xsphEpsilon eps;` (default
    0.5, 0 switches it off): the particles move with
        dr_i/dt = u_i + eps sum_j 2 m_j/(rho_i + rho_j) W_ij (u_j - u_i)
    over their fluid neighbours; and the pair loop's XSPH term
    (sphPair::xsphVelocity), always summed: with eps 0 the particles move
    with their velocity to the bit (u_i + 0 x sum is u_i), so that the
    switch is not an instantiation of the pair loop.

\*---------------------------------------------------------------------------*/

#ifndef xsphModel_H
#define xsphModel_H

#include "sphSettings.H"
#include "sphPairPolicy.H"

namespace Foam
{
namespace sphPair
{

//- XSPH over the fluid pairs (epsilon 0: off)
struct xsphVelocity
{
    scalar epsilon;

    //- sum_j 2 m_j/(rho_i + rho_j) W_ij v_ji by component
    template<class T, label L>
    struct sums
    {
        T sx[L] = {}, sy[L] = {}, sz[L] = {};
    };

    //- Lane l's pair at distance r, v_ij = (uijx, uijy, uijz)
    template<bool FluidPair, bool threeD, class Kernel, class T, label L>
    inline void add
    (
        sums<T, L>& S, const label l, const Kernel& K, const T r,
        const T mj, const T rhoi, const T rhoj,
        const T uijx, const T uijy, const T uijz
    ) const
    {
        if constexpr (FluidPair)
        {
            const T wk = T(2)*mj/(rhoi + rhoj)*K.value(r);
            S.sx[l] -= wk*uijx;
            S.sy[l] -= wk*uijy;
            if constexpr (threeD)
            {
                S.sz[l] -= wk*uijz;
            }
        }
    }

    //- The velocity a particle moving with ui is advected with
    template<class T, label L>
    inline vector velocity(const sums<T, L>& S, const vector& ui) const
    {
        return ui + epsilon*laneSum(S.sx, S.sy, S.sz);
    }
};

} // End namespace sphPair


class xsphModel
{
public:

    //- 0: off
    scalar epsilon;

    explicit xsphModel(const sphSettings& settings)
    :
        epsilon(settings.getScalar("xsphEpsilon", 0.5, 0, 1))
    {}

    //- The pair loop's term
    sphPair::xsphVelocity pairTerm() const
    {
        return {epsilon};
    }
};

} // End namespace Foam

#endif
