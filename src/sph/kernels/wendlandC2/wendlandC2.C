#include "wendlandC2.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(wendlandC2, 0);
    addToRunTimeSelectionTable(sphKernel, wendlandC2, dimensions);
}
}

namespace
{

Foam::scalar wendlandNormalisation(const Foam::label nDims, const Foam::scalar h)
{
    using Foam::constant::mathematical::pi;
    if (nDims == 2) return 7/(4*pi*h*h);
    if (nDims == 3) return 21/(16*pi*h*h*h);
    FatalErrorInFunction
        << "SPH kernels are defined for 2 or 3 dimensions, not " << nDims
        << Foam::exit(Foam::FatalError);
    return 0;
}

}


Foam::sphKernels::wendlandC2::wendlandC2(const label nDims, const scalar h)
:
    sphKernelLoops<wendlandC2>(nDims, h),
    invH_(1/h),
    aD_(wendlandNormalisation(nDims, h))
{}
