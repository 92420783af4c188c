#include "waterVolumeBase.H"

Foam::functionObjects::waterVolumeBase::waterVolumeBase
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict)
{
    read(dict);
}


bool Foam::functionObjects::waterVolumeBase::write()
{
    scalar volume = 0;
    scalar mass = 0;
    if (!measure(volume, mass))
    {
        return true;
    }
    if (!file_)
    {
        const fileName dir
        (
            time_.globalPath()/functionObject::outputPrefix/name()
           /time_.timeName(time_.startTime().value())
        );
        mkDir(dir);
        file_.reset(new OFstream(dir/"volume.dat"));
        *file_ << "# Water volume and mass (" << type() << ")" << nl
            << "# Time" << tab << "volume" << tab << "mass" << endl;
    }
    *file_ << time_.timeOutputValue() << tab << volume << tab << mass
        << endl;
    return true;
}
