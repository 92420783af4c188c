/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphParticles.H"
#include "DynamicList.H"

namespace
{

template<class Type>
void reorderField(Foam::List<Type>& f, const Foam::labelUList& newToOld)
{
    if (f.empty())
    {
        return;
    }
    Foam::List<Type> old(std::move(f));
    const Foam::label n = newToOld.size();
    f.setSize(n);
    #pragma omp parallel for schedule(static)
    for (Foam::label i = 0; i < n; ++i)
    {
        f[i] = old[newToOld[i]];
    }
}

}


void Foam::sphParticles::setSize(const label n)
{
    r.setSize(n);
    u.setSize(n);
    uPrev.setSize(n);
    rho.setSize(n);
    rhoPrev.setSize(n);
    m.setSize(n);
    id.setSize(n);
    patch.setSize(n, -1);
    halo.setSize(n, 0);
    p.setSize(n);
    pOverRho2.setSize(n);
    c.setSize(n);
    cell.setSize(n);
}


Foam::labelList Foam::sphParticles::ownIndices() const
{
    DynamicList<label> own(size());
    forAll(halo, i)
    {
        if (!halo[i])
        {
            own.append(i);
        }
    }
    return own;
}


void Foam::sphParticles::reorder(const labelUList& newToOld)
{
    reorderField(r, newToOld);
    reorderField(u, newToOld);
    reorderField(uPrev, newToOld);
    reorderField(rho, newToOld);
    reorderField(rhoPrev, newToOld);
    reorderField(m, newToOld);
    reorderField(id, newToOld);
    reorderField(patch, newToOld);
    reorderField(halo, newToOld);
    reorderField(wallPoint, newToOld);
    reorderField(r0, newToOld);
    reorderField(wallPoint0, newToOld);
    reorderField(uWall, newToOld);
    // Derived arrays are recomputed before use; keep the sizes right
    p.setSize(newToOld.size());
    pOverRho2.setSize(newToOld.size());
    c.setSize(newToOld.size());
    cell.setSize(newToOld.size());
}
