/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphDomainMask

Description
    Voxels of the seeding lattice (spacing dx, one voxel across the empty
    direction of a 2D case), each marked inside the mesh, outside it, or
    cut by its boundary; an outside voxel nearer an open patch than a
    wall is past the open patch. A fluid particle in an outside voxel, or
    beyond the lattice, has left the mesh (gone out if past an open patch,
    lost through a wall otherwise); the test is one look-up per particle.

\*---------------------------------------------------------------------------*/

#ifndef sphDomainMask_H
#define sphDomainMask_H

#include "point.H"
#include "labelVector.H"
#include "List.H"

namespace Foam
{

class sphDomainMask
{
public:

    enum state : char { OUTSIDE = 0, CUT = 1, INSIDE = 2, PAST_OPEN = 3 };

    //- Lower corner of the first voxel
    point origin;
    //- Voxel size in each direction
    vector spacing;
    //- Voxels in each direction
    labelVector n;
    //- State of each voxel, x fastest
    List<char> states;

    label size() const { return n.x()*n.y()*n.z(); }

    label index(const label i, const label j, const label k) const
    {
        return i + n.x()*(j + n.y()*k);
    }

    //- Centre of voxel (i, j, k)
    point centre(const label i, const label j, const label k) const
    {
        return point
        (
            origin.x() + (i + 0.5)*spacing.x(),
            origin.y() + (j + 0.5)*spacing.y(),
            origin.z() + (k + 0.5)*spacing.z()
        );
    }

    //- Centre of voxel idx
    point centre(const label idx) const
    {
        return centre(idx % n.x(), (idx/n.x()) % n.y(), idx/(n.x()*n.y()));
    }

    //- The state of p's voxel; OUTSIDE beyond the lattice
    state at(const point& p) const
    {
        label ijk[3];
        for (direction d = 0; d < 3; ++d)
        {
            const scalar s = (p[d] - origin[d])/spacing[d];
            if (!(s >= 0 && s < n[d]))
            {
                return OUTSIDE;
            }
            ijk[d] = label(s);
        }
        return state(states[index(ijk[0], ijk[1], ijk[2])]);
    }

    //- Whether p lies beyond the lattice or in an outside voxel
    bool outside(const point& p) const
    {
        const state s = at(p);
        return s == OUTSIDE || s == PAST_OPEN;
    }
};

} // End namespace Foam

#endif
