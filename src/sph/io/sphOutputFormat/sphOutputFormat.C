/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphOutputFormat.H"

namespace Foam
{
    defineTypeNameAndDebug(sphOutputFormat, 0);
    defineRunTimeSelectionTable(sphOutputFormat, time);
}


Foam::autoPtr<Foam::sphOutputFormat> Foam::sphOutputFormat::New
(
    const word& name,
    const Time& time,
    const bool continueSeries,
    const dictionary* dict
)
{
    auto cstrIter = timeConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        // The cloud (foam) is always written, and valid too
        wordList valid({"foam"});
        valid.append(timeConstructorTablePtr_->sortedToc());
        if (dict)
        {
            FatalIOErrorInFunction(*dict)
                << "Unknown format '" << name << "' in writeFormats. Valid"
                << " formats are " << valid << exit(FatalIOError);
        }
        FatalErrorInFunction
            << "Unknown format '" << name << "'. Valid formats are "
            << valid << exit(FatalError);
    }
    return autoPtr<sphOutputFormat>(cstrIter()(time, continueSeries));
}


Foam::sphParticleArrays Foam::sphOutputFormat::arrays
(
    const sphParticles& s,
    const int type
)
{
    static_assert(sizeof(label) == sizeof(int), "32-bit labels");
    sphParticleArrays a
    {
        std::size_t(s.size()),
        reinterpret_cast<const double*>(s.r.cdata()),
        {},
        s.id.cdata(),
        type
    };
    sphParticles::forEachField
    (
        [&](const sphParticles::fieldInfo& f, const auto& values)
        {
            typedef typename std::decay_t<decltype(values)>::value_type Type;
            if constexpr (std::is_floating_point<Type>::value)
            {
                if (f.is(sphParticles::shown))
                {
                    a.fields.push_back({f.name, 1, values.cdata()});
                }
            }
            else if constexpr (std::is_same<Type, vector>::value)
            {
                if (f.is(sphParticles::shown))
                {
                    a.fields.push_back
                    (
                        {
                            f.name, 3,
                            reinterpret_cast<const double*>(values.cdata())
                        }
                    );
                }
            }
        },
        s
    );
    return a;
}
