/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphKernelBase

Description
    The virtual W and dWdr of sphKernel for a kernel class (CRTP) that
    defines inline value(r) and gradFactor(r) = (dW/dr)/r.

\*---------------------------------------------------------------------------*/

#ifndef sphKernelBase_H
#define sphKernelBase_H

#include "sphKernel.H"
#include <type_traits>

namespace Foam
{

//- The kernels' value(r) and gradFactor(r) take double (the default) or
//  float (the pair loop), not an integer literal
template<class T>
using ifFloating = std::enable_if_t<std::is_floating_point_v<T>>;


template<class Kernel>
class sphKernelBase
:
    public sphKernel
{
    const Kernel& kernel() const { return static_cast<const Kernel&>(*this); }

public:

    sphKernelBase(const label nDims, const scalar h)
    :
        sphKernel(nDims, h)
    {}

    virtual scalar W(const scalar r) const
    {
        return kernel().value(r);
    }

    virtual scalar dWdr(const scalar r) const
    {
        return kernel().gradFactor(r)*r;
    }
};

} // End namespace Foam

#endif
