/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    The fluid particles' rates in one pass over their neighbours: the one
    templated pair loop of the method (docs/method.md, sections 3-8).
    Instantiated for an option set, pairTerms (sphPairTerms.H): one policy
    per term, each owning its per-particle state, its partial sums and its
    last step; a switched-off term is a policy whose members do nothing, so
    the compiler removes it, and no option is tested per pair. The loop
    fixes only the order of the terms: shifting takes the gradient before
    the correction, the diffusion and the laminar viscosity r_ij . grad W
    before it too, everything else the corrected gradient. The boundary
    neighbours' block comes in two forms, for walls at rest and for moving
    walls (their velocity in the momentum equation), chosen once per
    particle.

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
#include "sphPairTerms.H"
#include <type_traits>

namespace Foam
{
namespace sphInteraction
{

//- The pairs of particle I with the block j0 .. j0 + L - 1 of P: the
//  neighbours before jEnd within the support; any other lane adds zero
//  (its mass masked). Fluid pairs (FluidPair) add density diffusion, XSPH
//  and the SPS stress; boundary particles move with their wall's velocity
//  in the momentum equation and with their u in continuity. Components are
//  plain scalars: the compiler vectorises this loop only without
//  OpenFOAM's vector objects in it. Dims 2: a case whose empty direction
//  is z (all particles in one plane, u_z = 0), and the z terms are left
//  out, not multiplied by zero (which the compiler may not drop).
template<class Terms, bool FluidPair, label Dims, bool MovingWalls, label L>
inline void addBlock
(
    const Terms& terms,
    const typename Terms::particle& I,
    const sphPairArrays& P,
    const label j0,
    const label jEnd,
    const pairScalar supp2,
    const pairScalar tiny2,
    typename Terms::template sums<L>& S
)
{
    typedef pairScalar T;
    constexpr bool threeD = Dims == 3;
    const auto& K = terms.K;
    const auto& visc = terms.visc;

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

    const T xi = I.x, yi = I.y, zi = I.z;
    const T uix = I.ux, uiy = I.uy, uiz = I.uz;
    const T rhoi = I.rho, dRhoi = I.rhoMinusRho0;
    const T pi = I.p, pri = I.pOverRho2, ci = I.c;

    T* __restrict__ ax = S.ax;
    T* __restrict__ ay = S.ay;
    T* __restrict__ az = S.az;
    T* __restrict__ drho = S.drho;
    T* __restrict__ maxMu = S.maxMu;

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
            terms.pressure.term(pi, pP[j], pri, prP[j], rhoi, rhoj)
          + visc.scalarTerm(vr, r2, ci, cP[j], rhoi, rhoj, mu);
        maxMu[l] = (in & (mu > maxMu[l])) ? mu : maxMu[l];

        // grad_i W_ij: fac d, then as the gradient term corrects it
        T gx = fac*dx, gy = fac*dy, gz = threeD ? fac*dz : T(0);
        terms.shift.template add<FluidPair, threeD>
        (
            S.shift, l, mj, rhoj, gx, gy, gz, fac, r2
        );
        // r_ij . grad W of the Laplacian-form terms (density diffusion,
        // laminar viscosity) from the uncorrected gradient: L_i^-1 (positive
        // definite) keeps its sign but, next to the free surface where L_i
        // is nearly singular, multiplies it by up to 1/lambda_min(L_i),
        // beyond what an explicit step of a diffusive term allows
        // (docs/method.md 5a)
        const T dDotGradW = threeD ? dx*gx + dy*gy + dz*gz : dx*gx + dy*gy;
        terms.grad.template apply<threeD>(I.grad, gx, gy, gz);

        T dr = threeD ? mj*(wx*gx + wy*gy + wz*gz) : mj*(wx*gx + wy*gy);
        const T mt = mj*term;
        T accx = -mt*gx, accy = -mt*gy, accz = threeD ? -mt*gz : T(0);
        terms.diff.template add<FluidPair>
        (
            S.diff, l, I.diff, in, dDotGradW, r2, mj, rhoj, rhoi, dRhoi,
            dRhoP[j], dx, dy, dz, dr
        );
        if constexpr (Terms::viscosityType::velocityTerm)
        {
            const T f = visc.velocityFactor(dDotGradW, r2, rhoi, rhoj, mj);
            accx += f*uijx;
            accy += f*uijy;
            accz += f*uijz;
        }
        terms.stress.template add<FluidPair>
        (
            I.stress, j, mj, gx, gy, gz, accx, accy, accz
        );
        ax[l] += accx;
        ay[l] += accy;
        if constexpr (threeD)
        {
            az[l] += accz;
        }
        drho[l] += dr;

        terms.xsph.template add<FluidPair, threeD>
        (
            S.xsph, l, K, r, mj, rhoi, rhoj, uijx, uijy, uijz
        );
    }
}


//- The rates of every fluid particle with the option set Terms
template<class Terms, label Dims>
void fluidRates(const sphSystem& s, const Terms& terms, sphRates& rates)
{
    constexpr bool diffusion = Terms::diffusionType::active;

    const scalar h = s.h;
    const pairScalar supp2T = sqr(2*h);
    const pairScalar tiny2T = 1e-18*h*h;
    // The ranges of neighbours reach a little past the support, so that
    // no pair the single-precision test finds inside it is left out
    const scalar reach = 2*h*(1 + 1e-4);
    const vector g = s.g;

    const sphParticles& F = s.fluid;
    const label nF = F.size();
    const sphPairArrays& PF = rates.fluidArrays;
    const sphPairArrays& PB = rates.boundaryArrays;
    Terms wallTerms(terms);
    wallTerms.visc.scale(s.models.viscosity.wallFactor);
    const bool movingWalls = PB.uwx.size() > 0;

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
        const typename Terms::particle I = terms.load(PF, i);
        typename Terms::template sums<L> S;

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
                addBlock<Terms, true, Dims, false, L>
                (
                    terms, I, PF, j0, jEnd, supp2T, tiny2T, S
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
                    addBlock<Terms, false, Dims, decltype(moving)::value, L>
                    (
                        wallTerms, I, PB, j0, jEnd, supp2T, tiny2T, S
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

        scalar maxMui = 0;
        for (label l = 0; l < L; ++l)
        {
            maxMui = max(maxMui, scalar(S.maxMu[l]));
        }

        const vector ui = F.u[i];
        const vector a = sphPair::laneSum(S.ax, S.ay, S.az) + g;
        rates.dudt[i] = a;
        vector drdt = terms.xsph.velocity(S.xsph, ui);
        terms.shift.correct(S.shift, ui, drdt);
        rates.drdt[i] = drdt;
        rates.drhodtFluid[i] = sphPair::laneSum(S.drho);
        if (diffusion)
        {
            rates.diffusionDiagonal[i] = terms.diff.diagonal(S.diff);
        }

        maxMagSqrA = max(maxMagSqrA, magSqr(a));
        maxSignal = max(maxSignal, F.c[i] + maxMui);
    }

    rates.dtForce =
        maxMagSqrA > 0 ? std::sqrt(h/std::sqrt(maxMagSqrA)) : GREAT;
    rates.dtViscous = maxSignal > 0 ? h/maxSignal : GREAT;
}

} // End namespace sphInteraction
} // End namespace Foam

#endif
