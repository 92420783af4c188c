/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::waterGauge

Description
    Base of the water level gauges sphInterfaceHeight (SPH particles) and
    interfaceHeight (alpha.water of a VOF run), which write the same files,
    as OpenFOAM.org's interfaceHeight writes them:
    postProcessing/<name>/<startTime>/height.dat (time, then for each
    location the height of the water above the boundary, hB, and above the
    location, hL) and position.dat (the points on the interface).

    Along the line through each location parallel to gravity, from the
    boundary below to the boundary above, the water fraction is integrated:
    hB = integral of the water fraction, so in broken, aerated water it is
    the height of the liquid column.

    Usage:
    \verbatim
    gauges
    {
        type            sphInterfaceHeight;    // or interfaceHeight
        locations       ((0.3 0 0) (0.865 0 0));
        nPoints         1000;                  // samples along each line
        writeControl    timeStep;
        writeInterval   10;
    }
    \endverbatim

SourceFiles
    waterGauge.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_waterGauge_H
#define functionObjects_waterGauge_H

#include "fvMeshFunctionObject.H"
#include "fvMesh.H"
#include "meshSearch.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjects
{

class waterGauge
:
    public fvMeshFunctionObject
{
    pointField locations_;
    label nPoints_;
    vector up_;

    //- Ends of each gauge line: the boundary below and above
    pointField lower_;
    pointField upper_;

    autoPtr<OFstream> heightFile_;
    autoPtr<OFstream> positionFile_;

    void makeLines();

    //- The first point of the segment on the boundary of the domain (over
    //  all ranks); false if it has none
    bool firstBoundaryHit
    (
        const point& start,
        const point& end,
        point& hit
    ) const;
    void openFiles();

protected:

        meshSearch search_;

        //- Whether this run has the data (else the gauge is inactive)
        virtual bool ready() = 0;
        //- Water fraction at x; in parallel 0 on every rank but the one
        //  that has x
        virtual scalar waterFraction(const point& x) const = 0;

public:

    waterGauge(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);

    virtual bool execute() { return true; }

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
