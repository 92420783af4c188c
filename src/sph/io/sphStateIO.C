/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphStateIO.H"
#include <type_traits>
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "ListListOps.H"
#include "Map.H"
#include "Pstream.H"
#include "fullPrecision.H"

namespace
{

//- IOobject of a state file at the current time, in folder local
Foam::IOobject stateIO
(
    const Foam::fvMesh& mesh,
    const Foam::fileName& local,
    const Foam::word& name,
    const Foam::IOobject::readOption r = Foam::IOobject::MUST_READ
)
{
    return Foam::IOobject
    (
        name,
        mesh.time().timeName(),
        local,
        mesh.time(),
        r,
        Foam::IOobject::NO_WRITE,
        false
    );
}


Foam::IOobject cloudFieldIO
(
    const Foam::fvMesh& mesh,
    const Foam::word& cloudName,
    const Foam::word& name
)
{
    return stateIO(mesh, Foam::cloud::prefix/cloudName, name);
}


Foam::IOobject boundaryFieldIO(const Foam::fvMesh& mesh, const Foam::word& name)
{
    return stateIO(mesh, "uniform/sphBoundary", name);
}


template<class Type>
void writeField(const Foam::IOobject& io, const Foam::UList<Type>& values)
{
    Foam::IOobject writeIO(io);
    writeIO.readOpt() = Foam::IOobject::NO_READ;
    Foam::IOField<Type> f(writeIO, values.size());
    f = values;
    f.write();
}


template<class Type>
Foam::List<Type> readField(const Foam::IOobject& io, const Foam::label n)
{
    Foam::IOField<Type> f(io);
    if (n >= 0 && f.size() != n)
    {
        FatalErrorInFunction
            << f.objectPath() << " has " << f.size() << " values, expected "
            << n << Foam::exit(Foam::FatalError);
    }
    return std::move(f);
}

}


Foam::label Foam::sphStateIO::findCell
(
    const meshSearch& search,
    const point& p,
    const label seed
)
{
    const label celli = search.findCell(p, seed);
    // The walk from the seed's cell can stop short of a point inside (seen
    // along an inclined wall's skewed cells): the octree then
    return celli < 0 && seed >= 0 ? search.findCell(p) : celli;
}


Foam::label Foam::sphStateIO::writeCloud
(
    const fvMesh& mesh,
    const meshSearch& search,
    const word& cloudName,
    const sphParticles& fluid,
    const septernion* toMesh
)
{
    const fullPrecision precision;

    passiveParticleCloud cloud(mesh, cloudName, IDLList<passiveParticle>());

    label nMoved = 0;
    // The particles are sorted by cell of the neighbour grid: the cell of
    // the one before is where the search for the next starts
    label seed = -1;
    forAll(fluid.r, i)
    {
        point p = toMesh ? toMesh->transformPoint(fluid.r[i]) : fluid.r[i];
        label celli = findCell(search, p, seed);
        if (celli < 0)
        {
            // Just outside a wall: into the nearest cell, for the cloud only
            const label nearest = search.findNearestCell(p);
            const point& C = mesh.cellCentres()[nearest];
            for (const scalar t : {0.99, 0.9, 0.75, 0.5, 0.0})
            {
                const point q = C + t*(p - C);
                if (search.findCell(q) == nearest)
                {
                    p = q;
                    break;
                }
            }
            celli = nearest;
            ++nMoved;
        }
        seed = celli;
        passiveParticle* pp = new passiveParticle(mesh, p, celli);
        pp->origId() = fluid.id[i];
        cloud.addParticle(pp);
    }

    cloud.write();

    // The arrays the field table writes, under their cloud names
    sphParticles::forEachField
    (
        [&](const sphParticles::fieldInfo& f, const auto& a)
        {
            typedef typename std::decay_t<decltype(a)>::value_type Type;
            // (the flags of halo are no field OpenFOAM writes)
            if constexpr (!std::is_same<Type, char>::value)
            {
                if (f.is(sphParticles::written))
                {
                    writeField(cloudFieldIO(mesh, cloudName, f.name), a);
                }
            }
        },
        fluid
    );

    return nMoved;
}


bool Foam::sphStateIO::cloudExists(const fvMesh& mesh, const word& cloudName)
{
    // On any rank: a decomposed cloud has no files where a rank has no
    // particles
    return returnReduce
    (
        cloudFieldIO(mesh, cloudName, "position").typeHeaderOk
        <
            IOField<vector>
        >(true),
        orOp<bool>()
    );
}


void Foam::sphStateIO::readCloud
(
    const fvMesh& mesh,
    const word& cloudName,
    sphParticles& fluid
)
{
    IOobject positionIO(cloudFieldIO(mesh, cloudName, "position"));
    if (!positionIO.typeHeaderOk<IOField<vector>>(true))
    {
        // This rank's part of a decomposed cloud is empty
        fluid.setSize(0);
        return;
    }
    vectorField r(readField<vector>(positionIO, -1));
    const label n = r.size();
    if (n == 0)
    {
        // (OpenFOAM writes no origId of an empty cloud)
        fluid.setSize(0);
        return;
    }
    fluid.setSize(n);
    fluid.r = r;
    // The arrays the field table restarts from (position read above), and
    // the cloud particles' own ids
    sphParticles::forEachField
    (
        [&](const sphParticles::fieldInfo& f, auto& a)
        {
            typedef typename std::decay_t<decltype(a)>::value_type Type;
            if constexpr (!std::is_same<Type, char>::value)
            {
                if (f.is(sphParticles::restarts))
                {
                    a = readField<Type>
                    (
                        cloudFieldIO(mesh, cloudName, f.name), n
                    );
                }
            }
        },
        fluid
    );
    fluid.id = readField<label>(cloudFieldIO(mesh, cloudName, "origId"), n);
}


namespace
{

//- Field f of the boundary particles this rank owns (mine), of every rank
//  (in rank order), in the order given
template<class Type>
Foam::List<Type> ownedOfAllRanks
(
    const Foam::UList<Type>& f,
    const Foam::labelUList& mine
)
{
    using namespace Foam;
    List<List<Type>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = List<Type>(UIndirectList<Type>(f, mine));
    if (Pstream::parRun())
    {
        Pstream::gatherList(all);
        Pstream::scatterList(all);
    }
    return ListListOps::combine<List<Type>>(all, accessOp<List<Type>>());
}

}


void Foam::sphStateIO::writeBoundary
(
    const fvMesh& mesh,
    const sphParticles& boundary
)
{
    // Every boundary particle by id, from the ranks that own them, written
    // by every rank: a decomposed or reconstructed time has them all
    const labelList mine(boundary.ownIndices());
    const labelList id(ownedOfAllRanks(boundary.id, mine));
    const labelList order(sortedOrder(id));

    const fullPrecision precision;
    const auto write = [&](const word& name, const auto& f)
    {
        typedef typename std::decay_t<decltype(f)>::value_type Type;
        const List<Type> all(ownedOfAllRanks(f, mine));
        writeField
        (
            boundaryFieldIO(mesh, name),
            Field<Type>(UIndirectList<Type>(all, order))
        );
    };
    writeField
    (
        boundaryFieldIO(mesh, "id"), labelList(UIndirectList<label>(id, order))
    );
    write("rho", boundary.rho);
    write("rhoPrev", boundary.rhoPrev);
    // Moving walls: where each particle is and the wall's velocity there
    if (boundary.uWall.size() == boundary.size())
    {
        write("position", boundary.r);
        write("U", boundary.uWall);
    }
}


void Foam::sphStateIO::readBoundary(const fvMesh& mesh, sphParticles& boundary)
{
    const labelList id(readField<label>(boundaryFieldIO(mesh, "id"), -1));
    const label n = id.size();
    const scalarField rho(readField<scalar>(boundaryFieldIO(mesh, "rho"), n));
    const scalarField rhoPrev
    (
        readField<scalar>(boundaryFieldIO(mesh, "rhoPrev"), n)
    );
    Map<label> index(2*n);
    forAll(id, k)
    {
        index.insert(id[k], k);
    }
    forAll(boundary.id, i)
    {
        const auto iter = index.cfind(boundary.id[i]);
        if (!iter.found())
        {
            FatalErrorInFunction
                << "Boundary particle " << boundary.id[i] << " at "
                << boundary.r[i] << " is not in "
                << boundaryFieldIO(mesh, "id").objectPath()
                << ": mesh or sphProperties changed since it was written"
                << exit(FatalError);
        }
        boundary.rho[i] = rho[*iter];
        boundary.rhoPrev[i] = rhoPrev[*iter];
    }
}


void Foam::sphStateIO::writeState(const fvMesh& mesh, const dictionary& state)
{
    // Written last, beside its place and then renamed there: a time that
    // has its state is complete (stateExists), whenever a run was killed
    const fullPrecision precision;
    const IOdictionary dict
    (
        stateIO(mesh, "uniform", "sphState", IOobject::NO_READ),
        state
    );
    const fileName path = dict.objectPath();
    const fileName tmp = path + ".tmp";
    mkDir(path.path());
    {
        OFstream os(tmp);
        dict.writeHeader(os);
        dict.writeData(os);
        IOobject::writeEndDivider(os);
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write " << tmp << exit(FatalError);
        }
    }
    if (!Foam::mv(tmp, path))
    {
        FatalErrorInFunction
            << "Cannot rename " << tmp << " to " << path << exit(FatalError);
    }
}


bool Foam::sphStateIO::stateExists(const fvMesh& mesh)
{
    // On every rank (each writes its own, last; OpenFOAM would look at
    // the master's only)
    return returnReduce
    (
        isFile(stateIO(mesh, "uniform", "sphState").objectPath()),
        andOp<bool>()
    );
}


Foam::dictionary Foam::sphStateIO::readState(const fvMesh& mesh)
{
    IOdictionary dict(stateIO(mesh, "uniform", "sphState"));
    return dictionary(dict);
}


void Foam::sphStateIO::writeBoundaryVTK
(
    const fvMesh& mesh,
    const word& name,
    const sphParticles& boundary
)
{
    const fileName dir(mesh.time().path()/"VTK");
    mkDir(dir);
    OFstream os(dir/(name + ".vtk"));
    os.precision(9);
    const label n = boundary.size();
    os  << "# vtk DataFile Version 2.0" << nl
        << "sphFoam boundary particles" << nl
        << "ASCII" << nl
        << "DATASET POLYDATA" << nl
        << "POINTS " << n << " double" << nl;
    for (const point& p : boundary.r)
    {
        os  << p.x() << ' ' << p.y() << ' ' << p.z() << nl;
    }
    os  << "VERTICES " << n << ' ' << 2*n << nl;
    for (label i = 0; i < n; ++i)
    {
        os  << "1 " << i << nl;
    }
    os  << "POINT_DATA " << n << nl
        << "SCALARS rho double 1" << nl
        << "LOOKUP_TABLE default" << nl;
    for (const scalar rho : boundary.rho)
    {
        os  << rho << nl;
    }
}
