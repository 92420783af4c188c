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
