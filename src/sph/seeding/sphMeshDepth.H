/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    sphMeshDepth(mesh): the thickness of a 2D mesh along its empty
    direction (1 in 3D). A 2D case's particles carry their mass per metre of
    depth: their sums times this are OpenFOAM's integrals over the mesh
    (interFoam's forces, volumes and fluxes are on the mesh's thickness).

\*---------------------------------------------------------------------------*/

#ifndef sphMeshDepth_H
#define sphMeshDepth_H

#include "fvMesh.H"

namespace Foam
{

inline scalar sphMeshDepth(const fvMesh& mesh)
{
    const boundBox& bb = mesh.bounds();
    const Vector<label>& solD = mesh.solutionD();
    for (direction d = 0; d < 3; ++d)
    {
        if (solD[d] == -1) return bb.max()[d] - bb.min()[d];
    }
    return 1;
}

} // End namespace Foam

#endif
