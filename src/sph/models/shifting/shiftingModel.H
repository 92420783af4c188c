/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::shiftingModel

Description
    Particle shifting (docs/method.md, section 8a): entries
    `shiftingCoefficient A;` (default 2, DualSPHysics' ShiftCoef -2; 0
    switches it off, as in the source paper's scheme) and `shiftingSurfaceRatio f;` (a particle
    whose div r is below f times the number of dimensions is at the free
    surface and is not shifted), `shiftingNearWalls on | off;` (off: a
    fluid particle with a boundary particle within its support is not
    shifted, as DualSPHysics' ShiftMode 1; default on); and the pair loop's
    shifting terms (sphPair::noShifting, sphPair::particleShifting).

SourceFiles
    shiftingModel.C

\*---------------------------------------------------------------------------*/

#ifndef shiftingModel_H
#define shiftingModel_H

#include "sphSettings.H"
#include "sphPairPolicy.H"

namespace Foam
{

namespace sphPair
{

//- Shifting off: no sums, the position rate left as it is
struct noShifting
{
    static constexpr bool active = false;

    template<class T, label L>
    struct sums {};

    template<bool FluidPair, bool threeD, class T, label L>
    inline void add
    (
        sums<T, L>&, const label, const T, const T, const T, const T,
        const T, const T, const T
    ) const
    {}

    template<class T, label L>
    inline void correct(const sums<T, L>&, const vector&, vector&) const
    {}
};


//- Away from higher concentration, A h |u_i| grad C per unit time (Lind
//  et al. 2012 with Skillen et al. 2013's D), from the uncorrected kernel
//  gradient over fluid and boundary neighbours; none where div r is below
//  its interior value (the free surface: the support is cut there and
//  grad C points into the water) and, with nearWalls off, none next to a
//  wall
struct particleShifting
{
    static constexpr bool active = true;

    //- A h
    scalar factor;
    //- shiftingSurfaceRatio times the number of dimensions
    scalar surfaceDivR;
    bool nearWalls;

    //- grad C and div r (sums of V_j grad W_ij), and the mass of the
    //  boundary neighbours within the support
    template<class T, label L>
    struct sums
    {
        T cx[L] = {}, cy[L] = {}, cz[L] = {}, divr[L] = {}, mb[L] = {};
    };

    //- Lane l's pair: (gx, gy, gz) = fac r_ij, the gradient before any
    //  correction
    template<bool FluidPair, bool threeD, class T, label L>
    inline void add
    (
        sums<T, L>& S, const label l, const T mj, const T rhoj,
        const T gx, const T gy, const T gz, const T fac, const T r2
    ) const
    {
        const T vj = mj/rhoj;
        S.cx[l] += vj*gx;
        S.cy[l] += vj*gy;
        if constexpr (threeD)
        {
            S.cz[l] += vj*gz;
        }
        S.divr[l] -= vj*fac*r2;
        if constexpr (!FluidPair)
        {
            S.mb[l] += mj;
        }
    }

    //- The shift added to the position rate drdt of a particle moving
    //  with ui
    template<class T, label L>
    inline void correct
    (
        const sums<T, L>& S, const vector& ui, vector& drdt
    ) const
    {
        const bool interior = laneSum(S.divr) >= surfaceDivR;
        if (interior && (nearWalls || laneSum(S.mb) == 0))
        {
            drdt -= (factor*mag(ui))*laneSum(S.cx, S.cy, S.cz);
        }
    }
};

} // End namespace sphPair


class shiftingModel
{
public:

    scalar coefficient;
    scalar surfaceRatio;
    bool nearWalls;

    explicit shiftingModel(const sphSettings& settings);

    bool active() const { return coefficient > 0; }

    //- The pair loop's term, for smoothing length h in nDims dimensions
    sphPair::particleShifting pairTerm(const scalar h, const label nDims)
    const
    {
        return {coefficient*h, surfaceRatio*nDims, nearWalls};
    }
};


} // End namespace Foam

#endif
