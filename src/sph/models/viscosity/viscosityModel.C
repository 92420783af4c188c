/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "viscosityModel.H"
#include "dimensionedScalar.H"

const Foam::Enum<Foam::viscosityModel::model> Foam::viscosityModel::names
({
    { model::artificial, "artificial" },
    { model::laminar, "laminar" },
});


Foam::viscosityModel::viscosityModel
(
    const sphSettings& settings,
    const dictionary* transport
)
:
    type(settings.getEnum(names, "viscosity", model::artificial)),
    alpha(settings.getScalar("alpha", 0.05, 0, 1)),
    wallFactor(settings.getScalar("wallViscosityFactor", 1, 0, 10)),
    nu(0),
    sps(settings.getOnOff("sps", false))
{
    if (type != model::laminar)
    {
        if (sps)
        {
            FatalIOErrorInFunction(settings.dict())
                << "Entry 'sps on' (the sub-particle-scale turbulence"
                << " closure) needs 'viscosity laminar', not "
                << names[type] << exit(FatalIOError);
        }
        return;
    }
    if (!transport)
    {
        FatalIOErrorInFunction(settings.dict())
            << "viscosity laminar takes the kinematic viscosity nu of the"
            << " water from constant/transportProperties, which this case"
            << " does not have" << exit(FatalIOError);
    }

    // interFoam: phases (water air); water { nu ...; }. A single-phase
    // file has nu at the top.
    const dictionary* dict = transport;
    if (transport->found("phases"))
    {
        const wordList phases(transport->get<wordList>("phases"));
        dict = &transport->subDict(phases.first());
    }
    nu = dimensionedScalar("nu", dimViscosity, *dict).value();
    if (!(nu >= 0))
    {
        FatalIOErrorInFunction(*dict)
            << "Entry 'nu' is " << nu << ": the kinematic viscosity must be"
            << " >= 0" << exit(FatalIOError);
    }
    settings.addDerived("nu", Foam::name(nu) + " m^2/s (" + dict->name() + ")");
}
