/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSolver.H"
#include "sphStateIO.H"
#include "cloud.H"


void Foam::sphSolver::write()
{
    const sphSystem& s = system_();

    // A mesh that moves as a whole: the cloud's cells are the tank's at
    // rest
    const List<septernion> toMesh
    (
        wallMotion_ && wallMotion_->wholeMesh()
      ? wallMotion_->inverseFrames(runTime_.value())
      : List<septernion>()
    );
    const clockTime timer;

    // This rank's particles (a parallel run holds halos too), each written
    // by the rank whose part of the mesh holds it
    sphParticles ownedFluid;
    const sphParticles* fluid = &s.fluid;
    if (Pstream::parRun())
    {
        ownedFluid = sphDecomposition::owned(s.fluid);
        sphDecomposition::handToMeshParts
        (
            ownedFluid, search_, toMesh.size() ? &toMesh[0] : nullptr, s.eos
        );
        fluid = &ownedFluid;
    }
    const label nMoved = returnReduce
    (
        sphStateIO::writeCloud
        (
            mesh_, search_, cloudName_, *fluid,
            toMesh.size() ? &toMesh[0] : nullptr
        ),
        sumOp<label>()
    );
    sphStateIO::writeBoundary(mesh_, s.boundary);
    if (wallMotion_)
    {
        // As interFoam writes its bodies' state (uniform/)
        wallMotion_->writeBodies(mesh_);
    }

    dictionary state;
    state.add("time", runTime_.value());
    state.add("timeIndex", runTime_.timeIndex());
    state.add("step", step_);
    state.add("writeOrigin", writeOrigin_);
    state.add("c0", s.eos.c0());
    state.add("particleMass", s.boundary.m.empty() ? 0 : s.boundary.m[0]);
    count_.write(state);
    if (inflow_)
    {
        state.add("nextId", inflow_->nextId);
    }
    state.add("nBoundary", nParticles(s.boundary));
    if (wallMotion_)
    {
        wallMotion_->writeState(state);
    }
    if (drawnBack_.size())
    {
        dictionary back;
        forAllConstIters(drawnBack_, iter)
        {
            back.add(mesh_.boundaryMesh()[iter.key()].name(), iter.val());
        }
        state.add("wallsDrawnBack", back);
    }

    sphStateIO::writeState(mesh_, state);
    const double foamSeconds = timer.elapsedTime();
    const string others = writeFormats(formats_, *fluid);

    Info<< "Writing " << cloudName_ << " at time " << runTime_.timeName()
        << ": " << nParticles(*fluid) << " particles (foam " << foamSeconds
        << " s" << others.c_str() << ")";
    if (nMoved)
    {
        Info<< " (" << nMoved << " just outside the walls placed in the"
            << " nearest cell for the cloud's positions)";
    }
    Info<< endl;
}


void Foam::sphSolver::reload()
{
    sphSystem& s = system_();
    sphStateIO::readCloud(mesh_, cloudName_, s.fluid);
    sphStateIO::readBoundary(mesh_, s.boundary);
    sphStep::prepare(s);
}


void Foam::sphSolver::writeParticles(sphOutputFormats& formats) const
{
    const sphParticles& fluid = system_->fluid;
    writeFormats
    (
        formats,
        Pstream::parRun() ? sphDecomposition::owned(fluid) : fluid
    );
}


Foam::string Foam::sphSolver::writeFormats
(
    sphOutputFormats& formats,
    const sphParticles& fluid
) const
{
    const sphSystem& s = system_();
    if (!Pstream::parRun())
    {
        return formats.write(fluid, s.boundary);
    }

    // Each rank its own particles (the halos are others')
    return formats.write(fluid, sphDecomposition::owned(s.boundary));
}
