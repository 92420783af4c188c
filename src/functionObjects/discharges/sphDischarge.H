/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphDischarge

Description
    The water's flow rate out through patches of an SPH run, as the mean
    over a slab of fluid inside each patch: Q = (1/delta) sum_j V_j u_j.n
    over the particles j (volume V_j = m_j/rho_j) within `thickness` delta
    (default one kernel support) of a face of the patch, their foot on the
    face, n the face's outward normal. The mean of the flux through the
    planes parallel to the patch within the slab, it needs no particle
    beyond the patch (where a kernel sum at the face would be cut in half).
    Summed by cell, the same bits on any number of ranks. See
    dischargeBase.

SourceFiles
    sphDischarge.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphDischarge_H
#define functionObjects_sphDischarge_H

#include "dischargeBase.H"
#include "primitiveFacePatch.H"
#include "indexedOctree.H"
#include "treeDataPrimitivePatch.H"

namespace Foam
{
namespace functionObjects
{

class sphDischarge
:
    public dischargeBase
{
    //- A patch's faces from every rank, and a search tree over them
    struct allFaces
    {
        faceList faces;
        pointField points;
        vectorField normals;
        autoPtr<primitiveFacePatch> patch;
        autoPtr<indexedOctree<treeDataPrimitivePatch<primitiveFacePatch>>>
            tree;
    };

    scalar thickness_;
    PtrList<allFaces> faces_;
    bool warned_;

    void gatherFaces();

protected:

    virtual bool measure(scalarField& Q);

public:

    TypeName("sphDischarge");

    sphDischarge
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );
};

} // End namespace functionObjects
} // End namespace Foam

#endif
