/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::kernelCorrectionModel

Description
    Entry `kernelGradientCorrection off | on | interior | lattice`
    (docs/method.md, section 5a): on and interior correct each particle's
    gradient by its own matrix (sphKernelGradientCorrection.H); lattice
    divides the kernel's gradient once by its sum over the seeding lattice
    (sphKernel::latticeGradientSum), the same for every pair (the default;
    off is the source paper's scheme); and the pair loop's gradient terms
    (sphPair::plainGradient, sphPair::correctedGradient).

SourceFiles
    kernelCorrectionModel.C

\*---------------------------------------------------------------------------*/

#ifndef kernelCorrectionModel_H
#define kernelCorrectionModel_H

#include "sphSettings.H"
#include "sphPairPolicy.H"
#include "tensor.H"

namespace Foam
{

namespace sphPair
{

//- The kernel's gradient as it is (off, and lattice, whose factor is in
//  the kernel)
struct plainGradient
:
    public readsNothing
{
    static constexpr bool active = false;

    template<bool threeD, class T>
    inline void apply(const particle<T>&, T&, T&, T&) const
    {}
};


//- grad_i W_ij corrected by particle i's matrix L_i (on, interior)
struct correctedGradient
{
    static constexpr bool active = true;

    //- L_i of each fluid particle (sphKernelGradientCorrection)
    const tensor* Linv;

    template<class T>
    struct particle
    {
        T L[9];
    };

    template<class T>
    particle<T> load(const label i) const
    {
        particle<T> I;
        for (direction k = 0; k < 9; ++k)
        {
            I.L[k] = Linv[i][k];
        }
        return I;
    }

    //- (gx, gy, gz) := L_i (gx, gy, gz)
    template<bool threeD, class T>
    inline void apply(const particle<T>& I, T& gx, T& gy, T& gz) const
    {
        const T* L = I.L;
        if constexpr (threeD)
        {
            const T cx = L[0]*gx + L[1]*gy + L[2]*gz;
            const T cy = L[3]*gx + L[4]*gy + L[5]*gz;
            const T cz = L[6]*gx + L[7]*gy + L[8]*gz;
            gx = cx;
            gy = cy;
            gz = cz;
        }
        else
        {
            const T cx = L[0]*gx + L[1]*gy;
            const T cy = L[3]*gx + L[4]*gy;
            gx = cx;
            gy = cy;
        }
    }
};

} // End namespace sphPair


class kernelCorrectionModel
{
public:

    enum class mode { off, on, interior, lattice };
    static const Enum<mode> names;

    mode type;

    explicit kernelCorrectionModel(const sphSettings& settings);

    //- A correction matrix per particle (on, interior)
    bool active() const { return type == mode::on || type == mode::interior; }

    //- The kernel's gradient scaled once (lattice)
    bool lattice() const { return type == mode::lattice; }

    //- The pair loop's term (active() only), from the fluid particles'
    //  matrices L_i
    sphPair::correctedGradient pairTerm(const tensor* Linv) const
    {
        return {Linv};
    }
};


} // End namespace Foam

#endif
