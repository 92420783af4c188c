/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphKernelGradientCorrection.H"
#include "sphKernelTypes.H"
#include "sphFluidNeighbours.H"
#include <Eigen/Dense>

void Foam::sphKernelGradientCorrection::update
(
    const sphSystem& s,
    tensorField& Linv
)
{
    const sphParticles& F = s.fluid;
    const label nF = F.size();
    Linv.setSize(nF);
    const label emptyDir = s.emptyDir;
    const bool interiorOnly =
        s.models.kernelCorrection.type == kernelCorrectionModel::mode::interior;

    withKernel
    (
        s.kernel(),
        [&](const auto& K)
        {
            const scalar supp2 = sqr(2*s.h);

            #pragma omp parallel for schedule(static)
            for (label i = 0; i < nF; ++i)
            {
                Eigen::Matrix3d L(Eigen::Matrix3d::Zero());
                forFluidNeighbours
                (
                    s, i, supp2,
                    [&]
                    (
                        const sphParticles& P, const label j, const vector& d,
                        const scalar r2
                    )
                    {
                        // (r_j - r_i) (x) grad_i W_ij = -fac d d^T
                        const scalar w =
                            -P.m[j]/P.rho[j]*K.gradFactor(std::sqrt(r2));
                        const Eigen::Vector3d e(d.x(), d.y(), d.z());
                        L.noalias() += w*(e*e.transpose());
                    }
                );
                if (emptyDir >= 0)
                {
                    L.row(emptyDir).setZero();
                    L.col(emptyDir).setZero();
                    L(emptyDir, emptyDir) = 1;
                }

                // L_i^-1 = V diag(1/lambda) V^T, blended with I by the
                // weight of this particle's correction
                const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(L);
                const Eigen::Vector3d lambda = eig.eigenvalues();
                const scalar lambdaMin = lambda.minCoeff();
                scalar weight = 0;
                if (interiorOnly)
                {
                    weight = (lambdaMin - interiorFrom)/(interiorFull - interiorFrom);
                    weight = weight < 0 ? 0 : (weight > 1 ? 1 : weight);
                }
                else if (lambdaMin > minRatio*lambda.maxCoeff())
                {
                    weight = 1;
                }
                tensor T(tensor::I);
                if (weight > 0)
                {
                    const Eigen::Matrix3d M =
                        Eigen::Matrix3d::Identity()
                      + weight
                       *(
                            eig.eigenvectors()
                           *lambda.cwiseInverse().asDiagonal()
                           *eig.eigenvectors().transpose()
                          - Eigen::Matrix3d::Identity()
                        );
                    for (direction a = 0; a < 3; ++a)
                    {
                        for (direction b = 0; b < 3; ++b)
                        {
                            T(a, b) = M(a, b);
                        }
                    }
                }
                Linv[i] = T;
            }
        }
    );
}
