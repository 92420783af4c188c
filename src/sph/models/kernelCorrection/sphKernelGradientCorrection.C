/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphKernelGradientCorrection.H"
#include "sphKernelTypes.H"
#include "sphFluidNeighbours.H"
#include <Eigen/Dense>

namespace
{

using namespace Foam;

//- The weight of a particle's correction from the extreme eigenvalues of
//  its L (0: the plain gradient, 1: fully corrected)
scalar correctionWeight
(
    const bool interiorOnly,
    const scalar lambdaMin,
    const scalar lambdaMax
)
{
    using namespace sphKernelGradientCorrection;
    if (interiorOnly)
    {
        const scalar w =
            (lambdaMin - interiorFrom)/(interiorFull - interiorFrom);
        return w < 0 ? 0 : (w > 1 ? 1 : w);
    }
    return lambdaMin > minRatio*lambdaMax ? 1 : 0;
}


//- I + weight (L^-1 - I) of the symmetric L of one particle, in 2D over
//  the axes a and b, closed form. The empty direction's diagonal is 1, and
//  its 1 is among the eigenvalues that weigh the correction, as in 3D's
//  3 x 3 matrix
tensor blended2D
(
    const bool interiorOnly,
    const direction a,
    const direction b,
    const scalar Laa,
    const scalar Lab,
    const scalar Lbb
)
{
    const scalar mean = 0.5*(Laa + Lbb);
    const scalar radius = std::sqrt(sqr(0.5*(Laa - Lbb)) + sqr(Lab));
    const scalar weight = correctionWeight
    (
        interiorOnly,
        min(mean - radius, scalar(1)),
        max(mean + radius, scalar(1))
    );
    tensor T(tensor::I);
    if (weight > 0)
    {
        const scalar invDet = 1/(Laa*Lbb - sqr(Lab));
        T(a, a) += weight*(Lbb*invDet - 1);
        T(b, b) += weight*(Laa*invDet - 1);
        T(a, b) = -weight*Lab*invDet;
        T(b, a) = T(a, b);
    }
    return T;
}


//- The same in 3D: eigenvalues by Eigen's closed form, the inverse by
//  its cofactors
tensor blended3D(const bool interiorOnly, const Eigen::Matrix3d& L)
{
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(L, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d& lambda = eig.eigenvalues();
    const scalar weight =
        correctionWeight(interiorOnly, lambda.minCoeff(), lambda.maxCoeff());
    tensor T(tensor::I);
    if (weight > 0)
    {
        const Eigen::Matrix3d Linv = L.inverse();
        for (direction a = 0; a < 3; ++a)
        {
            for (direction b = 0; b < 3; ++b)
            {
                T(a, b) += weight*(Linv(a, b) - T(a, b));
            }
        }
    }
    return T;
}

} // End anonymous namespace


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

            // L_i = sum_j (r_j - r_i) (x) grad_i W_ij V_j = sum_j w d d^T,
            // symmetric: its upper triangle only
            if (emptyDir >= 0)
            {
                const direction a = emptyDir == 0 ? 1 : 0;
                const direction b = emptyDir == 2 ? 1 : 2;
                #pragma omp parallel for schedule(static)
                for (label i = 0; i < nF; ++i)
                {
                    scalar Laa = 0, Lab = 0, Lbb = 0;
                    forFluidNeighbours
                    (
                        s, i, supp2,
                        [&]
                        (
                            const sphParticles& P, const label j,
                            const vector& d, const scalar r2
                        )
                        {
                            const scalar w =
                                -P.m[j]/P.rho[j]
                                *K.gradFactor(std::sqrt(r2));
                            Laa += w*(d[a]*d[a]);
                            Lab += w*(d[a]*d[b]);
                            Lbb += w*(d[b]*d[b]);
                        }
                    );
                    Linv[i] = blended2D(interiorOnly, a, b, Laa, Lab, Lbb);
                }
                return;
            }

            #pragma omp parallel for schedule(static)
            for (label i = 0; i < nF; ++i)
            {
                scalar xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
                forFluidNeighbours
                (
                    s, i, supp2,
                    [&]
                    (
                        const sphParticles& P, const label j,
                        const vector& d, const scalar r2
                    )
                    {
                        const scalar w =
                            -P.m[j]/P.rho[j]*K.gradFactor(std::sqrt(r2));
                        xx += w*(d.x()*d.x());
                        xy += w*(d.x()*d.y());
                        xz += w*(d.x()*d.z());
                        yy += w*(d.y()*d.y());
                        yz += w*(d.y()*d.z());
                        zz += w*(d.z()*d.z());
                    }
                );
                Eigen::Matrix3d L;
                L << xx, xy, xz,
                     xy, yy, yz,
                     xz, yz, zz;
                Linv[i] = blended3D(interiorOnly, L);
            }
        }
    );
}
