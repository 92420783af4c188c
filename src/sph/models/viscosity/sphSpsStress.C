/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSpsStress.H"
#include "sphKernelTypes.H"
#include "sphFluidNeighbours.H"

void Foam::sphSpsStress::update
(
    const sphSystem& s,
    symmTensorField& tauOverRho2
)
{
    const sphParticles& F = s.fluid;
    const label nF = F.size();
    tauOverRho2.setSize(nF);

    const scalar smag = sqr(viscosityModel::spsSmagorinsky*s.params.dx);
    const scalar blin = viscosityModel::spsBlin*sqr(s.params.dx);

    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            const scalar supp2 = sqr(2*s.h);

            #pragma omp parallel for schedule(static)
            for (label i = 0; i < nF; ++i)
            {
                const vector ui = F.u[i];
                tensor gradU(Zero);
                // grad_i W_ij = fac d, d = r_i - r_j
                auto add = [&]
                (
                    const vector& d, const scalar r2, const scalar Vj,
                    const vector& uj
                )
                {
                    const scalar fac = K.gradFactor(std::sqrt(r2));
                    gradU += (Vj*fac)*((uj - ui)*d);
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
                        // The boundary particles at rest
                        add
                        (
                            d, r2, P.m[j]/P.rho[j],
                            &P == &F ? P.u[j] : vector(Zero)
                        );
                    }
                );

                const symmTensor S(symm(gradU));
                const scalar magS = std::sqrt(2*(S && S));
                const scalar nut = smag*magS;
                const symmTensor tauOverRho =
                    (2*nut)*S
                  - ((2.0/3.0)*(nut*magS + blin*magS*magS))*symmTensor::I;
                tauOverRho2[i] = tauOverRho/F.rho[i];
            }
        }
    );
}
