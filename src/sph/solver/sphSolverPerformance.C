/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSolver.H"
#include "sphInteraction.H"
#include "IFstream.H"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace
{

//- Peak resident memory of this process in bytes (0 if unknown)
double peakMemory()
{
    Foam::IFstream is("/proc/self/status");
    std::string line;
    while (is.good() && is.getLine(line))
    {
        if (line.compare(0, 6, "VmHWM:") == 0)
        {
            return 1024.0*std::stod(line.substr(6));
        }
    }
    return 0;
}

}


void Foam::sphSolver::reportPerformance() const
{
    const sphSystem& s = system_();

    scalarField sumW, nNeighbours;
    vectorField sumGradW;
    tensorField sumMoment;
    sphInteraction::kernelSums(s, sumW, sumGradW, sumMoment, nNeighbours);

    // Over all ranks: particles without the halos, the longest loop,
    // the CPU time of all ranks, memory per particle of all ranks
    const label nF = nParticles(s.fluid);
    const label nB = nParticles(s.boundary);
    const label nHalo =
        returnReduce(s.fluid.size() + s.boundary.size(), sumOp<label>())
      - nF - nB;
    const double particleSteps = double(nF)*stepsThisRun_;
    const double allParticleSteps = double(nF + nB)*stepsThisRun_;
    const double loopSeconds = returnReduce(loopSeconds_, maxOp<double>());
    const double loopCpuSeconds =
        returnReduce(loopCpuSeconds_, sumOp<double>());

    // Memory held per particle: particle arrays (halos too), rates with
    // their workspace, cell lists, mask
    const double bytes = returnReduce
    (
        s.fluid.byteSize() + s.boundary.byteSize()
      + rates_.byteSize()
      + s.fluidCells.byteSize() + s.boundaryCells.byteSize()
      + seeding_->mask.size(),
        sumOp<double>()
    );
    const double peak = returnReduce(peakMemory(), sumOp<double>());

    int nThreads = 1;
    #ifdef _OPENMP
    nThreads = omp_get_max_threads();
    #endif

    Info<< "Performance (fluid particle-steps unless said):" << nl
        << "    ranks                   " << Pstream::nProcs() << nl
        << "    threads                 " << nThreads
        << (Pstream::parRun() ? " per rank" : "") << nl
        << "    pair loop               "
        << sphInteraction::pairLoopBuild().c_str() << nl
        << "    fluid particles         " << nF << nl
        << "    boundary particles      " << nB << nl;
    if (Pstream::parRun())
    {
        const sphDecomposition& d = decomposition_();
        // The busiest rank waits least in the exchanges: its time is
        // their cost; the others' includes waiting for it
        const double least =
            returnReduce(d.exchangeSeconds(), minOp<double>());
        const double most =
            returnReduce(d.exchangeSeconds(), maxOp<double>());
        const double bytes =
            returnReduce(d.bytesSent(), sumOp<double>())/Pstream::nProcs();
        const double share = loopSeconds > 0 ? 100/loopSeconds : 0;
        Info<< "    halo particles          " << nHalo << nl
            << "    exchange wall time      " << least << " s ("
            << share*least << " % of the loop) on the busiest rank, "
            << most << " s (" << share*most << " %, waiting too) at most"
            << nl
            << "    bytes sent per rank per step "
            << (stepsThisRun_ ? bytes/stepsThisRun_ : 0) << nl;
    }
    if (wallMotion_)
    {
        const double seconds =
            returnReduce(wallMotion_->seconds(), maxOp<double>());
        Info<< "    moving walls wall time  " << seconds << " s ("
            << (loopSeconds > 0 ? 100*seconds/loopSeconds : 0)
            << " % of the loop; placing them, the absorbers, their sort)"
            << nl;
    }
    {
        const double seconds = returnReduce(inOutSeconds_, maxOp<double>());
        Info<< "    in and out wall time    " << seconds << " s ("
            << (loopSeconds > 0 ? 100*seconds/loopSeconds : 0)
            << " % of the loop; the inlets' buffers, the particles that"
            << " leave)" << nl;
    }
    Info<< "    neighbours per fluid    "
        << (s.fluid.size() ? sum(nNeighbours)/s.fluid.size() : 0)
        << (Pstream::parRun() ? " (master)" : "") << nl
        << "    steps                   " << stepsThisRun_ << nl
        << "    loop wall time          " << loopSeconds << " s" << nl
        << "    loop CPU time           " << loopCpuSeconds << " s" << nl
        << "    particle-steps/s (wall) "
        << (loopSeconds > 0 ? particleSteps/loopSeconds : 0) << nl
        << "    particle-steps/CPU-s    "
        << (loopCpuSeconds > 0 ? particleSteps/loopCpuSeconds : 0) << nl
        << "    all particle-steps/CPU-s "
        << (loopCpuSeconds > 0 ? allParticleSteps/loopCpuSeconds : 0)
        << "  (fluid + boundary, as DualSPHysics counts)" << nl
        << "    bytes per particle      " << bytes/max(nF + nB, 1) << nl
        << "    peak memory per particle "
        << peak/max(nF + nB, 1) << " bytes" << nl << endl;
}
