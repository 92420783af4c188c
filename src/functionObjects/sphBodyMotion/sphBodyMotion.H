/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphBodyMotion

Description
    The motion of a floating body of an sphFoam run (motionSolver
    rigidBodyMotion or sixDoFRigidBodyMotion in constant/dynamicMeshDict),
    written at each of its
    write times into postProcessing/<name>/<startTime>/bodyMotion.dat:

        Time  x y z  rx ry rz  vx vy vz  wx wy wz  Fx Fy Fz  Mx My Mz

    (x y z) is the place of the body frame's origin, (rx ry rz) the
    rotation from the body's initial state as a rotation vector (axis times
    angle, rad), v the velocity of the origin, w the angular velocity, F
    and M the force and moment (about (0 0 0)) of the water on the body
    that moved it over the last step (the water's at the step's start, on
    the mesh's thickness in 2D, as handed to OpenFOAM's model).

    Usage:
        bodySPH
        {
            type    sphBodyMotion;
            libs    ("libsphFunctionObjects.so");
            body    floatingObject;   // optional with one body
            writeControl timeStep;
            writeInterval 10;
        }

SourceFiles
    sphBodyMotion.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphBodyMotion_H
#define functionObjects_sphBodyMotion_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjects
{

class sphBodyMotion
:
    public fvMeshFunctionObject
{
    // Private Data

        //- The body's name (empty: the only one)
        word body_;

        bool warned_;

        autoPtr<OFstream> file_;


public:

    TypeName("sphBodyMotion");

    sphBodyMotion(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);
    virtual bool execute() { return true; }
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
