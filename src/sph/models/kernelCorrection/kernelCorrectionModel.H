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
    off is the source paper's scheme).

SourceFiles
    kernelCorrectionModel.C

\*---------------------------------------------------------------------------*/

#ifndef kernelCorrectionModel_H
#define kernelCorrectionModel_H

#include "sphSettings.H"

namespace Foam
{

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
};

} // End namespace Foam

#endif
