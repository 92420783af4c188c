/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphInteraction.H"
#include "sphPairLoop.H"
#include "sphFluidNeighbours.H"
#include "sphKernelTypes.H"
#include "ListOps.H"


void Foam::sphInteraction::computeRates(const sphSystem& s, sphRates& rates)
{
    const point& origin = s.fluidCells.origin();
    rates.fluidArrays.set(s.fluid, s.eos.rho0(), origin);
    rates.boundaryArrays.set(s.boundary, s.eos.rho0(), origin);
    rates.boundaryArrays.setWallVelocity(s.boundary);
    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            using Kernel = std::decay_t<decltype(K)>;
            // A 2D case with any other empty direction takes the 3D loop
            if (s.nDims == 2 && s.emptyDir == 2)
            {
                fluidRatesFor<Kernel, 2>(s, K, rates);
            }
            else
            {
                fluidRatesFor<Kernel, 3>(s, K, rates);
            }
        }
    );
    s.models.boundary->densityRates(s, rates);
}


Foam::string Foam::sphInteraction::pairLoopBuild()
{
    #if defined(__AVX512F__)
    const char* isa = "AVX-512";
    #elif defined(__AVX2__)
    const char* isa = "AVX2";
    #elif defined(__AVX__)
    const char* isa = "AVX";
    #elif defined(__SSE2__)
    const char* isa = "SSE2";
    #else
    const char* isa = "no vector extension named";
    #endif
    return
        string(sizeof(pairScalar) == sizeof(float) ? "single" : "double")
      + " precision, " + Foam::name(sphPairArrays::lanes) + " lanes, "
      + isa;
}


void Foam::sphInteraction::kernelSums
(
    const sphSystem& s,
    scalarField& sumW,
    vectorField& sumGradW,
    tensorField& sumMoment,
    scalarField& nNeighbours
)
{
    const sphParticles& F = s.fluid;
    const label nF = F.size();

    sumW.setSize(nF);
    sumGradW.setSize(nF);
    sumMoment.setSize(nF);
    nNeighbours.setSize(nF);

    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            const scalar supp2 = sqr(2*s.h);

            #pragma omp parallel for schedule(static)
            for (label i = 0; i < nF; ++i)
            {
                scalar w = 0;
                vector gw(Zero);
                tensor mom(Zero);
                scalar nn = 0;

                forFluidNeighbours
                (
                    s, i, supp2,
                    [&]
                    (
                        const sphParticles& P, const label j, const vector& d,
                        const scalar r2
                    )
                    {
                        const scalar Vj = P.m[j]/P.rho[j];
                        const scalar r = std::sqrt(r2);
                        w += Vj*K.value(r);
                        const vector grad = K.gradFactor(r)*d;
                        gw += Vj*grad;
                        mom += Vj*((-d)*grad);
                        if (r2 > 0) nn += 1;
                    }
                );

                sumW[i] = w;
                sumGradW[i] = gw;
                sumMoment[i] = mom;
                nNeighbours[i] = nn;
            }
        }
    );
}
