/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/
// Kernel normalisation, derivatives, and the discrete consistency
// conditions of docs/method.md on lattices in 2D and 3D.
#include <catch2/catch.hpp>
#include "sphTestSystems.H"
#include "sphInteraction.H"
#include "mathematicalConstants.H"

using namespace Foam;

namespace
{

const wordList kernelNames({"cubicSpline", "wendlandC2"});

//- Integral of W over the plane (2D) or space (3D), Simpson's rule
scalar kernelIntegral(const sphKernel& K)
{
    using constant::mathematical::pi;
    const label n = 20000;
    const scalar R = K.support();
    const scalar dr = R/n;
    scalar sum = 0;
    for (label i = 0; i <= n; ++i)
    {
        const scalar r = i*dr;
        const scalar w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        const scalar shell = K.nDims() == 2 ? 2*pi*r : 4*pi*r*r;
        sum += w*K.W(r)*shell;
    }
    return sum*dr/3;
}

struct latticeCase
{
    dictionary dict;
    autoPtr<sphParameters> params;
    autoPtr<sphSystem> system;

    latticeCase
    (
        const word& kernel,
        const label nDims,
        const label n,
        const std::string& more = ""
    )
    :
        dict(sphTest::settings("dx 0.01; kernel " + kernel + "; " + more))
    {
        params.reset(new sphParameters(dict));
        const scalar dx = params->dx;
        system.reset
        (
            new sphSystem
            (
                params(), nDims, Zero, 10,
                sphTest::latticeBox(nDims, n, dx),
                sphTest::lattice(nDims, n, dx, params->rho0),
                sphParticles()
            )
        );
        sphStep::start(system());
    }

    //- Particles whose kernel support lies inside the lattice
    bool interior(const point& r, const label nDims, const label n) const
    {
        const scalar margin = system->kernel->support() + params->dx;
        for (label d = 0; d < nDims; ++d)
        {
            if (r[d] < margin || r[d] > n*params->dx - margin) return false;
        }
        return true;
    }
};

//- The SPH gradient sum_j V_j (f_j - f_i) grad W_ij of f = a . r at
//  particle i
vector linearGradient(const sphSystem& s, const label i, const vector& a)
{
    const sphParticles& F = s.fluid;
    const scalar fi = a & F.r[i];
    vector grad(Zero);
    s.fluidCells.forNeighbours
    (
        F.cell[i],
        [&](const label j)
        {
            const vector d = F.r[i] - F.r[j];
            const scalar r = mag(d);
            if (r > 0 && r < s.kernel->support())
            {
                const vector gradW = s.kernel->dWdr(r)/r*d;
                grad += F.m[j]/F.rho[j]*((a & F.r[j]) - fi)*gradW;
            }
        }
    );
    return grad;
}

}


TEST_CASE("kernels integrate to one in 2D and 3D", "[kernel]")
{
    for (const word& name : kernelNames)
    {
        for (const label nDims : {2, 3})
        {
            const dictionary dict;
            autoPtr<sphKernel> K = sphKernel::New(dict, name, nDims, 0.013);
            INFO(name << " in " << nDims << "D");
            CHECK(kernelIntegral(K()) == Approx(1).epsilon(1e-8));
            CHECK(K->W(K->support()) == Approx(0).margin(1e-12*K->W(0)));
            CHECK(K->W(1.5*K->support()) == 0);
        }
    }
}


TEST_CASE("kernel derivative matches the finite difference of W", "[kernel]")
{
    for (const word& name : kernelNames)
    {
        const dictionary dict;
        autoPtr<sphKernel> K = sphKernel::New(dict, name, 2, 0.01);
        const scalar e = 1e-7;
        for (scalar r = 0.001; r < K->support() - 0.001; r += 0.0013)
        {
            INFO(name << " at r = " << r);
            const scalar fd = (K->W(r + e) - K->W(r - e))/(2*e);
            CHECK(K->dWdr(r) == Approx(fd).epsilon(1e-6).margin(1e-3));
            CHECK(K->dWdr(r) <= 0);
        }
    }
}


TEST_CASE("an unknown kernel name is an error listing the valid ones", "[kernel]")
{
    FatalIOError.throwExceptions();
    const dictionary dict;
    try
    {
        sphKernel::New(dict, "gaussian", 2, 0.01);
        FAIL("no error for an unknown kernel");
    }
    catch (const Foam::error& err)
    {
        const std::string msg = err.message();
        CHECK(msg.find("gaussian") != std::string::npos);
        CHECK(msg.find("wendlandC2") != std::string::npos);
        CHECK(msg.find("cubicSpline") != std::string::npos);
    }
    FatalIOError.dontThrowExceptions();
}


TEST_CASE("consistency conditions hold on lattices in 2D and 3D", "[kernel]")
{
    for (const word& name : kernelNames)
    {
        for (const label nDims : {2, 3})
        {
            const label n = nDims == 2 ? 24 : 12;
            latticeCase c(name, nDims, n);
            const sphSystem& s = c.system();

            scalarField sumW, nNei;
            vectorField sumGradW;
            tensorField moment;
            sphInteraction::kernelSums(s, sumW, sumGradW, moment, nNei);

            tensor I(Zero);
            for (label d = 0; d < nDims; ++d) I(d, d) = 1;

            label nInterior = 0;
            scalar errW = 0, errGrad = 0, errMoment = 0;
            forAll(sumW, i)
            {
                if (!c.interior(s.fluid.r[i], nDims, n)) continue;
                ++nInterior;
                errW = max(errW, mag(sumW[i] - 1));
                errGrad = max(errGrad, mag(sumGradW[i])*s.h);
                errMoment = max(errMoment, mag(moment[i] - I));
            }
            INFO(name << " in " << nDims << "D: " << nInterior
                << " interior particles, max |sum V W - 1| = " << errW
                << ", max |sum V grad W| h = " << errGrad
                << ", max |sum V r_ji (x) grad W - I| = " << errMoment);
            REQUIRE(nInterior > 0);
            // The lattice error at h = sqrt(nDims) dx: about 1% (Wendland)
            // and 2% (cubic spline) in 2D, less in 3D
            CHECK(errW < 0.01);
            CHECK(errGrad < 1e-10);
            CHECK(errMoment < 0.03);
        }
    }
}


TEST_CASE("the gradient of a linear field is reproduced in the interior", "[kernel]")
{
    const vector a(3, -2, 0.5);
    for (const word& name : kernelNames)
    {
        for (const label nDims : {2, 3})
        {
            const label n = nDims == 2 ? 24 : 12;
            latticeCase c(name, nDims, n);
            const sphSystem& s = c.system();
            const sphParticles& F = s.fluid;
            vector aExpected(a);
            if (nDims == 2) aExpected.z() = 0;

            scalar err = 0;
            forAll(F.r, i)
            {
                if (!c.interior(F.r[i], nDims, n)) continue;
                const vector grad = linearGradient(s, i, a);
                err = max(err, mag(grad - aExpected)/mag(aExpected));
            }
            INFO(name << " in " << nDims << "D: max relative error " << err);
            CHECK(err < 0.025);
        }
    }
}


TEST_CASE("kernelGradientCorrection lattice: sum V r (x) grad W = I on the lattice, W unchanged", "[kernel]")
{
    const vector a(3, -2, 0.5);
    for (const word& name : kernelNames)
    {
        for (const label nDims : {2, 3})
        {
            const label n = nDims == 2 ? 24 : 12;
            latticeCase plain(name, nDims, n);
            latticeCase c(name, nDims, n, "kernelGradientCorrection lattice;");
            const sphSystem& s = c.system();
            const sphParticles& F = s.fluid;

            // The factor: the lattice sum of the unscaled kernel
            const scalar kappa =
                plain.system->kernel->latticeGradientSum(c.params->dx);
            INFO(name << " in " << nDims << "D: lattice sum " << kappa);
            // About 1 % off (either way: 0.992 Wendland, 1.016 cubic
            // spline in 2D), so the test would see an unscaled gradient
            CHECK(mag(kappa - 1) < 0.05);
            CHECK(mag(kappa - 1) > 1e-3);
            CHECK(s.kernel->latticeGradientSum(c.params->dx) == Approx(1).epsilon(1e-12));
            for (const scalar r : {0.3, 1.1, 1.9})
            {
                const scalar rr = r*s.h;
                CHECK(s.kernel->W(rr) == plain.system->kernel->W(rr));
                CHECK(s.kernel->dWdr(rr) == Approx(plain.system->kernel->dWdr(rr)/kappa).epsilon(1e-14));
            }

            scalarField sumW, nNei;
            vectorField sumGradW;
            tensorField moment;
            sphInteraction::kernelSums(s, sumW, sumGradW, moment, nNei);
            tensor I(Zero);
            for (label d = 0; d < nDims; ++d) I(d, d) = 1;

            vector aExpected(a);
            if (nDims == 2) aExpected.z() = 0;
            label nInterior = 0;
            scalar errMoment = 0, errGrad = 0;
            forAll(F.r, i)
            {
                if (!c.interior(F.r[i], nDims, n)) continue;
                ++nInterior;
                errMoment = max(errMoment, mag(moment[i] - I));
                const vector grad = linearGradient(s, i, a);
                errGrad = max(errGrad, mag(grad - aExpected)/mag(aExpected));
            }
            INFO(nInterior << " interior particles, max |moment - I| "
                << errMoment << ", linear gradient error " << errGrad);
            REQUIRE(nInterior > 0);
            CHECK(errMoment < 1e-10);
            CHECK(errGrad < 1e-10);
        }
    }
}
