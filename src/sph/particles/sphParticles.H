/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphParticles

Description
    A set of SPH particles as a structure of flat arrays. The same class
    holds the fluid particles and the dynamic boundary particles.

    State carried from step to step: r, u, rho and the previous step's u and
    rho of the Verlet scheme. Derived each step from rho: p, p/rho^2 and the
    sound speed c.

SourceFiles
    sphParticles.C

\*---------------------------------------------------------------------------*/

#ifndef sphParticles_H
#define sphParticles_H

#include "vectorField.H"
#include "scalarField.H"
#include "labelList.H"

namespace Foam
{

class sphParticles
{
public:

    // State
        vectorField r;
        vectorField u;
        vectorField uPrev;
        scalarField rho;
        scalarField rhoPrev;
        scalarField m;
        labelList id;

        //- Boundary particles: the wall patch they stand behind. Fluid
        //  particles: the inlet patch whose buffer holds them (inDomain:
        //  in the domain)
        labelList patch;

        //- The patch of a fluid particle in the domain
        static constexpr label inDomain = -1;

        //- 1 for a copy of a particle another rank owns (a halo particle
        //  of a parallel run: its neighbours are not all here, so its
        //  rates are not used), 0 for a particle of this rank
        List<char> halo;
        //- Boundary particles: the nearest point of the wall faces (for
        //  the modified dynamic boundaries). Not sized by setSize; an
        //  empty list stays empty when reordered.
        vectorField wallPoint;

        //- Boundary particles of a case whose walls move: the seeded place
        //  and wall point (at rest) and the velocity of the wall. Not sized
        //  by setSize; left empty where the walls stand still.
        vectorField r0;
        vectorField wallPoint0;
        vectorField uWall;

    // Derived each step
        scalarField p;
        scalarField pOverRho2;
        scalarField c;

        //- Cell of the cell-linked list holding each particle
        labelList cell;


    // The field table

        //- What the parts that handle every array do with it
        enum fieldRole : unsigned
        {
            //- setSize sizes it (else it is sized by whoever fills it,
            //  and an empty one stays empty when reordered)
            sized = 1u << 0,
            //- Derived before use: sized, never reordered
            derived = 1u << 1,
            //- Travels with a particle that changes rank
            travels = 1u << 2,
            //- Written to the cloud under its name
            written = 1u << 3,
            //- Read back from the cloud at a restart
            restarts = 1u << 4,
            //- Shown by the VTK and HDF5 formats
            shown = 1u << 5
        };

        //- One array of the table: its name in the cloud (or its own),
        //  its roles, and whether new entries take a value when sized
        //  (fill), else they are left undefined
        struct fieldInfo
        {
            const char* name;
            unsigned roles;
            bool filled = false;
            label fill = 0;

            bool is(const fieldRole role) const { return roles & role; }
        };

        //- Visit every array of one or more particle sets, in the table's
        //  order (which is the order they travel between ranks in):
        //  visit(info, sets.array...)
        template<class Visitor, class... Sets>
        static void forEachField(Visitor&& visit, Sets&... sets)
        {
            constexpr unsigned state = sized | travels | written | restarts;
            // (a restart reads it first, for the number of particles)
            visit
            (
                fieldInfo{"position", sized | travels | written}, sets.r...
            );
            visit(fieldInfo{"U", state | shown}, sets.u...);
            visit(fieldInfo{"UPrev", state}, sets.uPrev...);
            visit(fieldInfo{"rho", state | shown}, sets.rho...);
            visit(fieldInfo{"rhoPrev", state}, sets.rhoPrev...);
            visit(fieldInfo{"mass", state | shown}, sets.m...);
            // (written and read as the cloud particles' own origId)
            visit(fieldInfo{"origId", sized | travels}, sets.id...);
            visit(fieldInfo{"patch", state, true, -1}, sets.patch...);
            visit(fieldInfo{"halo", sized, true, 0}, sets.halo...);
            visit(fieldInfo{"wallPoint", 0}, sets.wallPoint...);
            visit(fieldInfo{"r0", 0}, sets.r0...);
            visit(fieldInfo{"wallPoint0", 0}, sets.wallPoint0...);
            visit(fieldInfo{"uWall", 0}, sets.uWall...);
            visit
            (
                fieldInfo{"p", sized | derived | written | shown}, sets.p...
            );
            visit(fieldInfo{"pOverRho2", sized | derived}, sets.pOverRho2...);
            visit(fieldInfo{"c", sized | derived}, sets.c...);
            visit(fieldInfo{"cell", sized | derived}, sets.cell...);
        }

    // Member Functions

        label size() const { return r.size(); }

        //- Resize every array the table sizes (new entries are undefined
        //  unless the table gives their value)
        void setSize(const label n);

        //- Reorder: new particle i is old particle newToOld[i].
        //  Also used to remove particles (a shorter newToOld).
        //  Lists left empty (wallPoint of the fluid) stay empty.
        void reorder(const labelUList& newToOld);

        //- Indices of this rank's particles (not halos), in order
        labelList ownIndices() const;

        //- Bytes per particle of the arrays of the given role (by
        //  default those the table sizes; travels: a particle on the wire)
        static label bytesPerParticle(const fieldRole role = sized);

        //- Bytes held by every array
        double byteSize() const;
};

} // End namespace Foam

#endif
