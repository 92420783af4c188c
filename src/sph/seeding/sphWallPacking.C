/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWallPacking.H"
#include "sphParticles.H"
#include "cellLinkedList.H"
#include "indexedOctree.H"
#include "treeDataPoint.H"
#include "Map.H"


namespace Foam
{
namespace
{

//- Visit the lattice points of M within the support (support2 its
//  square; reachOf the lattice points it reaches along each direction) of
//  lattice point idx
template<class Visit>
void forLatticeNeighbours
(
    const sphDomainMask& M,
    const label reachOf[3],
    const scalar support2,
    const label idx,
    Visit&& visit
)
{
    const label ijk[3] =
        { idx % M.n.x(), (idx/M.n.x()) % M.n.y(), idx/(M.n.x()*M.n.y()) };
    label lo[3], hi[3];
    for (direction d = 0; d < 3; ++d)
    {
        lo[d] = max(label(0), ijk[d] - reachOf[d]);
        hi[d] = min(M.n[d] - 1, ijk[d] + reachOf[d]);
    }
    const point c = M.centre(idx);
    for (label k = lo[2]; k <= hi[2]; ++k)
    for (label j = lo[1]; j <= hi[1]; ++j)
    for (label i = lo[0]; i <= hi[0]; ++i)
    {
        const label nb = M.index(i, j, k);
        if (nb != idx && magSqr(M.centre(nb) - c) < support2)
        {
            visit(nb);
        }
    }
}


//- The water to move (role 1): within two supports of a surface particle
//  (one leaves a seam of dislocations where the packing meets the
//  lattice, which creeps for seconds on a curved wall) and away from the
//  free surface; the box around it
template<class Neighbours>
void selectMoved
(
    const sphSeeding& S,
    const indexedOctree<treeDataPoint>& surfaceTree,
    const scalar support,
    Neighbours&& forNeighbours,
    List<char>& role,
    DynamicList<label>& moved,
    boundBox& movedBox
)
{
    // Moved: water within two supports of a surface particle (one leaves
    // a seam of dislocations where the packing meets the lattice, which
    // creeps for seconds on a curved wall) and away from the free
    // surface. 1: moved, 2: a fixed neighbour of a moved one
    role = S.water;
    role = char(0);
    forAll(S.water, idx)
    {
        if
        (
            !S.water[idx]
         || !surfaceTree.findNearest(S.mask.centre(idx), sqr(2*support)).hit()
        )
        {
            continue;
        }
        bool nearAir = false;
        forNeighbours
        (
            idx,
            [&](const label nb)
            {
                nearAir = nearAir || (S.latticeRank[nb] >= 0 && !S.water[nb]);
            }
        );
        if (!nearAir)
        {
            role[idx] = 1;
            moved.append(idx);
            movedBox.add(S.mask.centre(idx));
        }
    }
}


//- The particles of the packing: the moved water, the fixed water, and
//  the boundary particles in box, each with its id
sphParticles takingPart
(
    const sphSeeding& S,
    const labelUList& moved,
    const labelUList& fixedWater,
    const boundBox& box
)
{
    DynamicList<label> walls;
    forAll(S.boundaryPoints, i)
    {
        if (box.contains(S.boundaryPoints[i]))
        {
            walls.append(i);
        }
    }
    sphParticles P;
    P.setSize(moved.size() + fixedWater.size() + walls.size());
    label n = 0;
    for (const label idx : moved)
    {
        P.r[n] = S.mask.centre(idx);
        P.id[n++] = idx;
    }
    for (const label idx : fixedWater)
    {
        P.r[n] = S.mask.centre(idx);
        P.id[n++] = idx;
    }
    for (const label i : walls)
    {
        P.r[n] = S.boundaryPoints[i];
        P.id[n++] = S.boundaryIds[i];
    }
    return P;
}


//- The relaxation of the moving particles of P (moves(i)) down the
//  gradient of the kernel sum, nIterations steps of at most maxStep; the
//  largest h |grad C| of the first step and of the last
template<class Moves>
void relax
(
    sphParticles& P,
    Moves&& moves,
    const sphKernel& kernel,
    const boundBox& box,
    const scalar V,
    const scalar D,
    const scalar maxStep,
    const label nIterations,
    scalar& firstResidual,
    scalar& residual
)
{
    const scalar support = kernel.support();
    cellLinkedList cells(box, support);
    vectorField step(P.size());
    firstResidual = 0;
    residual = 0;
    for (label iter = 0; iter < nIterations; ++iter)
    {
        cells.build(P);
        residual = 0;
        forAll(P.r, i)
        {
            step[i] = Zero;
            if (!moves(i))
            {
                continue;
            }
            vector gradC(Zero);
            cells.forNeighbours
            (
                P.cell[i],
                [&](const label j)
                {
                    const vector rij = P.r[i] - P.r[j];
                    const scalar r = mag(rij);
                    if (j != i && r < support && r > 0)
                    {
                        gradC += V*kernel.dWdr(r)/r*rij;
                    }
                }
            );
            residual = max(residual, kernel.h()*mag(gradC));
            step[i] = -D*gradC;
            const scalar len = mag(step[i]);
            if (len > maxStep)
            {
                step[i] *= maxStep/len;
            }
        }
        if (iter == 0)
        {
            firstResidual = residual;
        }
        P.r += step;
    }
}

} // End anonymous namespace
} // End namespace Foam


void Foam::sphWallPacking::pack
(
    sphSeeding& S,
    const sphKernel& kernel,
    const scalar dx
)
{
    const sphDomainMask& M = S.mask;
    const label nLattice = M.size();

    // The surface particles are numbered after the lattice points
    DynamicList<point> surface;
    forAll(S.boundaryIds, i)
    {
        if (S.boundaryIds[i] >= nLattice)
        {
            surface.append(S.boundaryPoints[i]);
        }
    }
    if (surface.empty() || S.water.empty())
    {
        return;
    }
    const pointField surfacePoints(std::move(surface));
    treeBoundBox surfaceBox(surfacePoints);
    surfaceBox.min() -= vector::uniform(dx);
    surfaceBox.max() += vector::uniform(dx);
    const indexedOctree<treeDataPoint> surfaceTree
    (
        treeDataPoint(surfacePoints), surfaceBox, 8, 10, 3.0
    );

    const scalar support = kernel.support();
    const scalar support2 = sqr(support);
    const label reach = label(std::ceil(support/dx));
    label reachOf[3];
    for (direction d = 0; d < 3; ++d)
    {
        reachOf[d] = label(d) == S.emptyDir ? 0 : reach;
    }
    auto forNeighbours = [&](const label idx, auto&& visit)
    {
        forLatticeNeighbours(M, reachOf, support2, idx, visit);
    };

    // Moved (role 1): the water next to the surface particles; fixed
    // (role 2): the water next to the moved
    List<char> role;
    DynamicList<label> moved;
    boundBox movedBox;
    selectMoved
    (
        S, surfaceTree, support, forNeighbours, role, moved, movedBox
    );
    if (returnReduce(moved.empty(), andOp<bool>()))
    {
        return;
    }
    DynamicList<label> fixedWater;
    for (const label idx : moved)
    {
        forNeighbours
        (
            idx,
            [&](const label nb)
            {
                if (S.water[nb] && role[nb] == 0)
                {
                    role[nb] = 2;
                    fixedWater.append(nb);
                }
            }
        );
    }

    // The particles that take part: moved and fixed water, and the
    // boundary particles within the support of the moved ones
    boundBox box(movedBox);
    box.min() -= vector::uniform(1.01*support);
    box.max() += vector::uniform(1.01*support);
    sphParticles P(takingPart(S, moved, fixedWater, box));
    auto moves = [&](const label i)
    {
        return P.id[i] < nLattice && role[P.id[i]] == 1;
    };

    const scalar V = std::pow(dx, S.nDims);
    const scalar D = 0.25*sqr(kernel.h());
    const scalar maxStep = 0.05*dx;
    scalar firstResidual = 0;
    scalar residual = 0;
    relax
    (
        P, moves, kernel, box, V, D, maxStep, nIterations,
        firstResidual, residual
    );

    // A relaxation that made the packing worse (walls whose layers leave
    // the kernel sum low behind them draw the water in, and through) is
    // not taken: the lattice stays as it was seeded
    if (residual > firstResidual)
    {
        WarningInFunction
            << "Packing the " << moved.size() << " fluid particles next to"
            << " inclined or curved walls made h |grad C| grow from "
            << firstResidual << " to " << residual << " in " << nIterations
            << " steps: the particles keep their lattice places" << endl;
        return;
    }

    // This rank's fluid points take their packed positions
    Map<point> packed(2*moved.size());
    scalar largestMove = 0;
    forAll(P.r, i)
    {
        if (moves(i))
        {
            packed.insert(P.id[i], P.r[i]);
            largestMove = max(largestMove, mag(P.r[i] - M.centre(P.id[i])));
        }
    }
    forAll(S.fluidIds, i)
    {
        const auto iter = packed.cfind(S.fluidIds[i]);
        if (iter.found())
        {
            S.fluidPoints[i] = iter.val();
        }
    }

    Info<< "Packed " << moved.size() << " fluid particles next to inclined"
        << " or curved walls (" << nIterations << " steps): h |grad C| from "
        << firstResidual << " to " << residual << " at most, moved by up to "
        << largestMove/dx << " dx" << endl;
}
