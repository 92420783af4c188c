/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Description
    What the pair loop's policies (sphPair, one per term: docs/
    architecture.md) may leave empty: sphPair::readsNothing is a policy's
    base that reads nothing of particle i.

\*---------------------------------------------------------------------------*/

#ifndef sphPairPolicy_H
#define sphPairPolicy_H

#include "label.H"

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

} // End namespace sphPair
} // End namespace Foam

#endif
