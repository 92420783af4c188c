/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

// Known answers of the density diffusion terms and the laminar viscosity:
// the pair loop's rates against the formulas of docs/method.md (sections
// 3a and 6a) summed by hand in double over the same particles, and the
// laminar viscosity against the divergence of a shear flow's exact stress.

#include <catch2/catch.hpp>
#include "sphTestSystems.H"
#include "sphInteraction.H"
#include "mathematicalConstants.H"

using namespace Foam;

namespace
{

const scalar dx = 0.01;
const scalar rho0 = 1000;
const scalar c0 = 20;

//- A 2D fluid lattice of n x n particles (jittered), no walls, with the
//  given settings (and transport properties for the laminar viscosity)
struct fluidSystem
{
    dictionary dict;
    dictionary transport;
    autoPtr<sphParameters> params;
    autoPtr<sphSystem> system;

    fluidSystem
    (
        const std::string& settings,
        sphParticles&& fluid,
        const label n,
        const vector& g = Zero,
        const std::string& transportText = "nu 1e-3;"
    )
    :
        dict(sphTest::settings(string("dx 0.01; " + settings))),
        transport(sphTest::parse(transportText))
    {
        params.reset(new sphParameters(dict, &transport));
        system.reset
        (
            new sphSystem
            (
                params(), 2, g, c0, sphTest::latticeBox(2, n, dx),
                std::move(fluid), sphParticles()
            )
        );
        sphStep::start(system());
        sphStep::prepare(system());
    }

    sphSystem& operator()() { return system(); }
};


//- The largest |a_i - b_i| and the largest |b_i|
template<class Field>
std::pair<scalar, scalar> worst(const Field& a, const Field& b)
{
    scalar diff = 0, size = 0;
    forAll(a, i)
    {
        diff = max(diff, mag(a[i] - b[i]));
        size = max(size, mag(b[i]));
    }
    return {diff, size};
}

}


TEST_CASE("molteni and fourtakas density diffusion take their formulas' values at every particle", "[diffusion]")
{
    // A density field that is neither uniform nor hydrostatic: hydrostatic
    // under g plus a wave of 0.5 %; the particles at rest, so that the
    // continuity term is zero and the rate is the diffusion alone
    const label n = 16;
    const scalar L = n*dx;
    const vector g(0, -9.81, 0);
    auto field = [&](sphParticles&& p, const taitEquationOfState& eos)
    {
        forAll(p.r, i)
        {
            const point& r = p.r[i];
            p.rho[i] =
                eos.rho(rho0*mag(g)*(L - r.y()))
              + 5*std::sin(constant::mathematical::twoPi*r.x()/L)
               *std::cos(constant::mathematical::twoPi*r.y()/L);
            p.rhoPrev[i] = p.rho[i];
        }
        return std::move(p);
    };

    List<scalarField> rate(3);
    const wordList models({"none", "molteni", "fourtakas"});
    autoPtr<fluidSystem> kept;
    forAll(models, k)
    {
        const dictionary probe(sphTest::settings("dx 0.01;"));
        const sphParameters probeParams(probe);
        const taitEquationOfState eos(rho0, c0, probeParams.gamma);
        autoPtr<fluidSystem> s
        (
            new fluidSystem
            (
                "densityDiffusion " + models[k] + "; delta 0.1;",
                field(sphTest::lattice(2, n, dx, rho0, 0.3), eos), n, g
            )
        );
        sphRates rates;
        sphStep::computeRates((*s)(), rates);
        rate[k] = rates.drhodtFluid;
        kept = std::move(s);
    }
    CHECK(max(mag(rate[0])) == 0);

    // By hand, over the (sorted) particles of the last system: the same
    // particles in every one of the three
    const sphSystem& s = (*kept)();
    const sphParticles& F = s.fluid;
    const sphKernel& K = s.kernel();
    const scalar h = s.h;
    const scalar eta2 = 0.01*h*h;
    const scalar coef = 2*0.1*h*c0;
    const scalar B = s.eos.B();
    const scalar gamma = s.eos.gamma();
    scalarField molteni(F.size(), Zero), fourtakas(F.size(), Zero);
    forAll(F.r, i)
    {
        const scalar pi = s.eos.p(F.rho[i]);
        forAll(F.r, j)
        {
            const vector rij = F.r[i] - F.r[j];
            const scalar r = mag(rij);
            if (j == i || r >= K.support())
            {
                continue;
            }
            // r_ji . grad_i W_ij = -r dW/dr >= 0
            const scalar w =
                coef*(-r*K.dWdr(r))/(r*r + eta2)*(F.m[j]/F.rho[j]);
            const scalar x = rho0*(g & (F.r[j] - F.r[i]))/(B + pi);
            const scalar rhoH = F.rho[i]*(std::pow(1 + x, 1/gamma) - 1);
            molteni[i] += w*(F.rho[j] - F.rho[i]);
            fourtakas[i] += w*(F.rho[j] - F.rho[i] - rhoH);
        }
    }
    for (const label k : {1, 2})
    {
        const scalarField& byHand = k == 1 ? molteni : fourtakas;
        const scalarField D(rate[k] - rate[0]);
        const std::pair<scalar, scalar> e = worst(D, byHand);
        INFO(models[k] << ": largest |D - formula| " << e.first
             << ", largest |D| " << e.second);
        CHECK(e.second > 1);
        CHECK(e.first <= sphTest::pairTolerance*e.second);
    }
    // They differ by the hydrostatic part, which fourtakas takes out
    CHECK(max(mag(molteni - fourtakas)) > 0.1*max(mag(molteni)));
}


TEST_CASE("laminar viscosity: Morris' term at every particle, and a shear flow's stress divergence", "[viscosity]")
{
    // At rho0 the pressures are zero: the momentum rate is the viscous term
    const label n = 20;
    const scalar nu = 1e-3;
    {
        sphParticles P(sphTest::lattice(2, n, dx, rho0, 0.3, 0.2));
        P.rho = rho0;
        P.rhoPrev = rho0;
        fluidSystem s("viscosity laminar; xsphEpsilon 0;", std::move(P), n);
        sphRates rates;
        sphStep::computeRates(s(), rates);

        const sphParticles& F = s().fluid;
        const sphKernel& K = s().kernel();
        const scalar eta2 = 0.01*sqr(s().h);
        vectorField byHand(F.size(), Zero);
        forAll(F.r, i)
        {
            forAll(F.r, j)
            {
                const vector rij = F.r[i] - F.r[j];
                const scalar r = mag(rij);
                if (j == i || r >= K.support())
                {
                    continue;
                }
                byHand[i] +=
                    F.m[j]*4*nu*(r*K.dWdr(r))
                   /((F.rho[i] + F.rho[j])*(r*r + eta2))*(F.u[i] - F.u[j]);
            }
        }
        const std::pair<scalar, scalar> e = worst(rates.dudt, byHand);
        INFO("largest |dudt - formula| " << e.first << ", largest " << e.second);
        CHECK(e.second > 0);
        CHECK(e.first <= sphTest::pairTolerance*e.second);
    }

    // u = (A y^2, 0) on the lattice: the stress rho nu du/dy = 2 rho nu A y
    // has the divergence 2 rho nu A, so dudt = (2 nu A, 0) where the
    // support lies inside the water (within 3 %: Morris' term on the
    // lattice reads 1.98 % off with the Wendland kernel, h = 1.41 dx); a
    // linear shear u = (S y, 0), whose stress is uniform, gives none
    const scalar A = 50, S = 3;
    for (const bool quadratic : {true, false})
    {
        fluidSystem s
        (
            "viscosity laminar; xsphEpsilon 0;",
            sphTest::lattice(2, n, dx, rho0, 0, 0), n
        );
        sphParticles& F = s().fluid;
        forAll(F.r, i)
        {
            const scalar y = F.r[i].y();
            F.u[i] = vector(quadratic ? A*y*y : S*y, 0, 0);
            F.uPrev[i] = F.u[i];
        }
        sphStep::prepare(s());
        sphRates rates;
        sphStep::computeRates(s(), rates);
        const scalar supp = s().kernel->support();
        const scalar exact = quadratic ? 2*nu*A : 0;
        const scalar scale = 2*nu*A;
        label inside = 0;
        scalar worstErr = 0;
        forAll(F.r, i)
        {
            const point& r = F.r[i];
            if
            (
                min(min(r.x(), n*dx - r.x()), min(r.y(), n*dx - r.y()))
              <= supp
            )
            {
                continue;
            }
            ++inside;
            worstErr = max(worstErr, mag(rates.dudt[i] - vector(exact, 0, 0)));
        }
        INFO((quadratic ? "quadratic" : "linear") << " shear: " << inside
             << " particles, largest |dudt - exact| " << worstErr
             << " against 2 nu A = " << scale);
        CHECK(inside > 20);
        CHECK(worstErr <= 0.03*scale);
    }
}
