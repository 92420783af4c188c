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


//- What the pair loop reads of particle i
struct pairParticle
{
    point r;
    vector u;
    scalar rho, p, pOverRho2, c, invBp;
    tensor Linv;
    symmTensor tauOverRho2;
};


//- Partial sums of particle i, one per lane
template<label L>
struct laneSums
{
    scalar ax[L] = {}, ay[L] = {}, az[L] = {};
    scalar sx[L] = {}, sy[L] = {}, sz[L] = {};
    scalar drho[L] = {}, diag[L] = {}, maxMu[L] = {};
};


//- The pairs of particle I with the block j0 .. j0 + L - 1 of P: the
//  neighbours before jEnd within the support; any other lane adds zero
//  (its mass masked). Fluid pairs (FluidPair) add density diffusion, XSPH
//  and the SPS stress; boundary particles are at rest in the momentum
//  equation and move with uRho in continuity.
template
<
    class Kernel,
    class Pressure,
    bool Xsph,
    bool Corrected,
    bool FluidPair,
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
    const scalar supp2,
    const scalar tiny2,
    laneSums<L>& S
)
{
    constexpr bool vectorVisc = hasVectorViscosity<Viscosity>::value;
    constexpr bool diffusion = hasDiffusion<Diffusion>::value;
    constexpr bool sps = hasSpsStress<Viscosity>::value;

    const scalar* __restrict__ x = P.x.cdata();
    const scalar* __restrict__ y = P.y.cdata();
    const scalar* __restrict__ z = P.z.cdata();
    const scalar* __restrict__ ux = P.ux.cdata();
    const scalar* __restrict__ uy = P.uy.cdata();
    const scalar* __restrict__ uz = P.uz.cdata();
    const scalar* __restrict__ vx = P.uRhoX();
    const scalar* __restrict__ vy = P.uRhoY();
    const scalar* __restrict__ vz = P.uRhoZ();
    const scalar* __restrict__ rhoP = P.rho.cdata();
    const scalar* __restrict__ pP = P.p.cdata();
    const scalar* __restrict__ prP = P.pOverRho2.cdata();
    const scalar* __restrict__ cP = P.c.cdata();
    const scalar* __restrict__ mP = P.m.cdata();
    const scalar* __restrict__ tXX = sps ? P.tau[0].cdata() : nullptr;
    const scalar* __restrict__ tXY = sps ? P.tau[1].cdata() : nullptr;
    const scalar* __restrict__ tXZ = sps ? P.tau[2].cdata() : nullptr;
    const scalar* __restrict__ tYY = sps ? P.tau[3].cdata() : nullptr;
    const scalar* __restrict__ tYZ = sps ? P.tau[4].cdata() : nullptr;
    const scalar* __restrict__ tZZ = sps ? P.tau[5].cdata() : nullptr;

    const scalar xi = I.r.x(), yi = I.r.y(), zi = I.r.z();
    const scalar uix = I.u.x(), uiy = I.u.y(), uiz = I.u.z();
    const scalar rhoi = I.rho, pi = I.p, pri = I.pOverRho2, ci = I.c;
    const scalar invBpi = I.invBp;
    const tensor& Li = I.Linv;
    const scalar Lxx = Li.xx(), Lxy = Li.xy(), Lxz = Li.xz();
    const scalar Lyx = Li.yx(), Lyy = Li.yy(), Lyz = Li.yz();
    const scalar Lzx = Li.zx(), Lzy = Li.zy(), Lzz = Li.zz();
    const symmTensor& Ti = I.tauOverRho2;
    const scalar Tixx = Ti.xx(), Tixy = Ti.xy(), Tixz = Ti.xz();
    const scalar Tiyy = Ti.yy(), Tiyz = Ti.yz(), Tizz = Ti.zz();

    scalar* __restrict__ ax = S.ax;
    scalar* __restrict__ ay = S.ay;
    scalar* __restrict__ az = S.az;
    scalar* __restrict__ sx = S.sx;
    scalar* __restrict__ sy = S.sy;
    scalar* __restrict__ sz = S.sz;
    scalar* __restrict__ drho = S.drho;
    scalar* __restrict__ diag = S.diag;
    scalar* __restrict__ maxMu = S.maxMu;

    // Components as plain scalars: the compiler vectorises this loop only
    // without OpenFOAM's vector objects in it
    #pragma omp simd
    for (label l = 0; l < L; ++l)
    {
        const label j = j0 + l;
        const scalar dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
        const scalar r2 = dx*dx + dy*dy + dz*dz;
        const bool in = (j < jEnd) & (r2 < supp2) & (r2 > tiny2);
        const scalar mj = in ? mP[j] : 0;
        const scalar rhoj = rhoP[j];
        const scalar r = std::sqrt(r2);
        const scalar fac = K.gradFactor(r);

        // v_ij; for a boundary particle v_j = 0, and uRho in continuity
        const scalar uijx = FluidPair ? uix - ux[j] : uix;
        const scalar uijy = FluidPair ? uiy - uy[j] : uiy;
        const scalar uijz = FluidPair ? uiz - uz[j] : uiz;
        const scalar wx = FluidPair ? uijx : uix - vx[j];
        const scalar wy = FluidPair ? uijy : uiy - vy[j];
        const scalar wz = FluidPair ? uijz : uiz - vz[j];
        const scalar vr = uijx*dx + uijy*dy + uijz*dz;

        scalar mu = 0;
        const scalar term =
            Pressure::term(pi, pP[j], pri, prP[j], rhoi, rhoj)
          + visc.scalarTerm(vr, r2, ci, cP[j], rhoi, rhoj, mu);
        maxMu[l] = (in & (mu > maxMu[l])) ? mu : maxMu[l];

        // grad_i W_ij: fac d, or L_i . (fac d) corrected
        scalar gx = fac*dx, gy = fac*dy, gz = fac*dz;
        if constexpr (Corrected)
        {
            const scalar cx = Lxx*gx + Lxy*gy + Lxz*gz;
            const scalar cy = Lyx*gx + Lyy*gy + Lyz*gz;
            const scalar cz = Lzx*gx + Lzy*gy + Lzz*gz;
            gx = cx;
            gy = cy;
            gz = cz;
        }
        const scalar dDotGradW = dx*gx + dy*gy + dz*gz;

        scalar dr = mj*(wx*gx + wy*gy + wz*gz);
        const scalar mt = mj*term;
        scalar accx = -mt*gx, accy = -mt*gy, accz = -mt*gz;
        if constexpr (FluidPair && diffusion)
        {
            const scalar w = diff.weight(dDotGradW, r2, mj, rhoj);
            dr += w*diff.difference(rhoi, rhoj, dx, dy, dz, invBpi);
            diag[l] += w;
        }
        if constexpr (vectorVisc)
        {
            const scalar f =
                visc.velocityFactor(dDotGradW, r2, rhoi, rhoj, mj);
            accx += f*uijx;
            accy += f*uijy;
            accz += f*uijz;
        }
        if constexpr (FluidPair && sps)
        {
            // m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad W
            const scalar txx = Tixx + tXX[j], txy = Tixy + tXY[j];
            const scalar txz = Tixz + tXZ[j], tyy = Tiyy + tYY[j];
            const scalar tyz = Tiyz + tYZ[j], tzz = Tizz + tZZ[j];
            accx += mj*(txx*gx + txy*gy + txz*gz);
            accy += mj*(txy*gx + tyy*gy + tyz*gz);
            accz += mj*(txz*gx + tyz*gy + tzz*gz);
        }
        ax[l] += accx;
        ay[l] += accy;
        az[l] += accz;
        drho[l] += dr;

        if constexpr (FluidPair && Xsph)
        {
            const scalar wk = 2*mj/(rhoi + rhoj)*K.value(r);
            sx[l] -= wk*uijx;
            sy[l] -= wk*uijy;
            sz[l] -= wk*uijz;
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
    bool Corrected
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
    constexpr bool vectorVisc = hasVectorViscosity<Viscosity>::value;
    constexpr bool diffusion = hasDiffusion<Diffusion>::value;
    constexpr bool sps = hasSpsStress<Viscosity>::value;

    const scalar h = s.h;
    const scalar supp2 = sqr(2*h);
    const scalar tiny2 = 1e-18*h*h;
    const scalar eps = s.models.xsphEpsilon;
    const vector g = s.g;

    const sphParticles& F = s.fluid;
    const label nF = F.size();
    const sphPairArrays& PF = rates.fluidArrays;
    const sphPairArrays& PB = rates.boundaryArrays;

    const scalar* __restrict__ invBp = diffusion ? s.invBp.cdata() : nullptr;
    const tensor* __restrict__ Linv = Corrected ? s.Linv.cdata() : nullptr;
    const symmTensor* __restrict__ tau = nullptr;
    if constexpr (sps)
    {
        tau = visc.tauOverRho2;
    }

    if (diffusion)
    {
        rates.diffusionDiagonal.setSize(nF);
    }
    else
    {
        rates.diffusionDiagonal.clear();
    }

    constexpr label L = sphPairArrays::lanes;
    scalar dtForce = GREAT;
    scalar dtViscous = GREAT;

    #pragma omp parallel for schedule(static) \
        reduction(min:dtForce) reduction(min:dtViscous)
    for (label i = 0; i < nF; ++i)
    {
        const point ri = F.r[i];
        const vector ui = F.u[i];
        const scalar rhoi = F.rho[i];
        const scalar pi = F.p[i];
        const scalar pri = F.pOverRho2[i];
        const scalar ci = F.c[i];
        const scalar invBpi = diffusion ? invBp[i] : 0;
        const tensor Li = Corrected ? Linv[i] : tensor::I;
        const symmTensor taui = sps ? tau[i] : symmTensor::zero;

        const pairParticle I{ri, ui, rhoi, pi, pri, ci, invBpi, Li, taui};
        laneSums<L> S;

        const label celli = F.cell[i];
        forBlocksAround<L>
        (
            s.fluidCells, celli,
            [&](const label j0, const label jEnd)
            {
                addBlock<Kernel, Pressure, Xsph, Corrected, true>
                (
                    K, visc, diff, I, PF, j0, jEnd, supp2, tiny2, S
                );
            }
        );
        forBlocksAround<L>
        (
            s.boundaryCells, celli,
            [&](const label j0, const label jEnd)
            {
                addBlock<Kernel, Pressure, Xsph, Corrected, false>
                (
                    K, visc, diff, I, PB, j0, jEnd, supp2, tiny2, S
                );
            }
        );

        vector acc(Zero);
        vector xsph(Zero);
        scalar drhoi = 0;
        scalar diagi = 0;
        scalar maxMui = 0;
        for (label l = 0; l < L; ++l)
        {
            acc += vector(S.ax[l], S.ay[l], S.az[l]);
            xsph += vector(S.sx[l], S.sy[l], S.sz[l]);
            drhoi += S.drho[l];
            diagi += S.diag[l];
            maxMui = max(maxMui, S.maxMu[l]);
        }

        const vector a = acc + g;
        rates.dudt[i] = a;
        rates.drdt[i] = Xsph ? ui + eps*xsph : ui;
        rates.drhodtFluid[i] = drhoi;
        if (diffusion)
        {
            rates.diffusionDiagonal[i] = diagi;
        }

        const scalar magA = mag(a);
        if (magA > 0)
        {
            dtForce = min(dtForce, std::sqrt(h/magA));
        }
        dtViscous = min(dtViscous, h/(ci + maxMui));
    }

    rates.dtForce = dtForce;
    rates.dtViscous = dtViscous;
}

} // End namespace sphInteraction
} // End namespace Foam

#endif
