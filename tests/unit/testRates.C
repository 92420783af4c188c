/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/
// Known answers for the parts of the method the other tests do not reach:
// the Shepard filter, XSPH, Monaghan's artificial viscosity, the density
// rate of the dynamic boundary particles, particle shifting and the CFL
// time step. Expected
// values are computed here, pair by pair, from the formulas (kernel->W and
// kernel->dWdr only), not from the library's loops.
#include <catch2/catch.hpp>
#include "sphTestSystems.H"

using namespace Foam;

namespace
{

//- A particle to build a set from
struct particle
{
    point r;
    vector u;
    scalar rho;
    scalar m;
};

//- A set of the given particles (boundary particles: patch 0)
sphParticles makeSet(const std::vector<particle>& list)
{
    sphParticles p;
    p.setSize(list.size());
    forAll(p.r, i)
    {
        p.r[i] = list[i].r;
        p.u[i] = list[i].u;
        p.uPrev[i] = list[i].u;
        p.rho[i] = list[i].rho;
        p.rhoPrev[i] = list[i].rho;
        p.m[i] = list[i].m;
        p.id[i] = i;
        p.patch[i] = 0;
    }
    return p;
}

//- A 2D system of the given fluid and boundary particles in [-0.1, 0.1]^2
struct smallSystem
{
    dictionary dict;
    autoPtr<sphParameters> params;
    autoPtr<sphSystem> system;

    smallSystem
    (
        const std::string& settings,
        const std::vector<particle>& fluid,
        const std::vector<particle>& boundary = {},
        const vector& g = Zero,
        const scalar c0 = 20
    )
    :
        dict(sphTest::settings(string("dx 0.01; " + settings)))
    {
        params.reset(new sphParameters(dict));
        system.reset
        (
            new sphSystem
            (
                params(), 2, g, c0,
                boundBox(point(-0.1, -0.1, 0), point(0.1, 0.1, 0)),
                makeSet(fluid), makeSet(boundary)
            )
        );
        sphStep::start(system());
    }

    sphSystem& operator()() { return system(); }
};

//- Index of the particle with the given id (the system sorts its sets)
label byId(const sphParticles& p, const label id)
{
    forAll(p.id, i)
    {
        if (p.id[i] == id) return i;
    }
    FAIL("no particle with id " << id);
    return -1;
}

//- grad_i W(|r_i - r_j|) from the kernel's dW/dr
vector gradW(const sphKernel& K, const point& ri, const point& rj)
{
    const vector d = ri - rj;
    const scalar r = mag(d);
    return r > 0 ? K.dWdr(r)*d/r : vector::zero;
}

}


TEST_CASE("Shepard filter keeps a constant density", "[shepard]")
{
    const dictionary dict(sphTest::settings("dx 0.01;"));
    const sphParameters params(dict);
    sphSystem s
    (
        params, 2, Zero, 20, sphTest::latticeBox(2, 12, 0.01),
        sphTest::lattice(2, 12, 0.01, 1003.7, 0.3), sphParticles()
    );
    sphStep::start(s);
    // A jittered lattice, every density the same
    s.fluid.rho = 1003.7;
    s.fluid.rhoPrev = 1003.7;
    sphStep::prepare(s);
    sphDensityFilters::shepard(s);
    forAll(s.fluid.rho, i)
    {
        INFO("particle " << i);
        CHECK(s.fluid.rho[i] == Approx(1003.7).epsilon(1e-13));
        CHECK(s.fluid.rhoPrev[i] == Approx(1003.7).epsilon(1e-13));
    }
}


TEST_CASE("Shepard filter smooths a perturbed density toward the kernel average", "[shepard]")
{
    const dictionary dict(sphTest::settings("dx 0.01;"));
    const sphParameters params(dict);
    const label n = 12;
    sphParticles lattice(sphTest::lattice(2, n, 0.01, 1000));
    // One particle in the middle 10 % denser
    const label bump = (n/2)*n + n/2;
    lattice.rho[bump] = 1100;
    lattice.rhoPrev[bump] = 1100;
    sphSystem s
    (
        params, 2, Zero, 20, sphTest::latticeBox(2, n, 0.01),
        std::move(lattice), sphParticles()
    );
    sphStep::start(s);
    sphStep::prepare(s);

    // By hand: rho_i = sum_j m_j W_ij / sum_j (m_j/rho_j) W_ij, over every
    // particle including i itself
    const sphParticles& F = s.fluid;
    scalarField expected(F.size());
    forAll(F.r, i)
    {
        scalar num = 0, den = 0;
        forAll(F.r, j)
        {
            const scalar w = s.kernel->W(mag(F.r[i] - F.r[j]));
            num += F.m[j]*w;
            den += F.m[j]/F.rho[j]*w;
        }
        expected[i] = num/den;
    }
    const scalarField before(F.rho);
    sphDensityFilters::shepard(s);

    const label b = byId(F, bump);
    forAll(F.rho, i)
    {
        INFO("particle " << F.id[i]);
        CHECK(F.rho[i] == Approx(expected[i]).epsilon(1e-12));
    }
    // Toward the average: the bump is lower, its neighbours higher, and
    // every density stays within the old range
    CHECK(F.rho[b] < 1100 - 10);
    CHECK(F.rho[b] > 1000);
    label raised = 0;
    forAll(F.rho, i)
    {
        CHECK(F.rho[i] >= 1000 - 1e-9);
        CHECK(F.rho[i] <= 1100);
        if (i != b && F.rho[i] > 1000 + 1e-6) ++raised;
    }
    CHECK(raised >= 8);
    // The previous Verlet level moves by the same amount
    forAll(F.rho, i)
    {
        CHECK(F.rhoPrev[i] - before[i] == Approx(F.rho[i] - before[i]).margin(1e-9));
    }
}


TEST_CASE("XSPH leaves a uniform velocity unchanged", "[xsph]")
{
    const dictionary dict(sphTest::settings("dx 0.01; xsphEpsilon 0.5;"));
    const sphParameters params(dict);
    sphParticles lattice(sphTest::lattice(2, 10, 0.01, 1000, 0.3));
    const vector U(0.7, -0.3, 0);
    lattice.u = U;
    lattice.uPrev = U;
    lattice.rho = 1000;
    sphSystem s
    (
        params, 2, Zero, 20, sphTest::latticeBox(2, 10, 0.01),
        std::move(lattice), sphParticles()
    );
    sphStep::start(s);
    sphRates rates;
    sphStep::computeRates(s, rates);
    forAll(rates.drdt, i)
    {
        INFO("particle " << i);
        CHECK(rates.drdt[i].x() == U.x());
        CHECK(rates.drdt[i].y() == U.y());
        CHECK(rates.drdt[i].z() == 0);
    }
}


TEST_CASE("XSPH of two particles matches the formula", "[xsph]")
{
    // m_j = 0.1 kg/m, rho 1000 and 1010, 6 mm apart (h = 14.1 mm)
    const vector v1(0.5, 0.2, 0), v2(-0.3, 0.4, 0);
    const scalar rho1 = 1000, rho2 = 1010, m = 0.1;
    for (const scalar eps : {0.5, 0.25, 0.0})
    {
        smallSystem s
        (
            "xsphEpsilon " + std::string(Foam::name(eps)) + ";",
            {{point(0, 0, 0), v1, rho1, m}, {point(0.006, 0.002, 0), v2, rho2, m}}
        );
        sphRates rates;
        sphStep::computeRates(s(), rates);
        const sphParticles& F = s().fluid;
        const label i1 = byId(F, 0), i2 = byId(F, 1);
        const scalar W = s().kernel->W(mag(F.r[i1] - F.r[i2]));
        REQUIRE(W > 0);
        // dr_i/dt = v_i + eps sum_j 2 m_j/(rho_i + rho_j) (v_j - v_i) W_ij
        const vector e1 = v1 + eps*2*m/(rho1 + rho2)*(v2 - v1)*W;
        const vector e2 = v2 + eps*2*m/(rho1 + rho2)*(v1 - v2)*W;
        INFO("eps " << eps);
        for (label d = 0; d < 2; ++d)
        {
            CHECK
            (
                rates.drdt[i1][d]
             == Approx(e1[d]).epsilon(sphTest::pairTolerance)
            );
            CHECK
            (
                rates.drdt[i2][d]
             == Approx(e2[d]).epsilon(sphTest::pairTolerance)
            );
        }
        if (eps > 0)
        {
            CHECK(mag(rates.drdt[i1] - v1) > 1e-6);
        }
    }
}


TEST_CASE("artificial viscosity: zero for separating pairs, Monaghan's value for an approaching pair", "[viscosity]")
{
    // At rho0 the pressures are 0: the momentum rate is the viscous term
    const scalar rho0 = 1000, m = 0.1, c0 = 20, alpha = 0.1;
    const point r1(0, 0, 0), r2(0.008, 0.003, 0);
    const vector closing(0.4, 0.1, 0);
    for (const std::string momentum : {"symmetric", "asymmetric"})
    {
        const std::string settings =
            "alpha " + std::string(Foam::name(alpha)) + "; momentum "
          + momentum + "; xsphEpsilon 0;";

        // Separating: v_12 . r_12 > 0
        smallSystem apart
        (
            settings, {{r1, -closing, rho0, m}, {r2, closing, rho0, m}},
            {}, Zero, c0
        );
        sphRates ra;
        sphStep::computeRates(apart(), ra);
        INFO(momentum);
        forAll(ra.dudt, i)
        {
            CHECK(ra.dudt[i] == vector::zero);
        }

        // Approaching: Pi_12 = -alpha cbar mu/rhobar,
        // mu = h v_12.r_12/(r_12^2 + 0.01 h^2), dv_1/dt = -m_2 Pi_12 grad_1 W
        smallSystem closer
        (
            settings, {{r1, closing, rho0, m}, {r2, -closing, rho0, m}},
            {}, Zero, c0
        );
        sphRates rc;
        sphStep::computeRates(closer(), rc);
        const scalar h = closer().h;
        const vector v12 = 2*closing;
        const vector r12 = r1 - r2;
        const scalar mu = h*(v12 & r12)/(magSqr(r12) + 0.01*h*h);
        REQUIRE(mu < 0);
        const scalar Pi = -alpha*c0*mu/rho0;
        const vector a1 = -m*Pi*gradW(closer().kernel(), r1, r2);
        const sphParticles& F = closer().fluid;
        const label i1 = byId(F, 0), i2 = byId(F, 1);
        for (label d = 0; d < 2; ++d)
        {
            CHECK
            (
                rc.dudt[i1][d]
             == Approx(a1[d]).epsilon(sphTest::pairTolerance)
            );
            CHECK
            (
                rc.dudt[i2][d]
             == Approx(-a1[d]).epsilon(sphTest::pairTolerance)
            );
        }
        // It decelerates the pair
        CHECK((rc.dudt[i1] & closing) < 0);

        // alpha 0: no viscous term at all
        smallSystem inviscid
        (
            "alpha 0; momentum " + momentum + "; xsphEpsilon 0;",
            {{r1, closing, rho0, m}, {r2, -closing, rho0, m}}, {}, Zero, c0
        );
        sphRates ri;
        sphStep::computeRates(inviscid(), ri);
        CHECK(ri.dudt[0] == vector::zero);
    }
}


TEST_CASE("wallViscosityFactor scales the viscosity between fluid and wall particles only", "[viscosity]")
{
    // A fluid particle moving towards a wall particle at rest (and away
    // from a second fluid particle), all at rho0: the momentum rate is the
    // viscous term of the wall pair alone
    const scalar rho0 = 1000, m = 0.1, c0 = 20;
    const vector closing(0.3, -0.4, 0);
    const std::vector<particle> fluid
    {
        {point(0, 0.004, 0), closing, rho0, m},
        {point(-0.006, 0.006, 0), -closing, rho0, m}
    };
    const std::vector<particle> wall{{point(0.003, 0, 0), Zero, rho0, m}};
    vector a[3];
    vector aFluidPair[3];
    const scalar factors[3] = {1, 0.25, 0};
    for (label k = 0; k < 3; ++k)
    {
        smallSystem s
        (
            "alpha 0.1; xsphEpsilon 0; wallViscosityFactor "
          + std::string(Foam::name(factors[k])) + ";",
            fluid, wall, Zero, c0
        );
        sphRates rates;
        sphStep::computeRates(s(), rates);
        a[k] = rates.dudt[byId(s().fluid, 0)];
        aFluidPair[k] = rates.dudt[byId(s().fluid, 1)];
    }
    // The wall decelerates the particle; a quarter of it with 0.25; none
    // with 0; the separating fluid pair has no viscous term at all
    CHECK((a[0] & closing) < 0);
    for (label d = 0; d < 2; ++d)
    {
        CHECK(a[1][d] == Approx(0.25*a[0][d]).epsilon(1e-5));
        CHECK(a[2][d] == 0);
        CHECK(aFluidPair[1][d] == aFluidPair[0][d]);
    }

    // Outside 0 to 10: refused, naming the entry
    FatalIOError.throwExceptions();
    try
    {
        smallSystem("wallViscosityFactor -1;", fluid, wall, Zero, c0);
        FAIL("no error for wallViscosityFactor -1");
    }
    catch (const Foam::error& err)
    {
        CHECK
        (
            std::string(err.message()).find("wallViscosityFactor")
         != std::string::npos
        );
    }
    FatalIOError.dontThrowExceptions();
}


TEST_CASE("boundary density rate next to a moving fluid particle", "[boundary]")
{
    // A row of 7 wall particles at y = 0, one fluid particle above moving
    // toward the wall and along it
    const scalar dx = 0.01, rho0 = 1000, m = rho0*dx*dx;
    std::vector<particle> wall;
    for (label k = -3; k <= 3; ++k)
    {
        wall.push_back({point(k*dx, 0, 0), Zero, rho0, m});
    }
    const point rf(0.002, 0.009, 0);
    const vector vf(0.3, -0.5, 0);
    smallSystem s("xsphEpsilon 0;", {{rf, vf, rho0, m}}, wall);
    sphRates rates;
    sphStep::computeRates(s(), rates);

    const sphParticles& B = s().boundary;
    const scalar support = s().kernel->support();
    label reached = 0, unreached = 0;
    scalar fluidRate = 0;
    forAll(B.r, b)
    {
        // drho_b/dt = sum_j m_j v_bj . grad_b W_bj with v_bj = -v_j
        const scalar expected = m*((-vf) & gradW(s().kernel(), B.r[b], rf));
        INFO("boundary particle " << b << " at x = " << B.r[b].x());
        CHECK(rates.drhodtBoundary[b] == Approx(expected).epsilon(1e-12).margin(1e-300));
        if (mag(B.r[b] - rf) < support)
        {
            ++reached;
            // Approaching: the wall particle gets denser
            if (((-vf) & (B.r[b] - rf)) < 0) CHECK(rates.drhodtBoundary[b] > 0);
        }
        else
        {
            ++unreached;
            CHECK(rates.drhodtBoundary[b] == 0);
        }
        // The fluid particle's continuity term of this wall particle
        fluidRate += m*(vf & gradW(s().kernel(), rf, B.r[b]));
    }
    CHECK(reached >= 3);
    CHECK(unreached >= 2);
    CHECK
    (
        rates.drhodtFluid[0]
     == Approx(fluidRate).epsilon(sphTest::pairTolerance)
    );
    CHECK(rates.drhodtFluid[0] > 0);

    // A wall at rest next to fluid at rest: no density change
    smallSystem still("xsphEpsilon 0;", {{rf, Zero, rho0, m}}, wall);
    sphRates r0;
    sphStep::computeRates(still(), r0);
    CHECK(max(mag(r0.drhodtBoundary)) == 0);
}


TEST_CASE("shifting: -A h |u| grad C inside, none at the free surface, none next to a wall when off", "[shifting]")
{
    // A 7 x 7 block of water at spacing dx, every particle moving at U,
    // the centre one displaced; a wall row one dx under the bottom row
    const scalar dx = 0.01, rho0 = 1000, m = rho0*dx*dx, A = 2;
    const vector U(0.4, -0.3, 0);
    std::vector<particle> fluid, wall;
    for (label iy = -3; iy <= 3; ++iy)
    {
        for (label ix = -3; ix <= 3; ++ix)
        {
            const point r = (ix == 0 && iy == 0)
              ? point(0.0023, 0.0011, 0) : point(ix*dx, iy*dx, 0);
            fluid.push_back({r, U, rho0*(1 + 0.001*(ix + 2*iy)), m});
        }
    }
    for (label ix = -6; ix <= 6; ++ix)
    {
        wall.push_back({point(ix*dx, -4*dx, 0), Zero, rho0, m});
    }
    const label centre = 24, bottom = 3, top = 45;

    for (const word nearWalls : {"on", "off"})
    {
        smallSystem s
        (
            "xsphEpsilon 0; shiftingCoefficient 2; shiftingNearWalls "
          + nearWalls + ";",
            fluid, wall
        );
        sphRates rates;
        sphStep::computeRates(s(), rates);
        const sphParticles& F = s().fluid;
        const sphParticles& B = s().boundary;
        const sphKernel& K = s().kernel();
        const scalar h = s().h;
        INFO("shiftingNearWalls " << nearWalls);

        // grad C_i and div r_i over fluid and boundary neighbours
        auto sums = [&](const label id, vector& gradC, scalar& divr, scalar& scale)
        {
            const point ri = F.r[byId(F, id)];
            gradC = Zero;
            divr = 0;
            scale = 0;
            for (const sphParticles* P : {&F, &B})
            {
                forAll(P->r, j)
                {
                    const vector g = gradW(K, ri, P->r[j]);
                    const scalar V = P->m[j]/P->rho[j];
                    gradC += V*g;
                    divr -= V*((ri - P->r[j]) & g);
                    scale += V*mag(g);
                }
            }
        };
        vector gradC;
        scalar divr, scale;

        // Inside: drifts down grad C, A h |u| grad C per unit time
        sums(centre, gradC, divr, scale);
        REQUIRE(divr > 0.75*2);
        REQUIRE(mag(gradC) > 0.03*scale);
        const vector shift = rates.drdt[byId(F, centre)] - U;
        for (label d = 0; d < 2; ++d)
        {
            CHECK
            (
                shift[d]
             == Approx(-A*h*mag(U)*gradC[d]).margin(1e-4*A*h*mag(U)*scale)
            );
        }
        CHECK((shift & gradC) < 0);

        // At the free surface (div r cut by the missing water): none
        sums(top, gradC, divr, scale);
        REQUIRE(divr < 0.75*2);
        CHECK(rates.drdt[byId(F, top)] == U);

        // Next to the wall: shifted with on, not with off
        sums(bottom, gradC, divr, scale);
        REQUIRE(divr > 0.75*2);
        REQUIRE(mag(gradC) > 1e-3*scale);
        const vector wallShift = rates.drdt[byId(F, bottom)] - U;
        if (nearWalls == "on")
        {
            for (label d = 0; d < 2; ++d)
            {
                CHECK
                (
                    wallShift[d]
                 == Approx(-A*h*mag(U)*gradC[d]).margin(1e-4*A*h*mag(U)*scale)
                );
            }
            CHECK(mag(wallShift) > 0);
        }
        else
        {
            CHECK(wallShift == vector::zero);
        }
    }
}


TEST_CASE("CFL time step against a hand computation", "[cfl]")
{
    const scalar rho0 = 1000, m = 0.1, c0 = 20, alpha = 0.1, CFL = 0.3;
    const point r1(0, 0, 0), r2(0.008, 0.003, 0);
    const std::string settings =
        "alpha 0.1; xsphEpsilon 0; CFL " + std::string(Foam::name(CFL)) + ";";

    // dt = CFL min(min_i sqrt(h/|a_i|), min_i h/(c_i + max_j |mu_ij|))
    auto expected = [&]
    (
        const scalar h, const sphKernel& K, const vector& g,
        const vector& v, scalar& dtF, scalar& dtV
    )
    {
        const vector v12 = 2*v, r12 = r1 - r2;
        const scalar mu = h*(v12 & r12)/(magSqr(r12) + 0.01*h*h);
        const scalar Pi = mu < 0 ? -alpha*c0*mu/rho0 : 0;
        const vector a1 = g - m*Pi*gradW(K, r1, r2);
        const vector a2 = g + m*Pi*gradW(K, r1, r2);
        dtF = min(std::sqrt(h/mag(a1)), std::sqrt(h/mag(a2)));
        dtV = h/(c0 + mag(mu));
        return CFL*min(dtF, dtV);
    };

    // Fast approaching pair under gravity: the viscous condition governs;
    // at rest under a huge gravity the force condition does
    const std::vector<std::pair<vector, vector>> cases
    {
        {vector(0, -9.81, 0), vector(3, 1, 0)},
        {vector(0, -9.81, 0), vector(0.2, 0, 0)},
        {vector(0, -2e6, 0), vector(0, 0, 0)},
    };
    label forceGoverns = 0, viscousGoverns = 0;
    for (const auto& c : cases)
    {
        smallSystem s
        (
            settings, {{r1, c.second, rho0, m}, {r2, -c.second, rho0, m}},
            {}, c.first, c0
        );
        sphRates rates;
        sphStep::computeRates(s(), rates);
        scalar dtF, dtV;
        const scalar dt =
            expected(s().h, s().kernel(), c.first, c.second, dtF, dtV);
        INFO("g " << c.first.y() << " v " << c.second.x() << " " << c.second.y());
        CHECK(rates.dtForce == Approx(dtF).epsilon(sphTest::pairTolerance));
        CHECK(rates.dtViscous == Approx(dtV).epsilon(sphTest::pairTolerance));
        CHECK
        (
            s().cflDeltaT(rates)
         == Approx(dt).epsilon(sphTest::pairTolerance)
        );
        (dtF < dtV ? forceGoverns : viscousGoverns) += 1;
    }
    CHECK(forceGoverns >= 1);
    CHECK(viscousGoverns >= 1);
}
