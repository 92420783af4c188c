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

        //- Boundary particles: the wall patch they stand behind
        labelList patch;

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


    // Member Functions

        label size() const { return r.size(); }

        //- Resize every array (new entries are undefined)
        void setSize(const label n);

        //- Reorder: new particle i is old particle newToOld[i].
        //  Also used to remove particles (a shorter newToOld).
        //  Lists left empty (wallPoint of the fluid) stay empty.
        void reorder(const labelUList& newToOld);

        //- Indices of this rank's particles (not halos), in order
        labelList ownIndices() const;

        //- Bytes held per particle by the arrays above
        static constexpr label bytesPerParticle()
        {
            return
                3*sizeof(vector) + 7*sizeof(scalar) + 3*sizeof(label)
              + sizeof(char);
        }
};

} // End namespace Foam

#endif
