/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphDensityFilters.H"
#include "sphKernelTypes.H"
#include "sphFluidNeighbours.H"
#include "sphLinearFit.H"

namespace
{

//- Set the filtered densities, shifting the previous level alike
void setDensity(Foam::sphParticles& F, const Foam::scalarField& rhoNew)
{
    forAll(rhoNew, i)
    {
        F.rhoPrev[i] += rhoNew[i] - F.rho[i];
        F.rho[i] = rhoNew[i];
    }
}

}


void Foam::sphDensityFilters::shepard(sphSystem& s)
{
    sphParticles& F = s.fluid;
    const label nF = F.size();
    scalarField rhoNew(nF);

    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            const scalar supp2 = sqr(2*s.h);
            const scalar W0 = K.value(scalar(0));

            #pragma omp parallel for schedule(static)
            for (label i = 0; i < nF; ++i)
            {
                scalar num = F.m[i]*W0;
                scalar den = F.m[i]/F.rho[i]*W0;

                auto add = [&](const scalar r2, const scalar mj, const scalar rhoj)
                {
                    const scalar w = K.value(std::sqrt(r2));
                    num += mj*w;
                    den += mj/rhoj*w;
                };

                forFluidNeighbours
                (
                    s, i, supp2,
                    [&]
                    (
                        const sphParticles& P, const label j, const vector&,
                        const scalar r2
                    )
                    {
                        if (&P != &F || j != i) add(r2, P.m[j], P.rho[j]);
                    }
                );
                // (an inlet's dry buffer particle, of no mass, alone:
                // as it is)
                rhoNew[i] = den > 0 ? num/den : F.rho[i];
            }
        }
    );

    setDensity(F, rhoNew);
}


void Foam::sphDensityFilters::mls(sphSystem& s)
{
    sphParticles& F = s.fluid;
    const label nF = F.size();
    scalarField rhoNew(nF);

    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            const scalar supp2 = sqr(2*s.h);

            #pragma omp parallel for schedule(static)
            for (label i = 0; i < nF; ++i)
            {
                sphLinearFit fit(s.h, s.emptyDir);
                auto add = [&]
                (
                    const vector& d, const scalar r2, const scalar mj,
                    const scalar rhoj
                )
                {
                    fit.add(-d, mj/rhoj*K.value(std::sqrt(r2)), rhoj);
                };
                forFluidNeighbours
                (
                    s, i, supp2,
                    [&]
                    (
                        const sphParticles& P, const label j, const vector& d,
                        const scalar r2
                    )
                    {
                        add(d, r2, P.m[j], P.rho[j]);
                    }
                );
                rhoNew[i] = fit.solve(0, 1e-3, F.rho[i]).value;
            }
        }
    );

    setDensity(F, rhoNew);
}
