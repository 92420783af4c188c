/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    What the pair loop's policies (sphPair, one per term: docs/
    architecture.md) share: sphPair::readsNothing is a policy's base that
    reads nothing of particle i; laneSum adds a particle's partial sums
    in lane order, in double precision.

\*---------------------------------------------------------------------------*/

#ifndef sphPairPolicy_H
#define sphPairPolicy_H

#include "vector.H"

namespace Foam
{
namespace sphPair
{

//- A term that reads nothing of particle i
struct readsNothing
{
    template<class T>
    struct particle {};

    template<class T>
    particle<T> load(const label) const
    {
        return {};
    }
};


//- sum_l x[l], lane by lane from the first
template<class T, label L>
inline scalar laneSum(const T (&x)[L])
{
    scalar sum = 0;
    for (label l = 0; l < L; ++l)
    {
        sum += scalar(x[l]);
    }
    return sum;
}


//- sum_l (x[l], y[l], z[l]), lane by lane from the first
template<class T, label L>
inline vector laneSum(const T (&x)[L], const T (&y)[L], const T (&z)[L])
{
    vector sum(Zero);
    for (label l = 0; l < L; ++l)
    {
        sum += vector(x[l], y[l], z[l]);
    }
    return sum;
}

} // End namespace sphPair
} // End namespace Foam

#endif
