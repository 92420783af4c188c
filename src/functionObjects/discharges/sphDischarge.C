/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphDischarge.H"
#include "sphSampling.H"
#include "sphMeshDepth.H"
#include "fromEveryRank.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphDischarge, 0);
    addToRunTimeSelectionTable(functionObject, sphDischarge, dictionary);
}
}


Foam::functionObjects::sphDischarge::sphDischarge
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    dischargeBase(name, runTime, dict),
    thickness_(dict.getOrDefault<scalar>("thickness", 0)),
    warned_(false)
{
    if (thickness_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'thickness' is " << thickness_ << ": allowed is a"
            << " slab thickness > 0 [m], or 0 for one kernel support"
            << exit(FatalIOError);
    }
    gatherFaces();
}


void Foam::functionObjects::sphDischarge::gatherFaces()
{
    // The particles are decomposed otherwise than the mesh: each rank
    // searches every rank's faces of the patch
    for (const label patchi : patches_)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        const List<faceList> faces(perRank(faceList(pp.localFaces())));
        const List<pointField> points(perRank(pointField(pp.localPoints())));
        allFaces* all = new allFaces;
        label nFaces = 0;
        for (const faceList& f : faces) nFaces += f.size();
        all->faces.setSize(nFaces);
        all->points = ListListOps::combine<pointField>
        (
            points, accessOp<pointField>()
        );
        label n = 0;
        label offset = 0;
        forAll(faces, rank)
        {
            for (const face& f : faces[rank])
            {
                face& g = all->faces[n++];
                g = f;
                forAll(g, i) g[i] += offset;
            }
            offset += points[rank].size();
        }
        all->patch.reset(new primitiveFacePatch(all->faces, all->points));
        all->normals = all->patch->faceNormals();
        treeBoundBox bb(all->points);
        bb.inflate(1e-6);
        all->tree.reset
        (
            new indexedOctree<treeDataPrimitivePatch<primitiveFacePatch>>
            (
                treeDataPrimitivePatch<primitiveFacePatch>
                (
                    false, all->patch(), 1e-6
                ),
                bb, 8, 10, 3.0
            )
        );
        faces_.append(all);
    }
}


bool Foam::functionObjects::sphDischarge::measure(scalarField& Q)
{
    const sphSystem* s = sphSampling::find(mesh_, *this, warned_);
    if (!s)
    {
        return false;
    }
    const sphParticles& F = s->fluid;
    const scalar delta = thickness_ > 0 ? thickness_ : s->kernel->support();
    const scalar d = sphMeshDepth(mesh_);
    scalarField q(F.size());
    scalarField qs(F.size());
    forAll(patches_, k)
    {
        const allFaces& all = faces_[k];
        const label n = F.size();
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            q[i] = 0;
            qs[i] = 0;
            if (F.halo[i] || all.faces.empty())
            {
                continue;
            }
            const pointIndexHit hit =
                all.tree->findNearest(F.r[i], sqr(delta));
            if (!hit.hit())
            {
                continue;
            }
            // In the slab, its foot on the face (not beside its edge)
            const vector& nf = all.normals[hit.index()];
            const vector v = hit.hitPoint() - F.r[i];
            const scalar dist = v & nf;
            if (dist > 0 && dist < delta && mag(v - dist*nf) < 1e-6*delta)
            {
                q[i] = F.m[i]/F.rho[i]*(F.u[i] & nf);
                qs[i] = q[i]*dist;
            }
        }
        // The flux q(s) through the plane at s from the patch, linear in s
        // over the slab: its mean M0 and first moment M1 give q at s = 0
        const scalar M0 = sphSampling::sumByCell(s->fluidCells, F, q)/delta;
        const scalar M1 = sphSampling::sumByCell(s->fluidCells, F, qs)/delta;
        Q[k] = d*(4*M0 - 6*M1/delta);
    }
    return true;
}
