/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphLinearFit

Description
    First-order (linear) corrected kernel interpolation of a field f at a
    point x from the particles around it (docs/method.md, section 12): the
    value f_x and gradient g_x that solve the moment equations
        sum_j V_j W_xj [1; e_j] [1; e_j]^T [f_x; h g_x] = sum_j V_j W_xj f_j [1; e_j]
    with e_j = (r_j - x)/h, a 4x4 symmetric system (the row of the empty
    direction of a 2D case left out) solved with Eigen's closed-form
    inverse of a small matrix. The
    fit reproduces any linear field exactly, on any particle set whose
    moment matrix is regular, including one-sided sets next to a wall. It
    is the mDBC ghost-node interpolation (English et al. 2021), the MLS
    density filter (Colagrossi & Landrini 2003) and the wall probe.

    Fallbacks: where sum_j V_j W_xj is below minSum the point is dry;
    where the matrix is ill-conditioned (reciprocal condition number below
    minRcond) the zeroth-order Shepard value sum V W f/sum V W is used.

\*---------------------------------------------------------------------------*/

#ifndef sphLinearFit_H
#define sphLinearFit_H

#include "vector.H"
#include <Eigen/Dense>

namespace Foam
{

class sphLinearFit
{
    Eigen::Matrix4d A_;
    Eigen::Vector4d b_;
    scalar invH_;
    label emptyDir_;

public:

    enum class kind { linear, shepard, dry };

    struct result
    {
        kind type;
        scalar value;
        vector gradient;

        //- The fitted field at offset dr from the fit point
        scalar at(const vector& dr) const { return value + (gradient & dr); }
    };

    //- A fit with smoothing length h; emptyDir is -1 in 3D
    sphLinearFit(const scalar h, const label emptyDir)
    :
        invH_(1/h),
        emptyDir_(emptyDir)
    {
        A_.setZero();
        b_.setZero();
    }

    //- Add particle j: dr = r_j - x, VW = V_j W_xj, its value f. Always
    //  inlined: it is the inner loop of every mdbc fit, and GCC's inliner
    //  left it out of line (10 % slower steps) once the fit's callers grew
    __attribute__((always_inline))
    inline void add(const vector& dr, const scalar VW, const scalar f)
    {
        const Eigen::Vector4d q(1, dr.x()*invH_, dr.y()*invH_, dr.z()*invH_);
        A_.noalias() += VW*(q*q.transpose());
        b_.noalias() += (VW*f)*q;
    }

    //- sum_j V_j W_xj
    scalar sumW() const { return A_(0, 0); }

    //- Solve; dry gives value dryValue and zero gradient
    result solve
    (
        const scalar minSum,
        const scalar minRcond,
        const scalar dryValue
    ) const
    {
        const scalar s = A_(0, 0);
        if (!(s >= minSum))
        {
            return result{kind::dry, dryValue, Zero};
        }
        if (emptyDir_ >= 0)
        {
            // The value and the two gradient components in the plane
            label k[3] = {0, 0, 0};
            for (label d = 0, n = 1; d < 3; ++d)
            {
                if (d != emptyDir_) k[n++] = d + 1;
            }
            Eigen::Matrix3d A;
            Eigen::Vector3d b;
            for (label r = 0; r < 3; ++r)
            {
                b(r) = b_(k[r]);
                for (label c = 0; c < 3; ++c) A(r, c) = A_(k[r], k[c]);
            }
            Eigen::Vector3d x;
            if (solveSmall(A, b, minRcond, x))
            {
                vector g(Zero);
                g[k[1] - 1] = x(1)*invH_;
                g[k[2] - 1] = x(2)*invH_;
                return result{kind::linear, x(0), g};
            }
        }
        else
        {
            Eigen::Vector4d x;
            if (solveSmall(A_, b_, minRcond, x))
            {
                return result
                {
                    kind::linear,
                    x(0),
                    vector(x(1)*invH_, x(2)*invH_, x(3)*invH_)
                };
            }
        }
        return result{kind::shepard, b_(0)/s, Zero};
    }

private:

    //- x = A^-1 b by Eigen's closed-form inverse of a small matrix, if the
    //  reciprocal L1 condition number 1/(|A|_1 |A^-1|_1) is at least
    //  minRcond
    template<class Matrix, class Vector>
    static bool solveSmall
    (
        const Matrix& A,
        const Vector& b,
        const scalar minRcond,
        Vector& x
    )
    {
        // A determinant this small against the entries' scale is that of
        // a singular matrix (a few collinear neighbours), whose inverse
        // would overflow; a regular one with rcond >= minRcond is far above.
        // The moment matrix is positive semi-definite: its largest entry
        // is on the diagonal
        Matrix inv;
        bool invertible = false;
        const scalar scale = A.diagonal().maxCoeff();
        A.computeInverseWithCheck
        (
            inv, invertible, 1e-14*std::pow(scale, scalar(A.rows()))
        );
        if (!invertible)
        {
            return false;
        }
        const scalar norm = A.cwiseAbs().colwise().sum().maxCoeff();
        const scalar invNorm = inv.cwiseAbs().colwise().sum().maxCoeff();
        if (!(1/(norm*invNorm) >= minRcond))
        {
            return false;
        }
        x = inv*b;
        return true;
    }
};

} // End namespace Foam

#endif
