/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Namespace
    Foam::functionObjectTools

Description
    What the project's function objects share: their output file in
    postProcessing/<name>/<startTime>/, and the volume fraction of a VOF
    run (none in a sphFoam run: the function object then says once that it
    is inactive).

SourceFiles
    functionObjectTools.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjectTools_H
#define functionObjectTools_H

#include "functionObject.H"
#include "volFields.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjectTools
{
    //- A new file postProcessing/<fo name>/<startTime>/<file> (on the
    //  master; a sink on the other ranks of a parallel run)
    autoPtr<OFstream> newFile
    (
        const functionObject& fo,
        const Time& time,
        const word& file
    );

    //- In parallel: each entry summed over the ranks, into every rank's
    //  list. Exact where one rank holds a value and the others zero.
    void sumOverRanks(scalarField& values);

    //- The water's volumetric flux through a boundary patch's faces, out
    //  of the domain: interFoam's alphaPhi0.<phase> (MULES's flux) where
    //  the run has it, else phi times the face's alpha; false if the run
    //  has no phi
    bool waterFlux
    (
        const fvMesh& mesh,
        const volScalarField& alpha,
        const label patchi,
        scalarField& flux
    );

    //- The volume fraction field, or nullptr (said once, through warned)
    const volScalarField* findAlpha
    (
        const fvMesh& mesh,
        const functionObject& fo,
        const word& alphaName,
        bool& warned
    );
}
}

#endif
