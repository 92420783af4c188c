/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

// The models of docs/method.md beyond the paper's plain scheme, with known
// answers: density diffusion in water at rest, the first-order fits (MLS
// filter, mDBC ghost nodes) and the kernel gradient correction on linear
// fields, the SPS stress of a shear flow, the order of the symplectic
// scheme, and every option set giving
// the same bits with 1 and 2 threads.

#include <catch2/catch.hpp>
#include "sphTestSystems.H"
#include "sphInteraction.H"
#include "sphDensityFilters.H"
#include "sphKernelTypes.H"
#include "sphSpsStress.H"
#include "mathematicalConstants.H"
#include "sphLinearFit.H"
#include <omp.h>
#include <fenv.h>

using namespace Foam;

namespace
{

const scalar dx = 0.01;
const scalar rho0 = 1000;

//- Fluid lattice of n x n particles (jittered) above a wall at y = 0 made
//  of nLayers rows of boundary particles spanning the fluid and 3 dx more
//  on each side, each with its wall point straight above it on y = 0
struct wallBlock
{
    sphParticles fluid;
    sphParticles boundary;
    boundBox box;

    wallBlock(const label n, const scalar jitter, const label nLayers = 3)
    :
        fluid(sphTest::lattice(2, n, dx, rho0, jitter, 0))
    {
        const label nx = n + 6;
        boundary.setSize(nx*nLayers);
        boundary.wallPoint.setSize(nx*nLayers);
        label k = 0;
        for (label layer = 0; layer < nLayers; ++layer)
        {
            for (label i = 0; i < nx; ++i)
            {
                const point r((i - 3 + 0.5)*dx, -(layer + 0.5)*dx, 0);
                boundary.r[k] = r;
                boundary.u[k] = Zero;
                boundary.uPrev[k] = Zero;
                boundary.rho[k] = rho0;
                boundary.rhoPrev[k] = rho0;
                boundary.m[k] = rho0*dx*dx;
                boundary.id[k] = k;
                boundary.patch[k] = 0;
                boundary.wallPoint[k] = point(r.x(), 0, 0);
                ++k;
            }
        }
        box = boundBox
        (
            point(-4*dx, -(nLayers + 1)*dx, 0),
            point((n + 4)*dx, (n + 2)*dx, 0)
        );
    }
};


autoPtr<sphSystem> makeSystem
(
    const sphParameters& params,
    wallBlock&& block,
    const vector& g = Zero,
    const scalar c0 = 20
)
{
    const boundBox box = block.box;
    autoPtr<sphSystem> s
    (
        new sphSystem
        (
            params, 2, g, c0, box, std::move(block.fluid),
            std::move(block.boundary)
        )
    );
    sphStep::start(s());
    return s;
}

}


TEST_CASE("fourtakas diffusion vanishes in water at rest, molteni does not", "[diffusion]")
{
    const vector g(0, -9.81, 0);
    const label n = 20;
    const scalar H = n*dx;
    scalarField drhoF, drhoM, drhoN;

    for (const word model : {"fourtakas", "molteni", "none"})
    {
        const dictionary dict
        (
            sphTest::settings("dx 0.01; densityDiffusion " + model + ";")
        );
        const sphParameters params(dict);
        wallBlock block(n, 0);
        autoPtr<sphSystem> s = makeSystem(params, std::move(block), g);
        sphParticles& F = s->fluid;
        forAll(F.r, i)
        {
            F.rho[i] = s->eos.rho(rho0*mag(g)*(H - F.r[i].y()));
            F.rhoPrev[i] = F.rho[i];
        }
        sphStep::prepare(s());
        sphRates rates;
        sphStep::computeRates(s(), rates);
        scalarField& d =
            model == "fourtakas" ? drhoF : (model == "molteni" ? drhoM : drhoN);
        d = rates.drhodtFluid;
    }

    // At rest the continuity term is zero: what is left is the diffusion
    const scalar molteni = max(mag(drhoM - drhoN));
    const scalar fourtakas = max(mag(drhoF - drhoN));
    INFO("max |D| molteni " << molteni << ", fourtakas " << fourtakas);
    CHECK(max(mag(drhoN)) == 0);
    CHECK(molteni > 1e-3);
    CHECK(fourtakas < sphTest::pairTolerance*molteni);
}


TEST_CASE("the MLS filter keeps constant and linear densities, next to a wall too", "[filter]")
{
    for (const bool linear : {false, true})
    {
        const dictionary dict(sphTest::settings("dx 0.01; densityFilter mls;"));
        const sphParameters params(dict);
        wallBlock block(16, 0.4);
        auto field = [&](const point& r)
        {
            return linear ? rho0 + 40*r.x() - 70*r.y() : 1003.7;
        };
        forAll(block.fluid.r, i)
        {
            block.fluid.rho[i] = field(block.fluid.r[i]);
        }
        forAll(block.boundary.r, i)
        {
            block.boundary.rho[i] = field(block.boundary.r[i]);
        }
        autoPtr<sphSystem> s = makeSystem(params, std::move(block));
        sphStep::prepare(s());
        sphDensityFilters::mls(s());

        scalar worst = 0;
        forAll(s->fluid.r, i)
        {
            worst = max(worst, mag(s->fluid.rho[i] - field(s->fluid.r[i])));
        }
        INFO((linear ? "linear" : "constant") << ": max error " << worst);
        CHECK(worst < 1e-9);

        // Shepard is only zeroth order: it does change a linear field
        if (linear)
        {
            wallBlock again(16, 0.4);
            forAll(again.fluid.r, i) again.fluid.rho[i] = field(again.fluid.r[i]);
            forAll(again.boundary.r, i)
                again.boundary.rho[i] = field(again.boundary.r[i]);
            autoPtr<sphSystem> t = makeSystem(params, std::move(again));
            sphStep::prepare(t());
            sphDensityFilters::shepard(t());
            scalar shepardWorst = 0;
            forAll(t->fluid.r, i)
            {
                shepardWorst =
                    max(shepardWorst, mag(t->fluid.rho[i] - field(t->fluid.r[i])));
            }
            INFO("Shepard: max error " << shepardWorst);
            CHECK(shepardWorst > 1e-3);
        }
    }
}


TEST_CASE("the corrected kernel gradient is exact for linear fields, next to a wall too", "[correction]")
{
    const dictionary dict
    (
        sphTest::settings("dx 0.01; kernelGradientCorrection on;")
    );
    const sphParameters params(dict);
    autoPtr<sphSystem> s = makeSystem(params, wallBlock(16, 0.4));
    sphStep::prepare(s());
    REQUIRE(s->Linv.size() == s->fluid.size());

    const vector grad(2, -5, 0);
    auto f = [&](const point& r) { return 3 + (grad & r); };
    const sphParticles& F = s->fluid;
    const sphParticles& B = s->boundary;
    const scalar supp = s->kernel->support();

    scalar worst = 0;
    scalar worstPlain = 0;
    forAll(F.r, i)
    {
        vector sum(Zero);
        auto add = [&](const point& rj, const scalar Vj)
        {
            const vector d = F.r[i] - rj;
            const scalar r = mag(d);
            if (r > 0 && r < supp)
            {
                sum += Vj*(f(rj) - f(F.r[i]))*(s->kernel->dWdr(r)/r)*d;
            }
        };
        s->fluidCells.forNeighbours
        (
            F.cell[i], [&](const label j) { add(F.r[j], F.m[j]/F.rho[j]); }
        );
        s->boundaryCells.forNeighbours
        (
            F.cell[i], [&](const label j) { add(B.r[j], B.m[j]/B.rho[j]); }
        );
        worst = max(worst, mag((s->Linv[i] & sum) - grad));
        worstPlain = max(worstPlain, mag(sum - grad));
    }
    INFO("corrected " << worst << ", plain " << worstPlain);
    CHECK(worst < 1e-9*mag(grad));
    CHECK(worstPlain > 1e-2*mag(grad));
}


TEST_CASE("the corrected kernel gradient is exact for linear fields in 2D and 3D where it applies in full", "[correction]")
{
    // A jittered block of water alone: its faces' particles have half a
    // support, their L far from I. "on" corrects every particle whose L is
    // not ill-conditioned, exactly; "interior" blends the correction in
    // near the faces, and is exact where the support is full (and the
    // jitter small: its smallest eigenvalue above 0.95)
    const vector grad(2, -5, 3);
    for (const word mode : {"on", "interior"})
    {
        for (const label nDims : {2, 3})
        {
            const dictionary dict
            (
                sphTest::settings("dx 0.01; kernelGradientCorrection " + mode + ";")
            );
            const sphParameters params(dict);
            const label n = nDims == 3 ? 10 : 16;
            autoPtr<sphSystem> s
            (
                new sphSystem
                (
                    params, nDims, Zero, 20,
                    sphTest::latticeBox(nDims, n, dx),
                    sphTest::lattice
                    (
                        nDims, n, dx, rho0, mode == "on" ? 0.4 : 0.1
                    ),
                    sphParticles()
                )
            );
            sphStep::start(s());
            sphStep::prepare(s());
            const sphParticles& F = s->fluid;
            REQUIRE(s->Linv.size() == F.size());
            const vector g(grad.x(), grad.y(), nDims == 3 ? grad.z() : 0);
            const scalar supp = s->kernel->support();

            label nCorrected = 0;
            label nChecked = 0;
            scalar worst = 0;
            forAll(F.r, i)
            {
                vector sum(Zero);
                s->fluidCells.forNeighbours
                (
                    F.cell[i],
                    [&](const label j)
                    {
                        const vector d = F.r[i] - F.r[j];
                        const scalar r = mag(d);
                        if (r > 0 && r < supp)
                        {
                            sum += F.m[j]/F.rho[j]*(g & (F.r[j] - F.r[i]))
                                *(s->kernel->dWdr(r)/r)*d;
                        }
                    }
                );
                const tensor& T = s->Linv[i];
                if (mag(T - tensor::I) > 1e-3)
                {
                    ++nCorrected;
                }
                const point& r = F.r[i];
                const scalar far = supp + 0.5*dx;
                bool full = true;
                for (label d = 0; d < nDims; ++d)
                {
                    full = full && r[d] > far && r[d] < n*dx - far;
                }
                if (mode == "on" ? mag(T - tensor::I) > 1e-3 : full)
                {
                    ++nChecked;
                    worst = max(worst, mag((T & sum) - g));
                }
                // The empty direction is left alone
                if (nDims == 2)
                {
                    CHECK(T.zz() == 1);
                    CHECK(T.xz() == 0);
                    CHECK(T.zx() == 0);
                }
            }
            INFO(mode << " in " << nDims << "D: " << nCorrected << " of "
                << F.size() << " corrected, " << nChecked
                << " checked, worst error " << worst);
            // "interior" leaves the faces' particles their plain gradient
            CHECK(nCorrected < (mode == "on" ? F.size() + 1 : F.size()));
            CHECK(nChecked >= (nDims == 3 ? 8 : 36));
            CHECK(worst < 1e-9*mag(g));
        }
    }
}


TEST_CASE("the corrected gradient leaves the density diffusion weights as they are", "[correction][diffusion]")
{
    // A jittered block with a wall below and a free surface above, where
    // L_i is far from I: the weights (their sum per particle, the Verlet
    // step's diagonal) take the uncorrected gradient, docs/method.md 5a
    scalarField diagonal[2];
    scalar worstL = 0;
    label k = 0;
    for (const word mode : {"off", "on"})
    {
        const dictionary dict
        (
            sphTest::settings
            (
                "dx 0.01; densityDiffusion molteni; kernelGradientCorrection "
              + mode + ";"
            )
        );
        const sphParameters params(dict);
        autoPtr<sphSystem> s = makeSystem(params, wallBlock(12, 0.4));
        sphStep::prepare(s());
        forAll(s->Linv, i)
        {
            worstL = max(worstL, mag(s->Linv[i] - tensor::I));
        }
        sphRates rates;
        sphStep::computeRates(s(), rates);
        diagonal[k++] = rates.diffusionDiagonal;
    }
    REQUIRE(diagonal[0].size() == diagonal[1].size());
    INFO("largest |L^-1 - I| " << worstL);
    CHECK(worstL > 0.5);
    CHECK(min(diagonal[0]) > 0);
    CHECK
    (
        max(mag(diagonal[1] - diagonal[0]))
     <= sphTest::pairTolerance*max(diagonal[0])
    );
}


//- A wallBlock whose fluid has the pressure pressure(r), as a prepared
//  system with the given settings
template<class Pressure>
autoPtr<sphSystem> wallWithPressure
(
    const sphParameters& params,
    const scalar jitter,
    const Pressure& pressure
)
{
    wallBlock block(16, jitter);
    const taitEquationOfState eos(rho0, 20, 7);
    forAll(block.fluid.r, i)
    {
        block.fluid.rho[i] = eos.rho(pressure(block.fluid.r[i]));
    }
    autoPtr<sphSystem> s = makeSystem(params, std::move(block));
    sphStep::prepare(s());
    return s;
}


TEST_CASE("mDBC extrapolates a linear fluid pressure to the wall particles exactly", "[boundary]")
{
    const dictionary dict(sphTest::settings("dx 0.01; boundary mdbc;"));
    const sphParameters params(dict);
    const label n = 16;
    auto pLinear = [](const point& r) { return 800 + 300*r.x() - 2000*r.y(); };
    autoPtr<sphSystem> s = wallWithPressure(params, 0.4, pLinear);

    // Boundary particles whose ghost node has fluid all around it
    const sphParticles& B = s->boundary;
    const scalar margin = s->kernel->support();
    label checked = 0;
    scalar worst = 0;
    forAll(B.r, i)
    {
        const scalar x = B.r[i].x();
        if (x > margin && x < n*dx - margin)
        {
            worst = max(worst, mag(B.p[i] - pLinear(B.r[i])));
            ++checked;
        }
    }
    INFO(checked << " wall particles, max error " << worst << " Pa");
    CHECK(checked >= 3*(n - 6));
    CHECK(worst < 1e-7*800);
}


TEST_CASE("the boundary entry selects its member, which alone integrates its density or not", "[boundary]")
{
    auto pLinear = [](const point& r) { return 800 - 2000*r.y(); };

    const dictionary dbcDict(sphTest::settings("dx 0.01; boundary dbc;"));
    const sphParameters dbcParams(dbcDict);
    autoPtr<sphSystem> d = wallWithPressure(dbcParams, 0.4, pLinear);
    CHECK(d->models.boundary->type() == "dbc");
    sphParticles& B = d->boundary;
    const label nB = B.size();
    const scalar rho0 = d->eos.rho0();
    const scalarField rho(B.rho);
    const scalarField rise(nB, 2.0), fall(nB, -1e6);

    // From the current density; the previous one becomes it
    d->models.boundary->advanceDensity
    (
        *d, rise, 0.5, sphBoundary::densityStep::fromCurrent
    );
    CHECK(max(mag(B.rho - (rho + 1.0))) == 0);
    CHECK(max(mag(B.rhoPrev - rho)) == 0);
    // The corrector starts from the previous one and keeps it
    d->models.boundary->advanceDensity
    (
        *d, rise, 1.5, sphBoundary::densityStep::correct
    );
    CHECK(max(mag(B.rho - (rho + 3.0))) == 0);
    CHECK(max(mag(B.rhoPrev - rho)) == 0);
    // Never below rho0
    d->models.boundary->advanceDensity
    (
        *d, fall, 1, sphBoundary::densityStep::fromPrevious
    );
    CHECK(min(B.rho) == rho0);
    CHECK(max(B.rho) == rho0);
    CHECK(max(mag(B.rhoPrev - (rho + 3.0))) == 0);

    const dictionary mdbcDict(sphTest::settings("dx 0.01; boundary mdbc;"));
    const sphParameters mdbcParams(mdbcDict);
    autoPtr<sphSystem> m = wallWithPressure(mdbcParams, 0.4, pLinear);
    CHECK(m->models.boundary->type() == "mdbc");
    sphRates rates;
    sphStep::computeRates(m(), rates);
    CHECK(rates.drhodtBoundary.size() == m->boundary.size());
    CHECK(max(mag(rates.drhodtBoundary)) == 0);
    const scalarField rhoM(m->boundary.rho);
    m->models.boundary->advanceDensity
    (
        *m, fall, 1, sphBoundary::densityStep::fromCurrent
    );
    CHECK(max(mag(m->boundary.rho - rhoM)) == 0);
    // Its density is the fluid's, extrapolated: above rho0 under water
    CHECK(max(rhoM) > rho0);
}


TEST_CASE("the wall pressure is the force on the wall per area, the fluid's pressure under mDBC", "[boundary][sampling]")
{
    const dictionary dict(sphTest::settings("dx 0.01; boundary mdbc;"));
    const sphParameters params(dict);
    // Linear along the wall, uniform across it: the force per area follows
    auto pWall = [](const scalar x) { return 800 + 3000*x; };
    autoPtr<sphSystem> s = wallWithPressure
    (
        params, 0, [&](const point& r) { return pWall(r.x()); }
    );

    for (const scalar x : {6.0*dx, 8.3*dx, 9.5*dx})
    {
        scalar p = 0;
        REQUIRE(s->models.boundary->wallPressure(*s, point(x, 0, 0), p));
        INFO("x = " << x << ": " << p << " Pa against " << pWall(x));
        CHECK(mag(p/pWall(x) - 1) < 0.02);
    }

    // A point in the water is not on the wall
    scalar p = 0;
    CHECK_FALSE(s->models.boundary->wallPressure(*s, point(8*dx, 2*dx, 0), p));

    // Plain dynamic boundaries at rest density press with the fluid's
    // half only: what the wall feels is what the reading says
    const dictionary dbcDict(sphTest::settings("dx 0.01; boundary dbc;"));
    const sphParameters dbcParams(dbcDict);
    autoPtr<sphSystem> d = wallWithPressure
    (
        dbcParams, 0, [](const point&) { return 1000.0; }
    );
    REQUIRE(d->models.boundary->wallPressure(*d, point(8*dx, 0, 0), p));
    INFO("dbc: " << p << " Pa");
    CHECK(mag(p/500 - 1) < 0.02);
}


TEST_CASE("the linear fit falls back to Shepard on a few collinear neighbours", "[boundary][fit]")
{
    // Two neighbours on a line through the fit point: the moment matrix
    // is singular. Floating point exceptions are trapped here as sphFoam
    // traps them (FOAM_SIGFPE): the fallback raises none. (The 3D slope
    // tank of inclinedWalls.sh stopped on one at its first step before
    // the fit refused near-singular matrices by their determinant.)
    const scalar h = 0.0141;
    for (const label emptyDir : {label(-1), label(2)})
    {
        sphLinearFit fit(h, emptyDir);
        fit.add(vector(0.3*h, 0.1*h, 0), 0.004, 900);
        fit.add(vector(0.6*h, 0.2*h, 0), 0.008, 600);
        const int trapped = FE_OVERFLOW | FE_DIVBYZERO | FE_INVALID;
        const int before = fegetexcept();
        feenableexcept(trapped);
        const sphLinearFit::result r = fit.solve(0.001, 1e-3, 0);
        fedisableexcept(trapped & ~before);
        INFO("emptyDir " << emptyDir);
        CHECK(r.type == sphLinearFit::kind::shepard);
        CHECK(r.value == Approx((0.004*900 + 0.008*600)/0.012));
        CHECK(mag(r.gradient) == 0);
    }
}


TEST_CASE("mDBC wall particles mirror the fluid's normal velocity", "[boundary]")
{
    const label n = 16;
    const vector u(0.3, -0.2, 0);
    for (const word model : {"mdbc", "dbc"})
    {
        const dictionary d(sphTest::settings("dx 0.01; boundary " + model + ";"));
        const sphParameters p(d);
        wallBlock block(n, 0.4);
        forAll(block.fluid.u, i)
        {
            block.fluid.u[i] = u;
        }
        autoPtr<sphSystem> s = makeSystem(p, std::move(block));
        sphStep::prepare(s());
        const sphParticles& B = s->boundary;
        const scalar margin = s->kernel->support();
        // Wall normal +y: the normal velocity -0.2 mirrored, tangentially
        // at rest (dbc: at rest)
        const vector expected = model == "mdbc" ? vector(0, 0.2, 0) : Zero;
        scalar worst = 0;
        label checked = 0;
        forAll(B.r, i)
        {
            const scalar x = B.r[i].x();
            if (x > margin && x < n*dx - margin)
            {
                worst = max(worst, mag(B.u[i] - expected));
                ++checked;
            }
        }
        INFO(model << ": " << checked << " wall particles, max error " << worst);
        CHECK(checked >= 3*(n - 6));
        CHECK(worst < 1e-12);
    }
}


TEST_CASE("the SPS stress of a uniform flow is zero and of a shear flow the Smagorinsky value", "[viscosity]")
{
    const dictionary transport(sphTest::parse("nu 1e-6;"));
    const dictionary dict
    (
        sphTest::settings("dx 0.01; viscosity laminar; sps on;")
    );
    const sphParameters params(dict, &transport);
    const scalar shear = 3;
    for (const bool uniform : {true, false})
    {
        wallBlock block(20, 0);
        forAll(block.fluid.u, i)
        {
            block.fluid.u[i] = uniform
                ? vector(0.7, -0.2, 0)
                : vector(shear*block.fluid.r[i].y(), 0, 0);
        }
        autoPtr<sphSystem> s = makeSystem(params, std::move(block));
        sphStep::prepare(s());
        symmTensorField tau;
        sphSpsStress::update(s(), tau);
        REQUIRE(tau.size() == s->fluid.size());

        // Particles whose support holds only fluid
        const sphParticles& F = s->fluid;
        const scalar supp = s->kernel->support();
        label checked = 0;
        scalar worst = 0;
        // S_xy = shear/2, |S| = shear: tau_xy/rho = nu_t shear, and the
        // diagonal -2/3 (nu_t shear + C_I dx^2 shear^2)
        const scalar nut = sqr(0.12*dx)*shear;
        const scalar xy = uniform ? 0 : nut*shear;
        const scalar xx =
            uniform ? 0 : -(2.0/3.0)*(nut*shear + 0.0066*sqr(dx*shear));
        forAll(F.r, i)
        {
            const point& r = F.r[i];
            if
            (
                r.x() > supp && r.x() < 20*dx - supp
             && r.y() > supp && r.y() < 20*dx - supp
            )
            {
                const symmTensor t = tau[i]*F.rho[i];
                if (uniform)
                {
                    worst = max(worst, mag(t));
                }
                else
                {
                    worst = max
                    (
                        worst,
                        max(mag(t.xy()/xy - 1), mag(t.xx()/xx - 1))
                    );
                }
                ++checked;
            }
        }
        INFO((uniform ? "uniform: max |tau/rho| " : "shear: max relative error ")
            << worst << " over " << checked << " particles");
        CHECK(checked > 50);
        CHECK(worst < (uniform ? 1e-14 : 0.02));
    }
}


TEST_CASE("density diffusion under the Verlet scheme smooths a checkerboard density", "[time][diffusion]")
{
    // The highest-frequency density mode on a lattice at rest, no walls,
    // no gravity, no Euler step in 400: the leapfrog step would make it
    // grow; the DuFort-Frankel form of docs/method.md section 9 damps it
    const label n = 16;
    auto amplitude = [&](const sphSystem& s)
    {
        scalar sum = 0;
        label count = 0;
        forAll(s.fluid.r, i)
        {
            const point& r = s.fluid.r[i];
            if (r.x() > 4*dx && r.x() < (n - 4)*dx && r.y() > 4*dx && r.y() < (n - 4)*dx)
            {
                sum += sqr(s.fluid.rho[i] - rho0);
                ++count;
            }
        }
        return std::sqrt(sum/count);
    };
    for (const word model : {"molteni", "fourtakas"})
    {
        const dictionary dict
        (
            sphTest::settings
            (
                "dx 0.01; densityDiffusion " + model + "; timeScheme verlet;"
                " verletSteps 400; densityFilter none; xsphEpsilon 0;"
            )
        );
        const sphParameters params(dict);
        sphParticles p(sphTest::lattice(2, n, dx, rho0));
        forAll(p.r, i)
        {
            const label ix = label(p.r[i].x()/dx);
            const label iy = label(p.r[i].y()/dx);
            p.rho[i] = rho0*(1 + ((ix + iy) % 2 ? 1e-3 : -1e-3));
            p.rhoPrev[i] = p.rho[i];
        }
        sphSystem s
        (
            params, 2, Zero, 20, sphTest::latticeBox(2, n, dx), std::move(p),
            sphParticles()
        );
        sphStep::start(s);
        const scalar a0 = amplitude(s);
        const scalar dt = 0.2*s.h/20;
        sphRates rates;
        for (label k = 1; k < 300; ++k)
        {
            sphStep::prepare(s);
            sphStep::computeRates(s, rates);
            REQUIRE(sphStep::step(s, rates, dt, k) == -1);
        }
        const scalar a1 = amplitude(s);
        INFO(model << ": checkerboard amplitude " << a0 << " -> " << a1);
        CHECK(a1 < 0.5*a0);
    }
}


TEST_CASE("the symplectic scheme converges at second order", "[time]")
{
    // A smooth shear wave in a periodic-free block, no walls, no gravity:
    // positions at T with dt, dt/2, dt/4 against dt/16
    const label n = 12;
    const scalar T = 2e-3;
    auto run = [&](const label nSteps)
    {
        const dictionary dict
        (
            sphTest::settings
            (
                "dx 0.01; timeScheme symplectic; xsphEpsilon 0;"
                " densityFilter none;"
            )
        );
        const sphParameters params(dict);
        sphParticles p(sphTest::lattice(2, n, dx, rho0));
        forAll(p.r, i)
        {
            const scalar y = p.r[i].y()/(n*dx);
            p.u[i] = vector(0.5*std::sin(constant::mathematical::pi*y), 0, 0);
            p.uPrev[i] = p.u[i];
        }
        sphSystem s
        (
            params, 2, Zero, 20, sphTest::latticeBox(2, n, dx), std::move(p),
            sphParticles()
        );
        sphStep::start(s);
        const scalar dt = T/nSteps;
        sphRates rates;
        for (label k = 0; k < nSteps; ++k)
        {
            sphStep::prepare(s);
            sphStep::computeRates(s, rates);
            REQUIRE(sphStep::step(s, rates, dt, k) == -1);
        }
        pointField r(s.fluid.size());
        forAll(r, i) r[s.fluid.id[i]] = s.fluid.r[i];
        return r;
    };

    const pointField ref = run(64);
    const scalar e1 = max(mag(run(4) - ref));
    const scalar e2 = max(mag(run(8) - ref));
    const scalar e3 = max(mag(run(16) - ref));
    INFO("errors " << e1 << " " << e2 << " " << e3);
    CHECK(e1/e2 == Approx(4).margin(0.6));
    CHECK(e2/e3 == Approx(4).margin(0.6));
}


//- y and z of a vector swapped: the block in the x-z plane, whose system
//  takes the pair loop's 3D instantiation
vector swapYZ(const vector& v)
{
    return vector(v.x(), v.z(), v.y());
}

void swapYZ(vectorField& f)
{
    for (vector& v : f)
    {
        v = swapYZ(v);
    }
}


TEST_CASE("every option set gives the same rates with 1 and 2 threads", "[threads]")
{
    // Every instantiation of the pair loop: each kernel, pressure form,
    // viscosity, diffusion, XSPH on and off, gradient correction on and
    // off, shifting on and off, in the 2D (x-y) and the 3D loop (the same
    // block in the x-z plane), next to still and to moving walls (the
    // boundary block's two forms), with both boundary treatments
    const dictionary transport(sphTest::parse("nu 1e-6;"));
    label combinations = 0;
    for (const bool moving : {false, true})
    for (const bool xz : {false, true})
    for (const word shifting : {"0", "2"})
    for (const word kernel : {"wendlandC2", "cubicSpline"})
    for (const word momentum : {"symmetric", "asymmetric"})
    for (const word viscosity : {"artificial", "laminar", "laminar; sps on"})
    for (const word diffusion : {"none", "molteni", "fourtakas"})
    for (const word xsph : {"0", "0.5"})
    for (const word kgc : {"off", "on", "interior"})
    for (const word boundary : {"dbc", "mdbc"})
    {
        const string entries
        (
                "dx 0.01; kernel " + kernel + "; momentum " + momentum
              + "; viscosity " + viscosity + "; densityDiffusion " + diffusion
              + "; xsphEpsilon " + xsph + "; kernelGradientCorrection " + kgc
              + "; boundary " + boundary + "; wallViscosityFactor "
              + (combinations % 2 ? "0.5" : "1") + "; shiftingCoefficient "
              + shifting + ";"
        );
        const dictionary dict(sphTest::settings(entries));
        const sphParameters params(dict, &transport);
        sphRates rates[2];
        for (const int nThreads : {1, 2})
        {
            wallBlock block(14, 0.3);
            Random rnd(3);
            forAll(block.fluid.u, i)
            {
                block.fluid.u[i] =
                    vector(rnd.sample01<scalar>() - 0.5, rnd.sample01<scalar>() - 0.5, 0);
                block.fluid.rho[i] = rho0*(1 + 0.01*rnd.sample01<scalar>());
            }
            vector g(0, -9.81, 0);
            if (moving)
            {
                block.boundary.uWall.setSize
                (
                    block.boundary.size(), vector(0.05, 0, 0)
                );
            }
            if (xz)
            {
                swapYZ(block.fluid.r);
                swapYZ(block.fluid.u);
                swapYZ(block.boundary.r);
                swapYZ(block.boundary.wallPoint);
                block.box =
                    boundBox(swapYZ(block.box.min()), swapYZ(block.box.max()));
                g = swapYZ(g);
            }
            autoPtr<sphSystem> s = makeSystem(params, std::move(block), g);
            REQUIRE(s->emptyDir == (xz ? 1 : 2));
            omp_set_num_threads(nThreads);
            sphStep::prepare(s());
            sphStep::computeRates(s(), rates[nThreads - 1]);
            omp_set_num_threads(2);
        }
        const sphRates& a = rates[0];
        const sphRates& b = rates[1];
        bool same = a.dtForce == b.dtForce && a.dtViscous == b.dtViscous
            && a.drhodtBoundary == b.drhodtBoundary;
        forAll(a.dudt, i)
        {
            same = same && a.dudt[i] == b.dudt[i] && a.drdt[i] == b.drdt[i]
                && a.drhodtFluid[i] == b.drhodtFluid[i];
        }
        bool finite = true;
        forAll(a.dudt, i)
        {
            finite = finite && std::isfinite(a.dudt[i].x())
                && std::isfinite(a.drhodtFluid[i]);
        }
        INFO
        (
            entries << (xz ? " (x-z plane, the 3D loop)" : "")
         << (moving ? " (moving walls)" : "")
        );
        CHECK(same);
        CHECK(finite);
        ++combinations;
    }
    CHECK(combinations == 3456);
}
