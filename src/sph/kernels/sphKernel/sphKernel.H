/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphKernel

Description
    Abstract base of the SPH smoothing kernels (support radius 2h),
    selected at run time by the `kernel` keyword of constant/sphProperties
    (docs/method.md, section 2).

    A kernel holds W and its gradient only. The per-pair work never goes
    through a virtual call: each concrete kernel has inline value(r) and
    gradFactor(r) = (dW/dr)/r, and the particle loops are templates on the
    kernel type, entered once per call through sphKernelTypes.H. The
    virtual W and dWdr here serve tests and the odd non-hot use.

SourceFiles
    sphKernel.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernel_H
#define sphKernel_H

#include "sphSettings.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "scalarField.H"
#include "vectorField.H"
#include "tensorField.H"

namespace Foam
{

class sphKernel
{
protected:

        //- Number of space dimensions (2 or 3)
        const label nDims_;

        //- Smoothing length
        const scalar h_;

    // Protected Member Functions

        //- Normalisation a_D: c2D/h^2 in 2D, c3D/h^3 in 3D
        static scalar normalisation
        (
            const label nDims,
            const scalar h,
            const scalar c2D,
            const scalar c3D
        );

public:

    //- Runtime type information
    TypeName("sphKernel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphKernel,
        dimensions,
        (const label nDims, const scalar h),
        (nDims, h)
    );

    // Constructors

        sphKernel(const label nDims, const scalar h);

    // Selectors

        //- Select by name; dict is named in the error for an unknown name
        static autoPtr<sphKernel> New
        (
            const dictionary& dict,
            const word& kernelName,
            const label nDims,
            const scalar h
        );

        //- Select by the `kernel` entry (default wendlandC2)
        static autoPtr<sphKernel> New
        (
            const sphSettings& settings,
            const label nDims,
            const scalar h
        );

    //- Destructor
    virtual ~sphKernel() = default;

    // Member Functions

        label nDims() const { return nDims_; }
        scalar h() const { return h_; }
        scalar support() const { return 2*h_; }

        //- Kernel value at distance r
        virtual scalar W(const scalar r) const = 0;

        //- Radial derivative dW/dr at distance r
        virtual scalar dWdr(const scalar r) const = 0;

        //- Scale the gradient (dWdr and the pair loop's, not W) by f
        virtual void scaleGradient(const scalar f) = 0;

        //- -(1/nDims) sum_j V r_j . grad W(r_j) over the points r_j != 0
        //  of a square lattice of spacing dx (V = dx^nDims): 1 for the
        //  continuous integral, 0.992 for Wendland at h = 1.41 dx in 2D
        scalar latticeGradientSum(const scalar dx) const;
};

} // End namespace Foam

#endif
