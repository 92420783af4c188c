/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphKernel.H"

namespace Foam
{
    defineTypeNameAndDebug(sphKernel, 0);
    defineRunTimeSelectionTable(sphKernel, dimensions);
}

Foam::sphKernel::sphKernel(const label nDims, const scalar h)
:
    nDims_(nDims),
    h_(h)
{}


Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const dictionary& dict,
    const word& kernelName,
    const label nDims,
    const scalar h
)
{
    auto cstrIter = dimensionsConstructorTablePtr_->cfind(kernelName);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "kernel",
            kernelName,
            *dimensionsConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphKernel>(cstrIter()(nDims, h));
}


Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const sphSettings& settings,
    const label nDims,
    const scalar h
)
{
    return New
    (
        settings.dict(),
        settings.getWord("kernel", "wendlandC2"),
        nDims,
        h
    );
}


Foam::scalar Foam::sphKernel::normalisation
(
    const label nDims,
    const scalar h,
    const scalar c2D,
    const scalar c3D
)
{
    if (nDims == 2) return c2D/(h*h);
    if (nDims == 3) return c3D/(h*h*h);
    FatalErrorInFunction
        << "SPH kernels are defined for 2 or 3 dimensions, not " << nDims
        << exit(FatalError);
    return 0;
}


Foam::scalar Foam::sphKernel::latticeGradientSum(const scalar dx) const
{
    const label n = ceil(support()/dx);
    const label nz = nDims_ == 3 ? n : 0;
    const scalar V = nDims_ == 3 ? dx*dx*dx : dx*dx;
    scalar sum = 0;
    for (label i = -n; i <= n; ++i)
    {
        for (label j = -n; j <= n; ++j)
        {
            for (label k = -nz; k <= nz; ++k)
            {
                const scalar r = dx*std::sqrt(scalar(i*i + j*j + k*k));
                if (r > 0 && r < support())
                {
                    // r_j . grad W(r_j) = r dW/dr
                    sum -= V*r*dWdr(r);
                }
            }
        }
    }
    return sum/nDims_;
}
