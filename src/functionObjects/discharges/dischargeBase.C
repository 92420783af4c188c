/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "dischargeBase.H"
#include "functionObjectTools.H"

Foam::functionObjects::dischargeBase::dischargeBase
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict)
{
    read(dict);
    const wordRes names(dict.get<wordRes>("patches"));
    patches_ = mesh_.boundaryMesh().patchSet(names).sortedToc();
    if (patches_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'patches' " << names << " names no patch of the mesh;"
            << " its patches are " << mesh_.boundaryMesh().names()
            << exit(FatalIOError);
    }
}


bool Foam::functionObjects::dischargeBase::write()
{
    scalarField Q(patches_.size(), Zero);
    if (!measure(Q))
    {
        return true;
    }
    if (!file_)
    {
        file_ = functionObjectTools::newFile(*this, time_, "discharge.dat");
        *file_ << "# Water flow rate out through the patches [m^3/s] ("
            << type() << ")" << nl << "# Time" << tab << "total";
        for (const label patchi : patches_)
        {
            *file_ << tab << mesh_.boundaryMesh()[patchi].name();
        }
        *file_ << endl;
    }
    *file_ << time_.timeOutputValue() << tab << sum(Q);
    for (const scalar q : Q)
    {
        *file_ << tab << q;
    }
    *file_ << endl;
    return true;
}
