/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphParticles.H"
#include "DynamicList.H"
#include <type_traits>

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
    forEachField
    (
        [&](const fieldInfo& f, auto& a)
        {
            typedef typename std::decay_t<decltype(a)>::value_type Type;
            if (!f.is(sized))
            {
                return;
            }
            if constexpr (std::is_integral<Type>::value)
            {
                if (f.filled)
                {
                    a.setSize(n, Type(f.fill));
                    return;
                }
            }
            a.setSize(n);
        },
        *this
    );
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
    forEachField
    (
        [&](const fieldInfo& f, auto& a)
        {
            if (f.is(derived))
            {
                // Recomputed before use; keep the sizes right
                a.setSize(newToOld.size());
            }
            else
            {
                reorderField(a, newToOld);
            }
        },
        *this
    );
}


Foam::label Foam::sphParticles::bytesPerParticle(const fieldRole role)
{
    sphParticles none;
    label bytes = 0;
    forEachField
    (
        [&](const fieldInfo& f, const auto& a)
        {
            typedef typename std::decay_t<decltype(a)>::value_type Type;
            bytes += f.is(role) ? label(sizeof(Type)) : 0;
        },
        none
    );
    return bytes;
}


double Foam::sphParticles::byteSize() const
{
    double bytes = 0;
    forEachField
    (
        [&](const fieldInfo&, const auto& a)
        {
            typedef typename std::decay_t<decltype(a)>::value_type Type;
            bytes += double(a.size())*sizeof(Type);
        },
        *this
    );
    return bytes;
}
