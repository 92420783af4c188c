/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphBoundary.H"
#include "sphSystem.H"
#include "sphKernelTypes.H"
#include "sphPairWalk.H"


void Foam::sphBoundary::forces
(
    const sphSystem& s,
    const labelUList& particles,
    vectorField& force
) const
{
    const sphParticles& F = s.fluid;
    const sphParticles& B = s.boundary;
    const label n = particles.size();
    force.setSize(n);

    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            const scalar h = s.h;
            const scalar supp2 = sqr(2*h);
            const sphPair::artificialViscosity visc
            {
                s.models.viscosity.type == viscosityModel::model::artificial
              ? s.models.viscosity.alpha*s.models.viscosity.wallFactor : 0,
                h,
                0.01*h*h
            };

            const bool corrected =
                s.models.kernelCorrection.active()
             && s.Linv.size() == F.size();
            const tensorField& Linv = s.Linv;
            const bool moving = B.uWall.size() == B.size();

            #pragma omp parallel for schedule(static)
            for (label k = 0; k < n; ++k)
            {
                const label i = particles[k];
                vector f(Zero);
                scalar maxMu = 0;
                forPairsWithin
                (
                    s.fluidCells, B.cell[i], B.r[i], F.r.cdata(), supp2,
                    [&](const label j, const vector& d, const scalar r2)
                    {
                        if (r2 > 0)
                        {
                            // v_ij = u_wall - v_j (-v_j for a still wall)
                            const scalar vr =
                                moving
                              ? ((B.uWall[i] - F.u[j]) & d)
                              : -(F.u[j] & d);
                            const scalar term =
                                B.pOverRho2[i] + F.pOverRho2[j]
                              + visc.scalarTerm
                                (
                                    vr, r2, B.c[i], F.c[j], B.rho[i],
                                    F.rho[j], maxMu
                                );
                            // The reaction of the fluid's force, whose
                            // gradient the correction matrix L_j turns
                            const vector g = corrected ? (Linv[j] & d) : d;
                            f -=
                                (B.m[i]*F.m[j]*term
                                *K.gradFactor(std::sqrt(r2)))*g;
                        }
                    }
                );
                force[k] = f;
            }
        }
    );
}
