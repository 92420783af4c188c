#include "cubicSpline.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(cubicSpline, 0);
    addToRunTimeSelectionTable(sphKernel, cubicSpline, dimensions);
}
}

namespace
{

Foam::scalar cubicNormalisation(const Foam::label nDims, const Foam::scalar h)
{
    using Foam::constant::mathematical::pi;
    if (nDims == 2) return 10/(7*pi*h*h);
    if (nDims == 3) return 1/(pi*h*h*h);
    FatalErrorInFunction
        << "SPH kernels are defined for 2 or 3 dimensions, not " << nDims
        << Foam::exit(Foam::FatalError);
    return 0;
}

}


Foam::sphKernels::cubicSpline::cubicSpline(const label nDims, const scalar h)
:
    sphKernelLoops<cubicSpline>(nDims, h),
    invH_(1/h),
    aD_(cubicNormalisation(nDims, h))
{}
