/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::sphWaterVolume

Description
    Volume and mass balance of the SPH water: postProcessing/<name>/
    <startTime>/volume.dat holds the time, the water volume sum m/rho, the
    mass sum m and the number of fluid particles. A 2D case reports them
    for the mesh's thickness, as volFieldValue's volIntegrate of alpha.water
    does for a VOF run, so the two compare directly.

    Usage:
    \verbatim
    volume
    {
        type            sphWaterVolume;
        writeControl    timeStep;
        writeInterval   10;
    }
    \endverbatim

SourceFiles
    sphWaterVolume.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphWaterVolume_H
#define functionObjects_sphWaterVolume_H

#include "fvMeshFunctionObject.H"
#include "fvMesh.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjects
{

class sphWaterVolume
:
    public fvMeshFunctionObject
{
    bool warned_;
    autoPtr<OFstream> file_;

public:

    TypeName("sphWaterVolume");

    sphWaterVolume
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual bool execute() { return true; }

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
