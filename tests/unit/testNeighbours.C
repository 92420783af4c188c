/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/
// The cell-linked list finds exactly the neighbours a brute-force search
// finds, on random particle sets in 2D and 3D, with cells of the support's
// size and with the pair loop's narrow cells in x; the ranges cut to the
// support's extent keep every neighbour and hold fewer candidates.
#include <catch2/catch.hpp>
#include "cellLinkedList.H"
#include "Random.H"
#include <map>
#include <set>

using namespace Foam;

namespace
{

//- n particles spread at random over the box lo-hi, at rest, ids 0..n-1
sphParticles randomParticles
(
    const label n,
    const point& lo,
    const point& hi,
    const label seed
)
{
    Random rnd(seed);
    sphParticles p;
    p.setSize(n);
    forAll(p.r, i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            p.r[i][d] = lo[d] + (hi[d] - lo[d])*rnd.sample01<scalar>();
        }
        p.u[i] = p.uPrev[i] = Zero;
        p.rho[i] = p.rhoPrev[i] = p.m[i] = 1;
        p.id[i] = i;
    }
    return p;
}

}

TEST_CASE("cell-linked list neighbours equal brute force", "[neighbours]")
{
    // Candidates of the support-size cells' ranges, by dimension
    std::map<label, label> wideCandidates;
    for (const label nDims : {2, 3})
    for (const label xDivisions : {1, 4})
    {
        const label n = 3000;
        const scalar support = 0.07;
        const point lo(-0.1, 0.2, 0);
        const point hi(0.5, 0.55, nDims == 3 ? 0.3 : 0);
        sphParticles p(randomParticles(n, lo, hi, 17 + nDims));
        const pointField original(p.r);

        cellLinkedList cells(boundBox(lo, hi), support, xDivisions);
        cells.build(p);

        // Sorted by cell, by id within a cell, and still the same particles
        for (label i = 1; i < n; ++i)
        {
            REQUIRE(p.cell[i - 1] <= p.cell[i]);
            if (p.cell[i - 1] == p.cell[i])
            {
                REQUIRE(p.id[i - 1] < p.id[i]);
            }
        }

        // The order does not depend on the order before (what ranks with
        // different histories rely on): reversed, the same order again
        {
            sphParticles q(p);
            labelList reversed(n);
            forAll(reversed, i)
            {
                reversed[i] = n - 1 - i;
            }
            q.reorder(reversed);
            cells.build(q);
            REQUIRE(q.id == p.id);
        }

        label pairs = 0;
        label candidates = 0, candidatesNear = 0;
        for (label i = 0; i < n; ++i)
        {
            REQUIRE(p.r[i] == original[p.id[i]]);

            std::set<label> fromCells, brute, near;
            cells.forNeighbours
            (
                p.cell[i],
                [&](const label j)
                {
                    if (j != i && mag(p.r[i] - p.r[j]) < support)
                    {
                        fromCells.insert(p.id[j]);
                    }
                }
            );
            for (label j = 0; j < n; ++j)
            {
                if (j != i && mag(p.r[i] - p.r[j]) < support)
                {
                    brute.insert(p.id[j]);
                }
            }
            cells.forNeighbourRanges
            (
                p.cell[i],
                [&](const label jBegin, const label jEnd)
                {
                    candidates += jEnd - jBegin;
                }
            );
            cells.forNeighbourRangesNear
            (
                p.cell[i], p.r[i], support,
                [&](const label jBegin, const label jEnd)
                {
                    candidatesNear += jEnd - jBegin;
                    for (label j = jBegin; j < jEnd; ++j)
                    {
                        if (j != i && mag(p.r[i] - p.r[j]) < support)
                        {
                            near.insert(p.id[j]);
                        }
                    }
                }
            );
            pairs += brute.size();
            if (fromCells != brute || near != brute)
            {
                FAIL("particle " << p.id[i] << " in " << nDims
                    << "D, " << xDivisions << " cells per support in x:"
                    << " cell list finds " << fromCells.size()
                    << " neighbours, its cut ranges " << near.size()
                    << ", brute force " << brute.size());
            }
        }
        INFO(nDims << "D, " << xDivisions << " cells per support in x: "
            << pairs << " neighbour pairs, " << candidates << " candidates, "
            << candidatesNear << " in the cut ranges");
        CHECK(pairs > 10*n);
        CHECK(candidatesNear <= candidates);
        if (xDivisions == 1)
        {
            wideCandidates[nDims] = candidates;
        }
        else
        {
            // The narrow cells' cut ranges against the ranges of cells of
            // the support's size (the pair loop before): about 0.65 of
            // them in 2D and 0.54 in 3D for uniformly spread particles
            const scalar most = nDims == 2 ? 0.75 : 0.62;
            CHECK(candidatesNear < most*wideCandidates[nDims]);
        }
    }
}


// A grid grown round the box of the particles (as for moving walls), its
// cells anchored at the box's corner, visits the same ranges of the same
// particles in the same order as the grid over the box alone; and a grid
// that does not hold every particle still finds every neighbour (those
// beyond it are clamped into its edge cells).
TEST_CASE("cell-linked list anchored and grown, and beyond its box", "[neighbours]")
{
    for (const label nDims : {2, 3})
    for (const label xDivisions : {1, 4})
    {
        const label n = 2000;
        const scalar support = 0.07;
        const point lo(-0.1, 0.2, 0);
        const point hi(0.5, 0.55, nDims == 3 ? 0.3 : 0);
        sphParticles p(randomParticles(n, lo, hi, 5 + nDims + xDivisions));
        sphParticles q(p);

        cellLinkedList cells(boundBox(lo, hi), support, xDivisions);
        const point grownLo(lo - vector(0.31, 0.23, nDims == 3 ? 0.17 : 0));
        const point grownHi(hi + vector(0.4, 0.12, nDims == 3 ? 0.2 : 0));
        cellLinkedList grown
        (
            boundBox(grownLo, grownHi), support, xDivisions, &lo
        );
        cells.build(p);
        grown.build(q);
        REQUIRE(grown.nCells().x() > cells.nCells().x());
        REQUIRE(q.id == p.id);
        REQUIRE(grown.origin() == cells.origin());

        const auto ranges = [&]
        (
            const cellLinkedList& c, const sphParticles& s, const label i
        )
        {
            DynamicList<label> out;
            const auto keep = [&](const label jBegin, const label jEnd)
            {
                if (jEnd > jBegin)
                {
                    out.append(jBegin);
                    out.append(jEnd);
                }
            };
            c.forNeighbourRangesNear(s.cell[i], s.r[i], support, keep);
            out.append(-1);
            c.forNeighbourRanges(s.cell[i], keep);
            return labelList(std::move(out));
        };
        label differ = 0;
        for (label i = 0; i < n; ++i)
        {
            differ += (ranges(cells, p, i) != ranges(grown, q, i));
        }
        CHECK(differ == 0);

        // The box's own grid over half of it: the rest is beyond
        const point mid(0.5*(lo + hi));
        cellLinkedList half
        (
            boundBox(lo, point(mid.x(), mid.y(), hi.z())), support,
            xDivisions
        );
        sphParticles h(p);
        half.build(h);
        label missed = 0;
        for (label i = 0; i < n; ++i)
        {
            std::set<label> found, brute;
            half.forNeighbourRangesNear
            (
                h.cell[i], h.r[i], support,
                [&](const label jBegin, const label jEnd)
                {
                    for (label j = jBegin; j < jEnd; ++j)
                    {
                        if (j != i && mag(h.r[i] - h.r[j]) < support)
                        {
                            found.insert(h.id[j]);
                        }
                    }
                }
            );
            for (label j = 0; j < n; ++j)
            {
                if (j != i && mag(h.r[i] - h.r[j]) < support)
                {
                    brute.insert(h.id[j]);
                }
            }
            missed += (found != brute);
        }
        INFO(nDims << "D, " << xDivisions << " cells per support in x");
        CHECK(missed == 0);
    }
}
