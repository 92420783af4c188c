/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::momentumForm

Description
    The pressure term of the momentum equation (docs/method.md, section 5),
    entry `momentum`:
        symmetric:  p_i/rho_i^2 + p_j/rho_j^2 (conserves momentum exactly)
        asymmetric: (p_j - p_i)/(rho_i rho_j)
    and the pair policies the particle loop is instantiated with.

SourceFiles
    momentumForm.C

\*---------------------------------------------------------------------------*/

#ifndef momentumForm_H
#define momentumForm_H

#include "sphSettings.H"

namespace Foam
{

class momentumForm
{
public:

    enum class form { symmetric, asymmetric };
    static const Enum<form> names;

    form type;

    explicit momentumForm(const sphSettings& settings);
};


namespace sphPair
{

//- p_i/rho_i^2 + p_j/rho_j^2 from the cached p/rho^2
struct symmetricPressure
{
    template<class T>
    static inline T term
    (
        const T, const T, const T pri, const T prj, const T, const T
    )
    {
        return pri + prj;
    }
};

struct asymmetricPressure
{
    template<class T>
    static inline T term
    (
        const T pi, const T pj, const T, const T, const T rhoi, const T rhoj
    )
    {
        return (pj - pi)/(rhoi*rhoj);
    }
};

} // End namespace sphPair

} // End namespace Foam

#endif
