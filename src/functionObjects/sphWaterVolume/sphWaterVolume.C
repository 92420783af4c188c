#include "sphWaterVolume.H"
#include "sphSampling.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphWaterVolume, 0);
    addToRunTimeSelectionTable(functionObject, sphWaterVolume, dictionary);
}
}


Foam::functionObjects::sphWaterVolume::sphWaterVolume
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    warned_(false)
{
    read(dict);
}


bool Foam::functionObjects::sphWaterVolume::write()
{
    const sphSystem* s = sphSampling::find(mesh_, *this, warned_);
    if (!s)
    {
        return true;
    }

    scalar depth = 1;
    if (s->nDims == 2)
    {
        const boundBox& bb = mesh_.bounds();
        const Vector<label>& solD = mesh_.solutionD();
        for (direction d = 0; d < 3; ++d)
        {
            if (solD[d] == -1) depth = bb.max()[d] - bb.min()[d];
        }
    }
    const scalar volume = depth*sum(s->fluid.m/s->fluid.rho);
    const scalar mass = depth*sum(s->fluid.m);

    if (!file_)
    {
        const fileName dir
        (
            time_.globalPath()/functionObject::outputPrefix/name()
           /time_.timeName(time_.startTime().value())
        );
        mkDir(dir);
        file_.reset(new OFstream(dir/"volume.dat"));
        *file_ << "# Water volume and mass of the SPH particles" << nl
            << "# Time" << tab << "volume" << tab << "mass" << tab
            << "particles" << endl;
    }
    *file_ << time_.timeOutputValue() << tab << volume << tab << mass << tab
        << s->fluid.size() << endl;
    return true;
}
