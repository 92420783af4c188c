/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Application
    sphFoam

Group
    grpMultiphaseSolvers

Description
    Weakly compressible SPH solver (Monaghan's WCSPH as in SPHysics and
    DualSPHysics) for free-surface flows, run on an interFoam case: the
    blockMesh mesh gives the walls, 0/alpha.water (setFields) the water.
    Settings in constant/sphProperties (only dx is required), gravity in
    constant/g, times in system/controlDict. Writes the fluid particles as
    the lagrangian cloud sphCloud at write times; parallel with OpenMP
    (OMP_NUM_THREADS).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sphSolver.H"
#include "sphTime.H"
#include "processorFolders.H"
#include "sphSystemObject.H"
#include "sphMeshFields.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Weakly compressible SPH solver for free-surface flows,"
        " run on an interFoam case"
    );
    argList::addOption
    (
        "maxSteps",
        "N",
        "Stop after N steps (for benchmarks)"
    );

    #include "setRootCase.H"
    checkProcessorFolders(args);
    setAsideUnevenTimes(args);
    Info<< "Create time\n" << endl;
    sphTime runTime(Time::controlDictName, args);
    #include "createMesh.H"

    const label maxSteps = args.getOrDefault<label>("maxSteps", -1);

    sphSolver solver(runTime, mesh);

    // interFoam's fields from the particles, for OpenFOAM's own function
    // objects of the case
    const sphSystem& particles =
        mesh.lookupObject<sphSystemObject>(sphSystemObject::typeName).system();
    autoPtr<sphMeshFields> meshFields;
    if (particles.params.meshFields)
    {
        meshFields.reset(new sphMeshFields(mesh, particles));
        runTime.beforeFunctionObjects([&meshFields]() { meshFields->update(); });
    }

    solver.run(maxSteps);

    solver.reportPerformance();

    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}
