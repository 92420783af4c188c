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

    With a displacement motion solver (displacementLaplacian, ... as the
    waveMaker tutorials have) the wall patches move as their condition in
    the first time's pointDisplacement moves their points (waveMaker,
    uniformFixedValue, or any other condition that sets the points'
    values): OpenFOAM's own condition, on the case's mesh at rest read a
    second time, evaluated at each time the walls are placed. A boundary
    particle takes the displacement of its wall point, interpolated
    linearly between the points of the nearest patch face: in 2D between
    its two points on one side, in 3D over the nearest triangle of a fan
    of the face (barycentric weights).
    Walls whose points slide (zeroGradient, slip, fixedNormalSlip) or stay
    (fixedValue uniform (0 0 0)) stand still.

    A wall patch moves with a motion when the cells of all its faces are
    in that motion's cells (the whole mesh: every wall patch). The
    boundary particles of a moving patch are placed rigidly at each time
    t: r = T(t) r0 from their seeded place r0, the nearest wall point
    likewise, and their velocity is the motion's, the difference of T over
    deltaT up to t (the functions give no velocity of their own; its error
    deltaT/2 times the walls' acceleration, about 1e-6 of their speed),
    never asking a function past t (a table may end at endTime) nor, at
    the first time, before it. The particles of a displaced patch take the
    forward difference over deltaT: a wave maker's condition is costly to
    evaluate and is asked for twice per placement instead of three times.

    The motion functions read the time of the Time they are built with:
    this class holds its own, set to whatever time the walls are placed at
    (half steps, the velocity's differences), so that the run's Time is
    never touched.

    With rigidBodyMotion or sixDoFRigidBodyMotion the water moves the
    bodies' wall patches (sphFloatingBodies), by OpenFOAM's own dynamics.

    Anything else that moves the mesh (another dynamicFvMesh, a motion
    solver that deforms it) stops the run with an error naming it: never
    silently a fixed wall.

SourceFiles
    sphWallMotion.C (rigid motions, placing the walls)
    sphWallMotionDisplaced.C (walls moved by pointDisplacement)
    sphWallMotionAbsorbers.C (absorbing walls)

\*---------------------------------------------------------------------------*/

#ifndef sphWallMotion_H
#define sphWallMotion_H

#include "fvMesh.H"
#include "septernion.H"
#include "PtrList.H"
#include "boolList.H"
#include "pointFields.H"
#include "uniformDimensionedFields.H"
#include "Map.H"
#include "FixedList.H"

namespace Foam
{

class solidBodyMotionFunction;
class sphParticles;
class sphSystem;
class sphFloatingBodies;

class sphWallMotion
{
    // Private Data

        //- The time the motion functions read (set for each query)
        mutable Time time_;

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

        //- The case's first time: the motion functions are asked for
        //  later times only (see transformation)
        scalar firstTime_;

        //- Bodies the water moves (rigidBodyMotion,
        //  sixDoFRigidBodyMotion): motions nMotions() on, one per body
        autoPtr<sphFloatingBodies> bodies_;

    // Walls moved by a displacement (0/pointDisplacement)

        //- The case's mesh at rest on time_, its gravity and the
        //  displacement whose conditions move the patches
        autoPtr<fvMesh> restMesh_;
        autoPtr<uniformDimensionedVectorField> restG_;
        mutable autoPtr<pointVectorField> displacement_;

        //- The displaced wall patches
        labelList displacedPatches_;

        //- The faces of each displaced patch of every rank cut into
        //  pieces (2D: a segment, the face's two points on one side, the
        //  third corner the second again; 3D: triangles, a fan of each
        //  face from its first point), by their patch point labels on
        //  their rank, their corners at rest and the outward unit normal
        //  of their face at rest
        typedef FixedList<label, 3> pieceLabels;
        typedef FixedList<vector, 3> pieceVectors;
        List<List<pieceLabels>> piecePoints_;
        List<List<pieceVectors>> pieceCorners_;
        List<vectorField> pieceNormal_;

        //- Boundary particles of displaced patches, by id: the patch (its
        //  index in displacedPatches_), the piece, and the weights of its
        //  corners (the particle's wall point's nearest point on the piece
        //  at rest)
        struct follower
        {
            label patch;
            label piece;
            FixedList<scalar, 3> weight;
        };
        List<follower> followers_;
        //- The follower of each boundary particle id (-1: none)
        labelList followerOf_;

        //- cornerDisplacements at the last two times asked (a placement
        //  asks for t + deltaT and t; the absorbers place again at t)
        static constexpr label nKeptTimes = 2;
        mutable FixedList<scalar, nKeptTimes> keptTime_;
        mutable FixedList<List<List<pieceVectors>>, nKeptTimes> kept_;
        mutable label keptNext_;

        //- Wall time spent moving the walls (placing them, the absorbers'
        //  levels, the boundary particles' sort), for the report
        mutable double seconds_;

    // Absorbing walls

        //- A wall patch with waveVelocity and shallowWaterAbsorption (in
        //  constant/waveProperties) whose points stand still in
        //  pointDisplacement: it moves along its outward normal at the
        //  speed that lets the waves out by shallow-water theory, as
        //  OpenFOAM's condition corrects the velocity of its faces; in 3D
        //  in nPaddle paddles side by side along it (waveProperties, as
        //  OpenFOAM's condition splits it), each by its own level
        struct absorber
        {
            label patch;
            //- Outward unit normal, and normal . x of its face at rest
            vector normal;
            scalar plane;
            //- Horizontal unit vector along it (3D; zero in 2D), where
            //  its paddles start along it and their width
            vector along;
            scalar start;
            scalar width;
            //- The still depth at it (the case's alpha: the reach of the
            //  floor seeded behind it)
            scalar depthAlpha;
            //- Of each paddle: the still depth as the particles first
            //  give it, the displacement along the normal at time tRef,
            //  and the speed
            scalarList depth0;
            scalarList X;
            scalarList U;
            scalar tRef;

            scalar at(const label k, const scalar t) const
            {
                return X[k] + U[k]*(t - tRef);
            }

            //- The paddle holding a point (its place along the wall)
            label paddle(const point& x) const
            {
                const label n = X.size();
                if (n == 1) return 0;
                const label k = label(std::floor(((along & x) - start)/width));
                return k < 0 ? 0 : (k >= n ? n - 1 : k);
            }
        };
        List<absorber> absorbers_;
        //- The absorber of each patch, -1 if none
        labelList absorberOf_;

    // Private Member Functions

        //- Stop with an error at a drivenLinearMotion in dict or in any of
        //  its dictionaries (see read)
        static void refuseDrivenMotion(const dictionary& dict);

        //- Read the motion functions of dynamicMeshDict; the cells each
        //  moves (empty: the whole mesh)
        void read
        (
            const fvMesh& mesh,
            const IOdictionary& dict,
            const boolList& wallPatches,
            List<labelList>& cells
        );

        //- Which wall patches move with each motion
        void assignPatches
        (
            const fvMesh& mesh,
            const boolList& wallPatches,
            const List<labelList>& cells
        );

        //- Read pointDisplacement on the mesh at rest and pick the wall
        //  patches it moves
        void readDisplacement
        (
            const fvMesh& mesh,
            const IOdictionary& dict,
            const boolList& wallPatches
        );

        //- The pieces of the displaced patches (every rank's)
        void collectPieces();

        //- Set up an absorber on patch patchi of the mesh at rest
        void addAbsorber(const label patchi, const word& firstTime);

        //- The displacement of the corners of every piece of each
        //  displaced patch at time t (every rank's, in rank order); the
        //  last times' kept, as a step asks for each more than once
        const List<List<pieceVectors>>& cornerDisplacements(const scalar t)
            const;

        //- The largest displacement of a displaced patch's corners at t
        scalar largestDisplacement(const scalar t) const;

        //- The displacement at time t of each follower
        vectorField followerDisplacement(const scalar t) const;

        //- The rigid motions' velocity at t is the difference over
        //  deltaT up to t (never past it: a table may end at endTime),
        //  from the first time on (never before it)
        scalar after(const scalar t) const
        {
            return max(t, firstTime_ + deltaT);
        }
        scalar before(const scalar t) const
        {
            return after(t) - deltaT;
        }


public:

    //- The interval of the velocity's differences [s]
    static constexpr scalar deltaT = 1e-6;

    //- Intervals of the samples of a motion over a run (sweep, speeds,
    //  drawnBack), and the time of sample k from t0 to t1 (k = 0 to
    //  nSamples)
    static constexpr label nSamples = 1000;
    static scalar sampleTime(const scalar t0, const scalar t1, const label k)
    {
        return t0 + (t1 - t0)*k/nSamples;
    }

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

        //- Rigid motions (solidBodyMotionFunctions)
        label nMotions() const { return functions_.size(); }

        //- Whether any wall moves
        bool moves() const
        {
            return
                functions_.size() || displacedPatches_.size()
             || absorbers_.size() || bodies_.valid();
        }

        //- Whether bodies float (their motion solved from the water's
        //  forces, step by step)
        bool floats() const { return bodies_.valid(); }

        //- The floating bodies, or nullptr
        const sphFloatingBodies* bodies() const { return bodies_.get(); }

        //- Solve the floating bodies from t0 to t1 with the water's forces
        //  of the system's present state (before its step to t1)
        void advanceBodies(const sphSystem& s, const scalar t0,
            const scalar t1);

        //- The floating bodies' state as interFoam writes it, in the
        //  present time of db
        void writeBodies(const objectRegistry& db) const;

        //- Whether a wall absorbs the waves
        bool absorbs() const { return absorbers_.size(); }

        //- The water level in front of each absorbing wall, from the fluid
        //  particles at time t (the walls placed there; every rank's, in
        //  the order of their ids, so any number of ranks and threads
        //  gives the same sum); their speed from t until the next call
        void absorb(const sphParticles& fluid, const vector& g,
            const scalar dx, const scalar t);

        //- The absorbers' and floating bodies' state, for an exact
        //  restart
        void writeState(dictionary& state) const;
        void readState(const dictionary& state);

        //- Whether one motion moves the whole mesh
        bool wholeMesh() const { return wholeMesh_; }

        //- Motion of patch patchi, -1 if it stands still
        label patchMotion(const label patchi) const
        {
            return patchi < patchMotion_.size() ? patchMotion_[patchi] : -1;
        }

        //- The case's first time
        void setFirstTime(const scalar first)
        {
            firstTime_ = first;
        }

        //- The transformation of motion m at time t (a floating body's at
        //  the times of its last step); at the case's first time and
        //  before it the identity (the walls where they were
        //  seeded): OpenFOAM's own solvers never ask a function for the
        //  first time (axisRotationMotion divides by zero there) or
        //  before it (tabulated6DoFMotion's table may start there)
        septernion transformation(const label m, const scalar t) const;

        //- Keep the seeded places of the boundary particles (r0,
        //  wallPoint0) and size their wall velocities
        void setReference(sphParticles& boundary);

        //- Place the boundary particles of the moving walls at time t, with
        //  their wall velocity; returns the largest wall speed
        scalar place(sphParticles& boundary, const scalar t) const;

        //- The frames in which a point at time t is tested against the
        //  seeded domain: the inverse of each motion, the shift back by
        //  each displaced patch's largest displacement, and the identity
        //  unless the whole mesh moves
        List<septernion> inverseFrames(const scalar t) const;

        //- Box grown to hold box wherever the walls take it from t0 to t1
        //  (sampled), not in the empty direction
        boundBox sweep(const boundBox& box, const scalar t0, const scalar t1)
            const;

        //- The largest speed of the walls from t0 to t1 (sampled as sweep
        //  samples them), or a bound of it up to floor: of the rigid
        //  motions at the boundary points (every rank's) of the patches
        //  they move, bounded first by the corners of the points' box (a
        //  rigid motion is fastest at a corner of any box that holds
        //  them), of the displaced patches at their pieces' corners. The
        //  absorbing walls' speed follows the waves and is not known
        //  beforehand
        scalar largestSpeed
        (
            const pointField& points,
            const labelList& patches,
            const scalar t0,
            const scalar t1,
            const scalar floor
        ) const;

        //- Each displaced patch and how far it goes back behind its faces
        //  at rest (along their outward normals) from t0 to t1, sampled:
        //  the still walls' layers are seeded to reach under it
        Map<scalar> drawnBack(const scalar t0, const scalar t1) const;

        //- The largest distance the walls are moved from the seeded points
        //  at time t (the rigid motions' just after it, deltaT later)
        scalar largestMove(const pointField& points, const scalar t) const;

        //- Say what moves
        void report(Ostream& os) const;

        //- Wall time spent moving the walls so far [s]; others' work for
        //  them (the sort of the moved particles) is added by addSeconds
        double seconds() const { return seconds_; }
        void addSeconds(const double s) const { seconds_ += s; }
};

} // End namespace Foam

#endif
