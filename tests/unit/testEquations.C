/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/
// Equation of state, momentum conservation, time integration, and the
// independence of the results from the number of threads.
#include <catch2/catch.hpp>
#include "sphTestSystems.H"
#include "taitEquationOfState.H"
#include <omp.h>

using namespace Foam;

TEST_CASE("Tait equation of state round trip and sound speed", "[eos]")
{
    for (const scalar gamma : {7.0, 1.4, 3.0})
    {
        const taitEquationOfState eos(1000, 30, gamma);
        for (scalar rho = 950; rho <= 1050; rho += 7.3)
        {
            INFO("gamma " << gamma << " rho " << rho);
            CHECK(eos.rho(eos.p(rho)) == Approx(rho).epsilon(1e-13));
            CHECK
            (
                eos.p(rho)
             == Approx(eos.B()*(std::pow(rho/1000, gamma) - 1)).epsilon(1e-12)
            );
            const scalar e = 1e-4;
            const scalar dpdrho = (eos.p(rho + e) - eos.p(rho - e))/(2*e);
            CHECK(sqr(eos.c(rho)) == Approx(dpdrho).epsilon(1e-7));
        }
        CHECK(eos.p(1000) == 0);
        CHECK(eos.c(1000) == Approx(30).epsilon(1e-14));
    }
}


namespace
{

//- Rates of a jittered 2D block with random velocities, no walls, no gravity
void blockRates(const word& momentum, const label nThreads, sphRates& rates)
{
    const dictionary dict
    (
        sphTest::settings("dx 0.01; alpha 0.1; momentum " + momentum + ";")
    );
    const sphParameters params(dict);
    sphSystem s
    (
        params, 2, Zero, 20, sphTest::latticeBox(2, 20, 0.01),
        sphTest::lattice(2, 20, 0.01, 1000, 0.3, 0.5), sphParticles()
    );
    sphStep::start(s);
    omp_set_num_threads(nThreads);
    sphStep::computeRates(s, rates);
    omp_set_num_threads(2);
    // Masses are equal: total momentum rate is m sum dudt
}

}


TEST_CASE("symmetric momentum conserves total momentum to round-off", "[momentum]")
{
    sphRates sym, asym;
    blockRates("symmetric", 2, sym);
    blockRates("asymmetric", 2, asym);

    const vector total = sum(sym.dudt);
    const scalar scale = sum(mag(sym.dudt));
    INFO("symmetric: |sum dudt| = " << mag(total) << " of " << scale);
    CHECK(mag(total) < sphTest::pairTolerance*scale);

    // The asymmetric form is not conservative: the test can tell them apart
    const scalar asymTotal = mag(sum(asym.dudt));
    INFO("asymmetric: |sum dudt| = " << asymTotal);
    CHECK(asymTotal > 1e-6*sum(mag(asym.dudt)));
}


TEST_CASE("rates are identical with 1 and 2 threads", "[threads]")
{
    sphRates one, two;
    blockRates("symmetric", 1, one);
    blockRates("symmetric", 2, two);
    bool same = one.dtForce == two.dtForce && one.dtViscous == two.dtViscous;
    forAll(one.dudt, i)
    {
        same = same && one.dudt[i] == two.dudt[i] && one.drdt[i] == two.drdt[i]
            && one.drhodtFluid[i] == two.drhodtFluid[i];
    }
    CHECK(same);
}


TEST_CASE("a lone particle falls as 0.5 g t^2 with Verlet and Euler steps", "[time]")
{
    const dictionary dict(sphTest::settings("dx 0.01; verletSteps 4;"));
    const sphParameters params(dict);
    const vector g(0, -9.81, 0);
    sphSystem s
    (
        params, 2, g, 10,
        boundBox(point(-1, -10, 0), point(1, 1, 0)),
        sphTest::lattice(2, 1, 0.01, 1000), sphParticles()
    );
    sphStep::start(s);
    const point r0 = s.fluid.r[0];
    const scalar dt = 1e-3;
    sphRates rates;
    label step = 0;
    for (; step < 100; ++step)
    {
        sphStep::prepare(s);
        sphStep::computeRates(s, rates);
        REQUIRE(sphTimeSchemes::verletStep(s, rates, dt, step % params.models.timeScheme.verletSteps == 0) == -1);
    }
    const scalar t = step*dt;
    CHECK(s.fluid.r[0].y() - r0.y() == Approx(0.5*g.y()*t*t).epsilon(1e-12));
    CHECK(s.fluid.u[0].y() == Approx(g.y()*t).epsilon(1e-12));
    CHECK(s.fluid.r[0].x() == r0.x());
}


TEST_CASE("settings out of range are errors naming the entry and the range", "[settings]")
{
    FatalIOError.throwExceptions();
    const std::vector<std::pair<std::string, std::string>> bad
    {
        {"dx -0.01;", "0 < dx"},
        {"dx 0.01; CFL 2;", "0 < CFL <= 1"},
        {"dx 0.01; gamma 0.5;", "1 <= gamma <= 10"},
        {"dx 0.01; alpha -1;", "0 <= alpha <= 1"},
        {"dx 0.01; xsphEpsilon 2;", "0 <= xsphEpsilon <= 1"},
        {"dx 0.01; verletSteps 0;", "1 <= verletSteps"},
        {"dx 0.01; densityFilterSteps 0;", "1 <= densityFilterSteps"},
        {"dx 0.01; densityFilter sharp;", "mls"},
        {"dx 0.01; densityDiffusion fast;", "fourtakas"},
        {"dx 0.01; boundary soft;", "mdbc"},
        {"dx 0.01; timeScheme rk4;", "symplectic"},
        {"dx 0.01; viscosity turbulent;", "laminar"},
        {"dx 0.01; viscosity laminar;", "transportProperties"},
        {"dx 0.01; delta 2;", "0 <= delta <= 1"},
        {"dx 0.01; momentum sideways;", "symmetric"},
        {"dx 0.01; CLF 0.2;", "Unknown entry 'CLF'"},
        {"kernel wendlandC2;", "Required entry 'dx'"},
        {"dx 0.01; densityRange (1.1 1.2);", "0 < min < 1 < max"},
    };
    for (const auto& entry : bad)
    {
        INFO(entry.first);
        const dictionary dict(sphTest::settings(entry.first));
        try
        {
            sphParameters params(dict);
            params.settings.checkUnknownEntries();
            FAIL("accepted: " << entry.first);
        }
        catch (const Foam::error& err)
        {
            CHECK(err.message().find(entry.second) != std::string::npos);
        }
    }
    FatalIOError.dontThrowExceptions();
}


TEST_CASE("advance reports the first particle that is not finite or out of the density band", "[time]")
{
    const dictionary dict(sphTest::settings("dx 0.01;"));
    const sphParameters params(dict);
    auto block = [&]()
    {
        autoPtr<sphSystem> s
        (
            new sphSystem
            (
                params, 2, vector(0, -9.81, 0), 20,
                sphTest::latticeBox(2, 6, 0.01),
                sphTest::lattice(2, 6, 0.01, 1000), sphParticles()
            )
        );
        sphStep::start(s());
        return s;
    };
    sphRates rates;
    sphStep::computeRates(block()(), rates);

    sphRates nan(rates);
    nan.dudt[7].x() = std::numeric_limits<scalar>::quiet_NaN();
    nan.dudt[9].y() = std::numeric_limits<scalar>::infinity();
    CHECK(sphTimeSchemes::verletStep(block()(), nan, 1e-4, true) == 7);

    sphRates dense(rates);
    dense.drhodtFluid[4] = 1e9;
    CHECK(sphTimeSchemes::verletStep(block()(), dense, 1e-4, true) == 4);

    CHECK(sphTimeSchemes::verletStep(block()(), rates, 1e-4, true) == -1);
}
