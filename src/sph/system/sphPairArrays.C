/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphPairArrays.H"

void Foam::sphPairArrays::set
(
    const sphParticles& P,
    const scalar rho0,
    const point& origin
)
{
    const label n = P.size();
    const label nPad = n + lanes;
    for
    (
        pairList* a
      : {&x, &y, &z, &ux, &uy, &uz, &rho, &rhoMinusRho0, &p, &pOverRho2, &c,
         &m}
    )
    {
        a->setSize(nPad);
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nPad; ++i)
    {
        const bool real = i < n;
        const vector r = real ? P.r[i] - origin : vector::uniform(GREAT);
        const vector u = real ? P.u[i] : Zero;
        const scalar rhoi = real ? P.rho[i] : rho0;
        x[i] = r.x();
        y[i] = r.y();
        z[i] = r.z();
        ux[i] = u.x();
        uy[i] = u.y();
        uz[i] = u.z();
        rho[i] = rhoi;
        rhoMinusRho0[i] = rhoi - rho0;
        p[i] = real ? P.p[i] : 0;
        pOverRho2[i] = real ? P.pOverRho2[i] : 0;
        c[i] = real ? P.c[i] : 1;
        m[i] = real ? P.m[i] : 0;
    }
}


void Foam::sphPairArrays::setWallVelocity(const sphParticles& B)
{
    const label n = B.size();
    if (B.uWall.size() != n)
    {
        // Still walls: the pair loop takes them at rest
        uwx.clear();
        uwy.clear();
        uwz.clear();
        return;
    }
    const label nPad = n + lanes;
    uwx.setSize(nPad);
    uwy.setSize(nPad);
    uwz.setSize(nPad);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nPad; ++i)
    {
        const vector u = i < n ? B.uWall[i] : Zero;
        uwx[i] = u.x();
        uwy[i] = u.y();
        uwz[i] = u.z();
    }
}


void Foam::sphPairArrays::setStress(const UList<symmTensor>& tauOverRho2)
{
    const label n = tauOverRho2.size();
    for (label k = 0; k < 6; ++k)
    {
        tau[k].setSize(n + lanes);
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n + lanes; ++i)
    {
        const symmTensor t = i < n ? tauOverRho2[i] : symmTensor::zero;
        for (label k = 0; k < 6; ++k)
        {
            tau[k][i] = t[k];
        }
    }
}


double Foam::sphPairArrays::byteSize() const
{
    double n = 0;
    for
    (
        const pairList* a
      : {&x, &y, &z, &ux, &uy, &uz, &rho, &rhoMinusRho0, &p, &pOverRho2, &c,
         &m, &uwx, &uwy, &uwz, &tau[0], &tau[1], &tau[2], &tau[3], &tau[4],
         &tau[5]}
    )
    {
        n += a->size();
    }
    return n*sizeof(pairScalar);
}
