#include "surgeFront.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(surgeFront, 0);
    addToRunTimeSelectionTable(functionObject, surgeFront, dictionary);
}
}


Foam::functionObjects::surgeFront::surgeFront
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    surgeFrontBase(name, runTime, dict),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha.water")),
    warned_(false)
{}


bool Foam::functionObjects::surgeFront::front(scalar& position)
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
    position = -GREAT;
    const pointField& pts = mesh_.points();
    forAll(*alpha, celli)
    {
        if ((*alpha)[celli] > 0.5)
        {
            for (const label pointi : mesh_.cellPoints()[celli])
            {
                position = max(position, pts[pointi] & direction_);
            }
        }
    }
    return true;
}
