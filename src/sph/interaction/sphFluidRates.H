/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    The fluid particles' rates in one pass over their neighbours: the one
    templated pair loop of the method (docs/method.md, sections 3-8).
    Instantiated for a kernel and one policy per model (pressure term,
    viscosity (with or without the SPS stress), density diffusion, XSPH
    on/off, kernel gradient correction
    on/off): a switched-off term is a policy whose inline member returns
    nothing, so the compiler removes it, and no option is tested per pair.
    The boundary neighbours' block comes in two forms, for walls at rest
    and for moving walls (their velocity in the momentum equation), chosen
    once per particle.

    Gather form: each particle sums over its own neighbours and writes only
    its own rates, so the loop needs no atomics and gives the same bits for
    any number of OpenMP threads. The neighbours come in blocks of
    sphPairArrays::lanes consecutive particles, one SIMD lane each (the
    support and the block's end are a mask, not a branch); each lane keeps
    its own partial sums, added in lane order per particle.

\*---------------------------------------------------------------------------*/

#ifndef sphFluidRates_H
#define sphFluidRates_H

#include "sphSystem.H"
#include "sphPairWalk.H"
#include "sphPairArrays.H"
#include <type_traits>

namespace Foam
{
namespace sphInteraction
{

template<class Viscosity>
struct hasVectorViscosity
:
    std::is_base_of<sphPair::laminarViscosity, Viscosity>
{};

template<class Viscosity>
struct hasSpsStress : std::false_type {};
template<>
struct hasSpsStress<sphPair::laminarSpsViscosity> : std::true_type {};

template<class Diffusion>
struct hasDiffusion : std::true_type {};
template<>
struct hasDiffusion<sphPair::noDiffusion> : std::false_type {};


//- What the pair loop reads of particle i, in the pair arithmetic's type
struct pairParticle
{
    typedef pairScalar T;
    T x, y, z, ux, uy, uz;
    T rho, rhoMinusRho0, p, pOverRho2, c, invBp;
    T L[9];
    T tau[6];
};


//- Partial sums of particle i, one per lane
template<label L>
struct laneSums
{
    typedef pairScalar T;
    T ax[L] = {}, ay[L] = {}, az[L] = {};
    T sx[L] = {}, sy[L] = {}, sz[L] = {};
    T drho[L] = {}, diag[L] = {}, maxMu[L] = {};
    //- Particle shifting: grad C and div r (sums of V_j grad W_ij)
    T cx[L] = {}, cy[L] = {}, cz[L] = {}, divr[L] = {};
    //- Mass of the boundary particles within the support (shifting off
    //  next to walls)
    T mb[L] = {};
};


//- The pairs of particle I with the block j0 .. j0 + L - 1 of P: the
//  neighbours before jEnd within the support; any other lane adds zero
//  (its mass masked). Fluid pairs (FluidPair) add density diffusion, XSPH
//  and the SPS stress; boundary particles move with their wall's velocity
//  in the momentum equation and with their u in continuity. Components are plain
//  scalars: the compiler vectorises this loop only without OpenFOAM's
//  vector objects in it. Dims 2: a case whose empty direction is z (all
//  particles in one plane, u_z = 0), and the z terms are left out, not
//  multiplied by zero (which the compiler may not drop).
template
<
    class Kernel,
    class Pressure,
    bool Xsph,
    bool Corrected,
    bool FluidPair,
    label Dims,
    bool Shift,
    bool MovingWalls,
    class Viscosity,
    class Diffusion,
    label L
>
inline void addBlock
(
    const Kernel& K,
    const Viscosity& visc,
    const Diffusion& diff,
    const pairParticle& I,
    const sphPairArrays& P,
    const label j0,
    const label jEnd,
    const pairScalar supp2,
    const pairScalar tiny2,
    laneSums<L>& S
)
{
    typedef pairScalar T;
    constexpr bool vectorVisc = hasVectorViscosity<Viscosity>::value;
    constexpr bool diffusion = hasDiffusion<Diffusion>::value;
    constexpr bool sps = hasSpsStress<Viscosity>::value;

    const T* __restrict__ x = P.x.cdata();
    const T* __restrict__ y = P.y.cdata();
    const T* __restrict__ z = P.z.cdata();
    const T* __restrict__ ux = P.ux.cdata();
    const T* __restrict__ uy = P.uy.cdata();
    const T* __restrict__ uz = P.uz.cdata();
    const T* __restrict__ rhoP = P.rho.cdata();
    const T* __restrict__ dRhoP = P.rhoMinusRho0.cdata();
    const T* __restrict__ pP = P.p.cdata();
    const T* __restrict__ prP = P.pOverRho2.cdata();
    const T* __restrict__ cP = P.c.cdata();
    const T* __restrict__ mP = P.m.cdata();
    const T* __restrict__ uwx = MovingWalls ? P.uwx.cdata() : nullptr;
    const T* __restrict__ uwy = MovingWalls ? P.uwy.cdata() : nullptr;
    const T* __restrict__ uwz = MovingWalls ? P.uwz.cdata() : nullptr;
    const T* __restrict__ tXX = sps ? P.tau[0].cdata() : nullptr;
    const T* __restrict__ tXY = sps ? P.tau[1].cdata() : nullptr;
    const T* __restrict__ tXZ = sps ? P.tau[2].cdata() : nullptr;
    const T* __restrict__ tYY = sps ? P.tau[3].cdata() : nullptr;
    const T* __restrict__ tYZ = sps ? P.tau[4].cdata() : nullptr;
    const T* __restrict__ tZZ = sps ? P.tau[5].cdata() : nullptr;

    const T xi = I.x, yi = I.y, zi = I.z;
    const T uix = I.ux, uiy = I.uy, uiz = I.uz;
    const T rhoi = I.rho, dRhoi = I.rhoMinusRho0;
    const T pi = I.p, pri = I.pOverRho2, ci = I.c, invBpi = I.invBp;
    const T Lxx = I.L[0], Lxy = I.L[1], Lxz = I.L[2];
    const T Lyx = I.L[3], Lyy = I.L[4], Lyz = I.L[5];
    const T Lzx = I.L[6], Lzy = I.L[7], Lzz = I.L[8];
    const T Tixx = I.tau[0], Tixy = I.tau[1], Tixz = I.tau[2];
    const T Tiyy = I.tau[3], Tiyz = I.tau[4], Tizz = I.tau[5];

    T* __restrict__ ax = S.ax;
    T* __restrict__ ay = S.ay;
    T* __restrict__ az = S.az;
    T* __restrict__ sx = S.sx;
    T* __restrict__ sy = S.sy;
    T* __restrict__ sz = S.sz;
    T* __restrict__ drho = S.drho;
    T* __restrict__ diag = S.diag;
    T* __restrict__ maxMu = S.maxMu;

    constexpr bool threeD = Dims == 3;

    #pragma omp simd
    for (label l = 0; l < L; ++l)
    {
        const label j = j0 + l;
        const T dx = xi - x[j], dy = yi - y[j];
        const T dz = threeD ? zi - z[j] : T(0);
        const T r2 = threeD ? dx*dx + dy*dy + dz*dz : dx*dx + dy*dy;
        const bool in = (j < jEnd) & (r2 < supp2) & (r2 > tiny2);
        const T mj = in ? mP[j] : T(0);
        const T rhoj = rhoP[j];
        const T r = std::sqrt(r2);
        const T fac = K.gradFactor(r);

        // v_ij (u); a boundary particle moves with its wall in the
        // momentum equation (at rest unless MovingWalls) and with its u in
        // continuity (w)
        const T wx = uix - ux[j], wy = uiy - uy[j];
        const T wz = threeD ? uiz - uz[j] : T(0);
        T uijx = FluidPair ? wx : uix;
        T uijy = FluidPair ? wy : uiy;
        T uijz = FluidPair ? wz : uiz;
        if constexpr (!FluidPair && MovingWalls)
        {
            uijx = uix - uwx[j];
            uijy = uiy - uwy[j];
            uijz = threeD ? uiz - uwz[j] : uiz;
        }
        const T vr =
            threeD ? uijx*dx + uijy*dy + uijz*dz : uijx*dx + uijy*dy;

        T mu = 0;
        const T term =
            Pressure::term(pi, pP[j], pri, prP[j], rhoi, rhoj)
          + visc.scalarTerm(vr, r2, ci, cP[j], rhoi, rhoj, mu);
        maxMu[l] = (in & (mu > maxMu[l])) ? mu : maxMu[l];

        // grad_i W_ij: fac d, or L_i . (fac d) corrected
        T gx = fac*dx, gy = fac*dy, gz = threeD ? fac*dz : T(0);
        if constexpr (Shift)
        {
            // Concentration gradient and divergence of r, uncorrected,
            // over fluid and boundary neighbours (docs/method.md 8a)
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
        // r_ij . grad W of the Laplacian-form terms (density diffusion,
        // laminar viscosity) from the uncorrected gradient: L_i^-1 (positive
        // definite) keeps its sign but, next to the free surface where L_i
        // is nearly singular, multiplies it by up to 1/lambda_min(L_i),
        // beyond what an explicit step of a diffusive term allows
        // (docs/method.md 5a)
        const T dDotGradW = threeD ? dx*gx + dy*gy + dz*gz : dx*gx + dy*gy;
        if constexpr (Corrected && !threeD)
        {
            const T cx = Lxx*gx + Lxy*gy;
            const T cy = Lyx*gx + Lyy*gy;
            gx = cx;
            gy = cy;
        }
        else if constexpr (Corrected)
        {
            const T cx = Lxx*gx + Lxy*gy + Lxz*gz;
            const T cy = Lyx*gx + Lyy*gy + Lyz*gz;
            const T cz = Lzx*gx + Lzy*gy + Lzz*gz;
            gx = cx;
            gy = cy;
            gz = cz;
        }

        T dr = threeD ? mj*(wx*gx + wy*gy + wz*gz) : mj*(wx*gx + wy*gy);
        const T mt = mj*term;
        T accx = -mt*gx, accy = -mt*gy, accz = threeD ? -mt*gz : T(0);
        if constexpr (FluidPair && diffusion)
        {
            // d masked too: the padding's distance would overflow the
            // hydrostatic series (0*inf)
            const T w = diff.weight(dDotGradW, r2, mj, rhoj);
            const T mx = in ? dx : T(0), my = in ? dy : T(0);
            const T mz = in ? dz : T(0);
            dr += w*diff.difference(rhoi, dRhoi, dRhoP[j], mx, my, mz, invBpi);
            diag[l] += w;
        }
        if constexpr (vectorVisc)
        {
            const T f = visc.velocityFactor(dDotGradW, r2, rhoi, rhoj, mj);
            accx += f*uijx;
            accy += f*uijy;
            accz += f*uijz;
        }
        if constexpr (FluidPair && sps)
        {
            // m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad W
            const T txx = Tixx + tXX[j], txy = Tixy + tXY[j];
            const T txz = Tixz + tXZ[j], tyy = Tiyy + tYY[j];
            const T tyz = Tiyz + tYZ[j], tzz = Tizz + tZZ[j];
            accx += mj*(txx*gx + txy*gy + txz*gz);
            accy += mj*(txy*gx + tyy*gy + tyz*gz);
            accz += mj*(txz*gx + tyz*gy + tzz*gz);
        }
        ax[l] += accx;
        ay[l] += accy;
        if constexpr (threeD)
        {
            az[l] += accz;
        }
        drho[l] += dr;

        if constexpr (FluidPair && Xsph)
        {
            const T wk = T(2)*mj/(rhoi + rhoj)*K.value(r);
            sx[l] -= wk*uijx;
            sy[l] -= wk*uijy;
            if constexpr (threeD)
            {
                sz[l] -= wk*uijz;
            }
        }
    }
}


template
<
    class Kernel,
    class Pressure,
    class Viscosity,
    class Diffusion,
    bool Xsph,
    bool Corrected,
    label Dims,
    bool Shift
>
void fluidRates
(
    const sphSystem& s,
    const Kernel& K,
    const Viscosity& visc,
    const Diffusion& diff,
    sphRates& rates
)
{
    constexpr bool diffusion = hasDiffusion<Diffusion>::value;
    constexpr bool sps = hasSpsStress<Viscosity>::value;

    const scalar h = s.h;
    const pairScalar supp2T = sqr(2*h);
    const pairScalar tiny2T = 1e-18*h*h;
    // The ranges of neighbours reach a little past the support, so that
    // no pair the single-precision test finds inside it is left out
    const scalar reach = 2*h*(1 + 1e-4);
    const scalar eps = s.models.xsphEpsilon;
    const scalar shiftFactor = s.models.shifting.coefficient*h;
    const scalar surfaceDivR = s.models.shifting.surfaceRatio*s.nDims;
    const bool shiftNearWalls = s.models.shifting.nearWalls;
    const vector g = s.g;

    const sphParticles& F = s.fluid;
    const label nF = F.size();
    const sphPairArrays& PF = rates.fluidArrays;
    const sphPairArrays& PB = rates.boundaryArrays;
    Viscosity wallVisc(visc);
    wallVisc.scale(s.models.viscosity.wallFactor);
    const bool movingWalls = PB.uwx.size() > 0;

    const scalar* __restrict__ invBp = diffusion ? s.invBp.cdata() : nullptr;
    const tensor* __restrict__ Linv = Corrected ? s.Linv.cdata() : nullptr;

    if (diffusion)
    {
        rates.diffusionDiagonal.setSize(nF);
    }
    else
    {
        rates.diffusionDiagonal.clear();
    }

    constexpr label L = sphPairArrays::lanes;
    // The time step limits from the largest |a|^2 and c + mu (the same
    // bits as the smallest sqrt(h/|a|) and h/(c + mu): square roots and
    // quotients are rounded monotonically), without two roots and two
    // divisions per particle
    scalar maxMagSqrA = 0;
    scalar maxSignal = 0;

    // Dynamic chunks: the cost per particle varies (walls, free surface)
    // and so may the cores' speed; each particle's sums are its own, so
    // the schedule does not change a bit
    #pragma omp parallel for schedule(dynamic, 128) \
        reduction(max:maxMagSqrA) reduction(max:maxSignal)
    for (label i = 0; i < nF; ++i)
    {
        if (F.halo[i])
        {
            // A halo's rates would be thrown away (and its neighbours are
            // not all here): its state comes from its owner before use
            rates.dudt[i] = g;
            rates.drdt[i] = F.u[i];
            rates.drhodtFluid[i] = 0;
            if (diffusion)
            {
                rates.diffusionDiagonal[i] = 0;
            }
            continue;
        }
        typedef pairScalar T;
        pairParticle I;
        I.x = PF.x[i];
        I.y = PF.y[i];
        I.z = PF.z[i];
        I.ux = PF.ux[i];
        I.uy = PF.uy[i];
        I.uz = PF.uz[i];
        I.rho = PF.rho[i];
        I.rhoMinusRho0 = PF.rhoMinusRho0[i];
        I.p = PF.p[i];
        I.pOverRho2 = PF.pOverRho2[i];
        I.c = PF.c[i];
        I.invBp = diffusion ? T(invBp[i]) : T(0);
        const tensor Li = Corrected ? Linv[i] : tensor::I;
        for (direction k = 0; k < 9; ++k)
        {
            I.L[k] = Li[k];
        }
        for (direction k = 0; k < 6; ++k)
        {
            I.tau[k] = sps ? PF.tau[k][i] : T(0);
        }
        laneSums<L> S;

        // 3D: the rows cut to the support's extent (sphSystem::
        // pairCellsPerSupport); 2D: whole rows, which measured faster there
        const label celli = F.cell[i];
        const auto forBlocks = [&](const cellLinkedList& cells, auto&& visit)
        {
            if constexpr (Dims == 3)
            {
                forBlocksAround<L>(cells, celli, F.r[i], reach, visit);
            }
            else
            {
                forBlocksAround<L>(cells, celli, visit);
            }
        };
        forBlocks
        (
            s.fluidCells,
            [&](const label j0, const label jEnd)
            {
                addBlock
                <
                    Kernel, Pressure, Xsph, Corrected, true, Dims, Shift,
                    false
                >
                (
                    K, visc, diff, I, PF, j0, jEnd, supp2T, tiny2T, S
                );
            }
        );
        // Moving walls: a boundary pass of its own with their velocity, so
        // that still walls keep the loop (and its speed) they had
        const auto addWalls = [&](auto moving)
        {
            forBlocks
            (
                s.boundaryCells,
                [&](const label j0, const label jEnd)
                {
                    addBlock
                    <
                        Kernel, Pressure, Xsph, Corrected, false, Dims, Shift,
                        decltype(moving)::value
                    >
                    (
                        K, wallVisc, diff, I, PB, j0, jEnd, supp2T, tiny2T,
                        S
                    );
                }
            );
        };
        if (movingWalls)
        {
            addWalls(std::true_type());
        }
        else
        {
            addWalls(std::false_type());
        }

        vector acc(Zero);
        vector xsph(Zero);
        scalar drhoi = 0;
        scalar diagi = 0;
        scalar maxMui = 0;
        for (label l = 0; l < L; ++l)
        {
            acc += vector(S.ax[l], S.ay[l], S.az[l]);
            xsph += vector(S.sx[l], S.sy[l], S.sz[l]);
            drhoi += scalar(S.drho[l]);
            diagi += scalar(S.diag[l]);
            maxMui = max(maxMui, scalar(S.maxMu[l]));
        }

        const vector ui = F.u[i];
        const scalar ci = F.c[i];
        const vector a = acc + g;
        rates.dudt[i] = a;
        rates.drdt[i] = Xsph ? ui + eps*xsph : ui;
        if constexpr (Shift)
        {
            // Away from higher concentration, A h |u_i| grad C per unit
            // time (Lind et al. 2012 with Skillen et al. 2013's D); none at
            // the free surface, where div r falls below its interior value
            // (the support is cut there and grad C points into the water);
            // with shiftingNearWalls off none next to a wall either
            vector gradC(Zero);
            scalar divr = 0;
            scalar mb = 0;
            for (label l = 0; l < L; ++l)
            {
                gradC += vector(S.cx[l], S.cy[l], S.cz[l]);
                divr += scalar(S.divr[l]);
                mb += scalar(S.mb[l]);
            }
            if (divr >= surfaceDivR && (shiftNearWalls || mb == 0))
            {
                rates.drdt[i] -= (shiftFactor*mag(ui))*gradC;
            }
        }
        rates.drhodtFluid[i] = drhoi;
        if (diffusion)
        {
            rates.diffusionDiagonal[i] = diagi;
        }

        maxMagSqrA = max(maxMagSqrA, magSqr(a));
        maxSignal = max(maxSignal, ci + maxMui);
    }

    rates.dtForce =
        maxMagSqrA > 0 ? std::sqrt(h/std::sqrt(maxMagSqrA)) : GREAT;
    rates.dtViscous = maxSignal > 0 ? h/maxSignal : GREAT;
}

} // End namespace sphInteraction
} // End namespace Foam

#endif
