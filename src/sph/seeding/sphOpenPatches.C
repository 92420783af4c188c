/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphOpenPatches.H"
#include "sphWallPatches.H"
#include "Time.H"

const Foam::wordList Foam::sphOpenPatches::outflowConditions
({
    "zeroGradient", "inletOutlet", "pressureInletOutletVelocity",
    "pressureInletVelocity", "outletPhaseMeanVelocity", "outletInlet",
    "fluxCorrectedVelocity", "advective", "waveTransmissive"
});


const Foam::wordList Foam::sphOpenPatches::inflowConditions
({
    "fixedValue", "uniformFixedValue", "flowRateInletVelocity",
    "variableHeightFlowRateInletVelocity", "surfaceNormalFixedValue",
    "cylindricalInletVelocity", "turbulentInlet", "waveVelocity"
});


void Foam::sphOpenPatches::check(const polyMesh& mesh, const boolList& wall)
{
    fileName file;
    const dictionary U(sphWallPatches::firstConditions(mesh, "U", &file));
    if (U.empty())
    {
        // A case without U: every open patch lets the water out
        return;
    }
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (wall[pp.index()] || pp.type() != polyPatch::typeName)
        {
            continue;
        }
        const dictionary* d = U.findDict(pp.name(), keyType::REGEX);
        const word type
        (
            d ? d->getOrDefault<word>("type", word::null) : word::null
        );
        if (outflowConditions.found(type))
        {
            continue;
        }
        FatalErrorInFunction
            << "Open patch " << pp.name() << " has "
            << (d ? "the condition " : "no condition") << type.c_str()
            << " on U in " << file.c_str()
            << (
                   inflowConditions.found(type)
                 ? ": water comes in through it, and sphFoam cannot yet let"
                   " water in (inlets are the open-boundary work to come)."
                 : ", which sphFoam cannot read as an outflow or a wall."
               )
            << nl << "    An open patch lets the water out; its U condition"
            << " one of " << outflowConditions << ". A wall is of type wall,"
            << " or a patch with one of " << sphWallPatches::wallConditions
            << " or fixedValue uniform (0 0 0)" << exit(FatalError);
    }
}
