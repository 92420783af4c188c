/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphDecomposition.H"
#include "fromEveryRank.H"
#include "sphSeeding.H"
#include "sphStateIO.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "clockTime.H"
#include "PtrList.H"

namespace
{

using namespace Foam;

//- The cells within k of cell c (Chebyshev), visited with their index
template<class Visitor>
void forCellsAround
(
    const labelVector& n,
    const label c,
    const label k,
    Visitor&& visit
)
{
    const label cx = c % n.x();
    const label cy = (c/n.x()) % n.y();
    const label cz = c/(n.x()*n.y());
    for (label z = max(cz - k, label(0)); z <= min(cz + k, n.z() - 1); ++z)
    for (label y = max(cy - k, label(0)); y <= min(cy + k, n.y() - 1); ++y)
    for (label x = max(cx - k, label(0)); x <= min(cx + k, n.x() - 1); ++x)
    {
        visit(x + n.x()*(y + n.y()*z));
    }
}


//- Send particles idx of s: the arrays the field table says travel, in
//  its order
void writeParticles
(
    Ostream& os,
    const sphParticles& s,
    const labelUList& idx
)
{
    sphParticles::forEachField
    (
        [&](const sphParticles::fieldInfo& f, const auto& a)
        {
            typedef typename std::decay_t<decltype(a)>::value_type Type;
            if (f.is(sphParticles::travels))
            {
                os << List<Type>(UIndirectList<Type>(a, idx));
            }
        },
        s
    );
}


//- The travelling arrays of particles as they arrive (the other arrays
//  left empty)
sphParticles readParticles(Istream& is)
{
    sphParticles t;
    sphParticles::forEachField
    (
        [&](const sphParticles::fieldInfo& f, auto& a)
        {
            if (f.is(sphParticles::travels))
            {
                is >> a;
            }
        },
        t
    );
    return t;
}


//- The particles of from listed per rank, into the buffers (sent by
//  finishedSends); returns the bytes
double send
(
    const labelListList& sendIdx,
    const sphParticles& from,
    PstreamBuffers& buffers
)
{
    double bytes = 0;
    forAll(sendIdx, proci)
    {
        if (proci != Pstream::myProcNo() && sendIdx[proci].size())
        {
            UOPstream os(proci, buffers);
            writeParticles(os, from, sendIdx[proci]);
            bytes +=
                sphParticles::bytesPerParticle(sphParticles::travels)
               *double(sendIdx[proci].size());
        }
    }
    return bytes;
}


//- What arrived, appended to s in rank order (one resize), as halos or
//  as particles of this rank
void receive
(
    PstreamBuffers& buffers,
    const labelList& recvSizes,
    sphParticles& s,
    const bool halo
)
{
    PtrList<sphParticles> arrived(recvSizes.size());
    label n = s.size();
    forAll(recvSizes, proci)
    {
        if (proci != Pstream::myProcNo() && recvSizes[proci])
        {
            UIPstream is(proci, buffers);
            arrived.set(proci, new sphParticles(readParticles(is)));
            n += arrived[proci].r.size();
        }
    }
    label i = s.size();
    s.setSize(n);
    forAll(arrived, proci)
    {
        if (!arrived.set(proci))
        {
            continue;
        }
        const sphParticles& t = arrived[proci];
        const label nt = t.r.size();
        sphParticles::forEachField
        (
            [&](const sphParticles::fieldInfo& f, auto& to, const auto& from)
            {
                if (f.is(sphParticles::travels))
                {
                    for (label k = 0; k < nt; ++k)
                    {
                        to[i + k] = from[k];
                    }
                }
            },
            s, t
        );
        for (label k = 0; k < nt; ++k)
        {
            s.halo[i + k] = halo;
        }
        i += nt;
    }
}


//- Send the particles of from listed per rank, append what arrives to
//  to (which may be from: everything is sent before anything arrives);
//  returns the bytes sent
double exchange
(
    const labelListList& sendIdx,
    const sphParticles& from,
    sphParticles& to,
    const bool asHalo
)
{
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    const double bytes = send(sendIdx, from, buffers);
    labelList recvSizes;
    buffers.finishedSends(recvSizes);
    receive(buffers, recvSizes, to, asHalo);
    return bytes;
}


//- Lists per rank from dynamic lists
labelListList transferred(List<DynamicList<label>>& lists)
{
    labelListList result(lists.size());
    forAll(lists, k)
    {
        result[k].transfer(lists[k]);
    }
    return result;
}

}


Foam::sphDecomposition::sphDecomposition
(
    const sphSeeding& seeding,
    const boundBox& gridBox,
    const scalar cellSize,
    const label haloLayers,
    const point* gridAnchor
)
:
    grid_(gridBox, cellSize, 1, gridAnchor),
    haloLayers_(haloLayers),
    cellOwner_(),
    haloRanks_(),
    needed_(),
    exchangeSeconds_(0),
    bytesSent_(0)
{
    assignCells(seeding);
    findHaloRanks();
}


void Foam::sphDecomposition::assignCells(const sphSeeding& seeding)
{
    const label nRanks = Pstream::nProcs();
    const labelVector& n = grid_.nCells();
    const label nCells = n.x()*n.y()*n.z();

    // Each cell to the rank holding most of its lattice points (the lower
    // rank on a tie)
    labelList count(nCells*nRanks, 0);
    const sphDomainMask& mask = seeding.mask;
    forAll(seeding.latticeRank, idx)
    {
        const label rank = seeding.latticeRank[idx];
        if (rank >= 0)
        {
            ++count[grid_.cellIndex(mask.centre(idx))*nRanks + rank];
        }
    }
    cellOwner_.setSize(nCells, -1);
    for (label c = 0; c < nCells; ++c)
    {
        label best = 0;
        for (label rank = 0; rank < nRanks; ++rank)
        {
            if (count[c*nRanks + rank] > best)
            {
                best = count[c*nRanks + rank];
                cellOwner_[c] = rank;
            }
        }
    }

    // Cells outside the mesh to the rank of the first owned cell around
    // them, layer by layer
    for (bool left = true; left; )
    {
        left = false;
        const labelList previous(cellOwner_);
        for (label c = 0; c < nCells; ++c)
        {
            if (previous[c] >= 0)
            {
                continue;
            }
            forCellsAround
            (
                n, c, 1,
                [&](const label a)
                {
                    if (cellOwner_[c] < 0 && previous[a] >= 0)
                    {
                        cellOwner_[c] = previous[a];
                    }
                }
            );
            left = left || cellOwner_[c] < 0;
        }
        if (left && cellOwner_ == previous)
        {
            // No cell holds a lattice point: nothing to grow from
            cellOwner_ = 0;
            break;
        }
    }
}


void Foam::sphDecomposition::findHaloRanks()
{
    const label me = Pstream::myProcNo();
    const labelVector& n = grid_.nCells();
    const label nCells = cellOwner_.size();

    haloRanks_.setSize(nCells);
    needed_.setSize(nCells, 0);
    for (label c = 0; c < nCells; ++c)
    {
        if (cellOwner_[c] != me)
        {
            continue;
        }
        labelHashSet ranks;
        forCellsAround
        (
            n, c, haloLayers_,
            [&](const label a)
            {
                needed_[a] = 1;
                if (cellOwner_[a] != me)
                {
                    ranks.insert(cellOwner_[a]);
                }
            }
        );
        haloRanks_[c] = ranks.sortedToc();
    }
}


void Foam::sphDecomposition::selectBoundary(sphParticles& boundary) const
{
    const label me = Pstream::myProcNo();
    DynamicList<label> keep;
    forAll(boundary.r, i)
    {
        if (needed_[grid_.cellIndex(boundary.r[i])])
        {
            keep.append(i);
        }
    }
    boundary.reorder(keep);
    forAll(boundary.r, i)
    {
        boundary.halo[i] = (owner(boundary.r[i]) != me);
    }
}


void Foam::sphDecomposition::setBoundaryExchange(const sphParticles& boundary)
{
    const label nRanks = Pstream::nProcs();
    List<DynamicList<label>> send(nRanks), recv(nRanks);
    forAll(boundary.r, i)
    {
        const label c = grid_.cellIndex(boundary.r[i]);
        if (boundary.halo[i])
        {
            recv[cellOwner_[c]].append(i);
        }
        else
        {
            for (const label rank : haloRanks_[c])
            {
                send[rank].append(i);
            }
        }
    }
    boundarySend_ = transferred(send);
    boundaryRecv_ = transferred(recv);
}


void Foam::sphDecomposition::setBoundaryOwners(sphParticles& boundary) const
{
    const label me = Pstream::myProcNo();
    forAll(boundary.r, i)
    {
        boundary.halo[i] = (owner(boundary.r[i]) != me);
    }
}


void Foam::sphDecomposition::shareBoundary(sphParticles& boundary) const
{
    const clockTime timer;
    const label n = boundary.size();
    // x + 0 + ... + 0 = x: the sum is the owner's value to the bit
    scalarField both(2*n);
    for (label i = 0; i < n; ++i)
    {
        const bool mine = !boundary.halo[i];
        both[i] = mine ? boundary.rho[i] : 0;
        both[n + i] = mine ? boundary.rhoPrev[i] : 0;
    }
    bytesSent_ += 2*sizeof(scalar)*n;
    reduce(both, sumOp<scalarField>());
    for (label i = 0; i < n; ++i)
    {
        boundary.rho[i] = both[i];
        boundary.rhoPrev[i] = both[n + i];
    }
    exchangeSeconds_ += timer.elapsedTime();
}


void Foam::sphDecomposition::refreshBoundary(sphParticles& boundary) const
{
    const clockTime timer;
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(boundarySend_, rank)
    {
        if (boundarySend_[rank].size())
        {
            const labelList& idx = boundarySend_[rank];
            bytesSent_ += 2*sizeof(scalar)*idx.size();
            UOPstream os(rank, buffers);
            os  << scalarField(UIndirectList<scalar>(boundary.rho, idx))
                << scalarField(UIndirectList<scalar>(boundary.rhoPrev, idx));
        }
    }
    buffers.finishedSends();
    forAll(boundaryRecv_, rank)
    {
        const labelList& idx = boundaryRecv_[rank];
        if (idx.size())
        {
            UIPstream is(rank, buffers);
            const scalarField rho(is), rhoPrev(is);
            forAll(idx, k)
            {
                boundary.rho[idx[k]] = rho[k];
                boundary.rhoPrev[idx[k]] = rhoPrev[k];
            }
        }
    }
    exchangeSeconds_ += timer.elapsedTime();
}


void Foam::sphDecomposition::exchangeFluid(sphParticles& fluid) const
{
    const clockTime timer;
    const label me = Pstream::myProcNo();
    const label nRanks = Pstream::nProcs();

    // Hand over the particles that left this rank's cells; drop the halos
    {
        List<DynamicList<label>> leaving(nRanks);
        DynamicList<label> stay(fluid.size());
        forAll(fluid.r, i)
        {
            if (fluid.halo[i])
            {
                continue;
            }
            const label rank = owner(fluid.r[i]);
            if (rank == me)
            {
                stay.append(i);
            }
            else
            {
                leaving[rank].append(i);
            }
        }
        // Sent before the list is cut down to the particles that stay
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        bytesSent_ += send(transferred(leaving), fluid, buffers);
        labelList recvSizes;
        buffers.finishedSends(recvSizes);
        if (stay.size() < fluid.size())
        {
            fluid.reorder(stay);
        }
        receive(buffers, recvSizes, fluid, false);
    }

    // Copies of the particles in cells other ranks hold as halos
    List<DynamicList<label>> halo(nRanks);
    forAll(fluid.r, i)
    {
        for (const label rank : haloRanks_[grid_.cellIndex(fluid.r[i])])
        {
            halo[rank].append(i);
        }
    }
    bytesSent_ += exchange(transferred(halo), fluid, fluid, true);
    exchangeSeconds_ += timer.elapsedTime();
}


Foam::sphParticles Foam::sphDecomposition::owned
(
    const sphParticles& particles
)
{
    const labelList mine(particles.ownIndices());
    sphParticles result(particles);
    result.reorder(mine);
    // reorder leaves the derived arrays to be recomputed: carry them
    forAll(mine, k)
    {
        result.p[k] = particles.p[mine[k]];
        result.pOverRho2[k] = particles.pOverRho2[mine[k]];
        result.c[k] = particles.c[mine[k]];
        result.cell[k] = particles.cell[mine[k]];
    }
    return result;
}


void Foam::sphDecomposition::handToMeshParts
(
    sphParticles& fluid,
    const meshSearch& search,
    const septernion* toMesh,
    const taitEquationOfState& eos
)
{
    const label me = Pstream::myProcNo();
    const label nRanks = Pstream::nProcs();
    auto place = [&](const label i)
    {
        return toMesh ? toMesh->transformPoint(fluid.r[i]) : fluid.r[i];
    };

    // The particles outside this rank's part (few: those near where the
    // mesh's decomposition and the particles' differ)
    DynamicList<label> away;
    label seed = -1;
    forAll(fluid.r, i)
    {
        const label celli = sphStateIO::findCell(search, place(i), seed);
        if (celli < 0)
        {
            away.append(i);
        }
        else
        {
            seed = celli;
        }
    }

    // Every rank sees every such place and says which it holds
    pointField myPlaces(away.size());
    forAll(away, k)
    {
        myPlaces[k] = place(away[k]);
    }
    const List<pointField> places(perRank(myPlaces));
    labelList offset(nRanks + 1, Zero);
    forAll(places, rank)
    {
        offset[rank + 1] = offset[rank] + places[rank].size();
    }
    boolList iHold;
    iHold.setSize(offset[nRanks], false);
    forAll(places, rank)
    {
        if (rank == me)
        {
            continue;
        }
        forAll(places[rank], k)
        {
            iHold[offset[rank] + k] = search.findCell(places[rank][k]) >= 0;
        }
    }
    const List<boolList> holds(perRank(iHold));

    // Each to the lowest rank that holds it
    List<DynamicList<label>> leaving(nRanks);
    DynamicList<label> stay(fluid.size());
    label next = 0;
    forAll(away, k)
    {
        for (label rank = 0; rank < nRanks; ++rank)
        {
            if (holds[rank][offset[me] + k])
            {
                leaving[rank].append(away[k]);
                // Those before it stay (away is in order)
                for (; next < away[k]; ++next)
                {
                    stay.append(next);
                }
                ++next;
                break;
            }
        }
    }
    for (; next < fluid.size(); ++next)
    {
        stay.append(next);
    }

    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    send(transferred(leaving), fluid, buffers);
    labelList recvSizes;
    buffers.finishedSends(recvSizes);
    if (stay.size() < fluid.size())
    {
        // reorder leaves the pressure to be recomputed: carried
        const scalarField p(UIndirectList<scalar>(fluid.p, stay));
        fluid.reorder(stay);
        SubList<scalar>(fluid.p, stay.size()) = p;
    }
    const label nKept = fluid.size();
    receive(buffers, recvSizes, fluid, false);
    for (label i = nKept; i < fluid.size(); ++i)
    {
        fluid.p[i] = eos.p(fluid.rho[i]);
    }
}
