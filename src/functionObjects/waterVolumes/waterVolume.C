#include "waterVolume.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(waterVolume, 0);
    addToRunTimeSelectionTable(functionObject, waterVolume, dictionary);
}
}


Foam::functionObjects::waterVolume::waterVolume
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    waterVolumeBase(name, runTime, dict),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha.water")),
    rho0_(dict.getOrDefault<scalar>("rho0", 1000)),
    warned_(false)
{}


bool Foam::functionObjects::waterVolume::measure
(
    scalar& volume,
    scalar& mass
)
{
    const volScalarField* alpha = mesh_.findObject<volScalarField>(alphaName_);
    if (!alpha)
    {
        if (!warned_)
        {
            Info<< type() << ' ' << name() << ": no field " << alphaName_
                << " in this run; inactive" << endl;
            warned_ = true;
        }
        return false;
    }
    volume = gSum(alpha->primitiveField()*mesh_.V());
    mass = rho0_*volume;
    return true;
}
