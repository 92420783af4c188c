/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphWallPressure.H"
#include "DynamicList.H"


bool Foam::sphWallPressure::atWall
(
    const sphSystem& s,
    const point& x,
    scalar& p
)
{
    const sphParticles& B = s.boundary;
    if (B.size() == 0 || B.wallPoint.size() != B.size())
    {
        return false;
    }
    const scalar dx = s.params.dx;
    // A 2D case's particles and points may sit at different depths
    auto inPlane = [&](vector v)
    {
        if (s.emptyDir >= 0) v[s.emptyDir] = 0;
        return v;
    };
    const label celli = s.boundaryCells.cellIndex(x);

    // The nearest boundary particle (the first in particle order on a tie)
    label nearest = -1;
    scalar best = GREAT;
    s.boundaryCells.forNeighbours
    (
        celli,
        [&](const label j)
        {
            const scalar d2 = magSqr(inPlane(B.r[j] - x));
            if (d2 < best)
            {
                best = d2;
                nearest = j;
            }
        }
    );
    if (nearest < 0)
    {
        return false;
    }
    const vector offset = inPlane(B.r[nearest] - B.wallPoint[nearest]);
    if (mag(offset) < SMALL*dx)
    {
        return false;
    }
    const vector n = offset/mag(offset);
    const point& wall = B.wallPoint[nearest];
    if (mag(inPlane(x - wall) & n) > 0.5*dx)
    {
        return false;
    }

    // The columns behind this wall around x
    DynamicList<label> behind;
    DynamicList<scalar> weight;
    scalar area = 0;
    const scalar cellArea = s.nDims == 3 ? dx*dx : dx;
    s.boundaryCells.forNeighbours
    (
        celli,
        [&](const label j)
        {
            const vector e = inPlane(B.r[j] - B.wallPoint[j]);
            const scalar depth = e & n;
            const vector toWall = inPlane(B.wallPoint[j] - x);
            const scalar w = 1 - mag(toWall - (toWall & n)*n)/dx;
            if
            (
                w > 0 && depth > 0.99*mag(e)
             && mag(inPlane(B.wallPoint[j] - wall) & n) < 0.5*dx
            )
            {
                behind.append(j);
                weight.append(w);
                if (depth < dx)
                {
                    area += w*cellArea;
                }
            }
        }
    );
    if (!(area > 0))
    {
        return false;
    }

    vectorField force;
    s.models.boundary->forces(s, behind, force);
    scalar sum = 0;
    forAll(behind, k)
    {
        sum += weight[k]*(force[k] & n);
    }
    p = sum/area;
    return true;
}
