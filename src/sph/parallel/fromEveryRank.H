/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Functions
    Foam::perRank, Foam::fromEveryRank, Foam::sumInIdOrder

Description
    What every rank has, on every rank: perRank gives each rank's value by
    rank, fromEveryRank every rank's list one after the other in rank
    order, which is what a sum or search over a decomposed case's items
    needs to give the same answer on any number of ranks (each item on one
    rank).

\*---------------------------------------------------------------------------*/

#ifndef fromEveryRank_H
#define fromEveryRank_H

#include "List.H"
#include "ListListOps.H"
#include "Pstream.H"
#include "Tuple2.H"
#include "scalar.H"

namespace Foam
{

template<class T>
List<T> perRank(const T& mine)
{
    List<T> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = mine;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    return all;
}


template<class T>
List<T> fromEveryRank(const UList<T>& mine)
{
    return ListListOps::combine<List<T>>
    (
        perRank(List<T>(mine)), accessOp<List<T>>()
    );
}

//- The sum of values (one per id, each id on one rank) in the order of
//  their ids over all ranks: the same bits on any number of ranks
inline scalar sumInIdOrder
(
    const labelUList& ids,
    const UList<scalar>& values
)
{
    List<Tuple2<label, scalar>> mine(ids.size());
    forAll(ids, k)
    {
        mine[k] = Tuple2<label, scalar>(ids[k], values[k]);
    }
    List<Tuple2<label, scalar>> all(fromEveryRank(mine));
    Foam::sort(all);
    scalar sum = 0;
    for (const Tuple2<label, scalar>& x : all)
    {
        sum += x.second();
    }
    return sum;
}

} // End namespace Foam

#endif
