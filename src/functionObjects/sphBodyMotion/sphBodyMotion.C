/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphBodyMotion.H"
#include "sphSystem.H"
#include "sphSampling.H"
#include "sphWallMotion.H"
#include "sphFloatingBodies.H"
#include "functionObjectTools.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphBodyMotion, 0);
    addToRunTimeSelectionTable(functionObject, sphBodyMotion, dictionary);
}
}


namespace
{

//- The rotation of a unit quaternion as axis times angle
Foam::vector rotationVector(const Foam::quaternion& q)
{
    using namespace Foam;
    const scalar s = mag(q.v());
    if (s < VSMALL)
    {
        return Zero;
    }
    // The shorter way round
    const scalar sign = q.w() < 0 ? -1 : 1;
    return (sign*2*std::atan2(s, sign*q.w())/s)*q.v();
}

} // End anonymous namespace


Foam::functionObjects::sphBodyMotion::sphBodyMotion
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    warned_(false)
{
    read(dict);
}


bool Foam::functionObjects::sphBodyMotion::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    body_ = dict.getOrDefault<word>("body", word::null);
    file_.clear();
    return true;
}


bool Foam::functionObjects::sphBodyMotion::write()
{
    const sphSystem* s = sphSampling::find(mesh_, *this, warned_);
    if (!s)
    {
        return true;
    }
    const sphFloatingBodies* bodies =
        s->wallMotion ? s->wallMotion->bodies() : nullptr;
    if (!bodies)
    {
        FatalErrorInFunction
            << type() << " " << name() << ": the case has no floating body"
            << " (motionSolver rigidBodyMotion or sixDoFRigidBodyMotion in"
            << " constant/dynamicMeshDict)"
            << exit(FatalError);
    }
    label b = body_.empty() && bodies->size() == 1 ? 0 : -1;
    if (!body_.empty())
    {
        b = bodies->names().find(body_);
    }
    if (b < 0)
    {
        FatalErrorInFunction
            << type() << " " << name() << ": body " << body_ << " is not a"
            << " floating body of the case (its bodies with patches: "
            << flatOutput(bodies->names()) << ")" << exit(FatalError);
    }

    if (!file_)
    {
        file_ = functionObjectTools::newFile(*this, time_, "bodyMotion.dat");
        *file_ << "# Motion of floating body " << bodies->names()[b]
            << " (" << type() << ")" << nl
            << "# Time\tx\ty\tz\trx\try\trz\tvx\tvy\tvz\twx\twy\twz"
            << "\tFx\tFy\tFz\tMx\tMy\tMz" << endl;
    }
    const sphFloatingBodies::pose P = bodies->at(b, s->wallTime);
    const vector r(rotationVector(P.T.r()));
    const vector& F = bodies->force()[b];
    const vector& M = bodies->moment()[b];
    OFstream& os = *file_;
    os  << time_.timeOutputValue();
    for (const vector& v : {P.origin, r, P.v, P.omega, F, M})
    {
        os  << tab << v.x() << tab << v.y() << tab << v.z();
    }
    os  << endl;
    return true;
}


// ************************************************************************* //
