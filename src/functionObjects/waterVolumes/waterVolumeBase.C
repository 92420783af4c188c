/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "waterVolumeBase.H"
#include "functionObjectTools.H"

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
    balance b;
    if (!measure(b))
    {
        return true;
    }
    if (!file_)
    {
        file_ = functionObjectTools::newFile(*this, time_, "volume.dat");
        *file_ << "# Water volume and mass (" << type() << "); the mass"
            << " that came in, went out and was lost since the run began"
            << nl << "# Time" << tab << "volume" << tab << "mass" << tab
            << "in" << tab << "out" << tab << "lost" << endl;
    }
    *file_ << time_.timeOutputValue() << tab << b.volume << tab << b.mass
        << tab << b.in << tab << b.out << tab << b.lost << endl;
    return true;
}
