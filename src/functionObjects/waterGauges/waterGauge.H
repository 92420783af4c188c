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

    In a tank that moves as a whole (constant/dynamicMeshDict), the gauges
    are fixed in space by default: each line runs along gravity through its
    location, from the tank's boundary below to the one above at the tank's
    place at that time. With fixedLocations false (the keyword of
    OpenFOAM's probes) they move with the tank: the locations are where
    they are at the start, and each line is fixed to the tank along the
    tank's own up (gravity at the start), as a gauge mounted in it reads.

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
        fixedLocations  true;    // optional; false: move with the tank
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
#include "septernion.H"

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
    bool fixedLocations_;

    //- The gauges in the frame of the mesh as read (the tank at rest):
    //  each location, the ends of its line on the boundary below and
    //  above, and the line's up
    pointField restLocations_;
    pointField lower_;
    pointField upper_;
    vector restUp_;
    //- Whether a gauge fixed in space was outside the moving tank
    bool warnedOutside_;

    autoPtr<OFstream> heightFile_;
    autoPtr<OFstream> positionFile_;

    //- The lines with the tank at frame T from the mesh as read (asRead:
    //  the mesh's own place, where a gauge must be inside)
    void makeLines(const septernion& T, const bool asRead);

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

        //- Whether the tank moves as a whole, and where the mesh as read
        //  is now (the transformation from it); ready() is called first
        virtual bool tankMoves() const { return false; }
        virtual septernion tankFrame() const { return septernion::I; }

public:

    waterGauge(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);

    virtual bool execute() { return true; }

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
