/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphWallMotion

Description
    Walls that move as the case's constant/dynamicMeshDict moves its mesh
    for interFoam: dynamicMotionSolverFvMesh with motionSolver solidBody
    (the whole mesh, or its cellZone or cellSet) or
    multiSolidBodyMotionSolver (one motion per cellZone). The motions are
    OpenFOAM's own solidBodyMotionFunctions, built from the same
    dictionaries by OpenFOAM's selector, so both solvers move the walls by
    one law.

    A wall patch moves with a motion when the cells of all its faces are
    in that motion's cells (the whole mesh: every wall patch). The
    boundary particles of a moving patch are placed rigidly at each time
    t: r = T(t) r0 from their seeded place r0, the nearest wall point
    likewise, and their velocity is the motion's, the central difference
    of T over +-deltaT (the functions give no velocity of their own).

    The motion functions read the time of the Time they are built with:
    this class holds its own, set to whatever time the walls are placed at
    (half steps, the velocity's differences), so that the run's Time is
    never touched.

    Anything else that moves the mesh (another dynamicFvMesh, a motion
    solver that deforms it or that solves a body's dynamics) stops the run
    with an error naming it: never silently a fixed wall.

SourceFiles
    sphWallMotion.C

\*---------------------------------------------------------------------------*/

#ifndef sphWallMotion_H
#define sphWallMotion_H

#include "fvMesh.H"
#include "septernion.H"
#include "PtrList.H"
#include "boolList.H"

namespace Foam
{

class solidBodyMotionFunction;
class sphParticles;

class sphWallMotion
{
    // Private Data

        //- The time the motion functions read
        Time time_;

        //- The motions and what each moves ("mesh", or its zone or set)
        PtrList<solidBodyMotionFunction> functions_;
        wordList moves_;

        //- Motion of each patch (-1: fixed); patches past the mesh's (wall
        //  surfaces of sphProperties) stand still
        labelList patchMotion_;
        wordList patchNames_;

        //- Whether one motion moves the whole mesh
        bool wholeMesh_;

        //- The empty direction of a 2D case (-1 in 3D)
        label emptyDir_;

    // Private Member Functions

        //- Read the motion functions of dynamicMeshDict; the cells each
        //  moves (empty: the whole mesh)
        void read
        (
            const fvMesh& mesh,
            const IOdictionary& dict,
            List<labelList>& cells
        );

        //- Which wall patches move with each motion
        void assignPatches
        (
            const fvMesh& mesh,
            const boolList& wallPatches,
            const List<labelList>& cells
        );


public:

    //- Half the interval of the velocity's central difference [s]
    static constexpr scalar deltaT = 1e-6;

    // Constructors

        //- From the mesh's constant/dynamicMeshDict
        sphWallMotion
        (
            const fvMesh& mesh,
            const IOdictionary& dict,
            const boolList& wallPatches,
            const label emptyDir
        );

        //- The walls' motion of the case, or null if its walls stand still
        //  (no dynamicMeshDict, or staticFvMesh)
        static autoPtr<sphWallMotion> New
        (
            const fvMesh& mesh,
            const boolList& wallPatches,
            const label emptyDir
        );

        ~sphWallMotion();


    // Member Functions

        label nMotions() const { return functions_.size(); }

        //- Whether one motion moves the whole mesh
        bool wholeMesh() const { return wholeMesh_; }

        //- Motion of patch patchi, -1 if it stands still
        label patchMotion(const label patchi) const
        {
            return patchi < patchMotion_.size() ? patchMotion_[patchi] : -1;
        }

        //- The transformation of motion m at time t
        septernion transformation(const label m, const scalar t) const;

        //- Keep the seeded places of the boundary particles (r0,
        //  wallPoint0) and size their wall velocities
        void setReference(sphParticles& boundary) const;

        //- Place the boundary particles of the moving walls at time t, with
        //  their wall velocity; returns the largest wall speed
        scalar place(sphParticles& boundary, const scalar t) const;

        //- The frames in which a point at time t is tested against the
        //  seeded domain: the inverse of each motion, and the identity
        //  unless the whole mesh moves
        List<septernion> inverseFrames(const scalar t) const;

        //- Say what moves
        void report(Ostream& os) const;
};

} // End namespace Foam

#endif
