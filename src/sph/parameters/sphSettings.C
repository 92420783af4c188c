/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
\*---------------------------------------------------------------------------*/

#include "sphSettings.H"

Foam::sphSettings::sphSettings(const dictionary& dict)
:
    dict_(dict)
{}


Foam::string Foam::sphSettings::withoutListSize(const string& s)
{
    const auto paren = s.find('(');
    if (paren != string::npos && paren > 0)
    {
        bool digits = true;
        for (std::size_t i = 0; i < paren; ++i)
        {
            digits = digits && std::isdigit(s[i]);
        }
        if (digits)
        {
            return s.substr(paren);
        }
    }
    return s;
}


void Foam::sphSettings::log(const word& key, const string& value) const
{
    for (const auto& e : log_)
    {
        if (e.first() == key)
        {
            return;
        }
    }
    log_.append
    (
        Tuple2<word, string>
        (
            key,
            dict_.found(key) ? value : string(value + "  (default)")
        )
    );
}


bool Foam::sphSettings::accept(const word& key) const
{
    accepted_.insert(key);
    return dict_.found(key);
}


Foam::scalar Foam::sphSettings::getScalar
(
    const word& key,
    const scalar deflt,
    const scalar minValue,
    const scalar maxValue,
    const bool minOpen
) const
{
    accept(key);
    scalar value = deflt;
    dict_.readIfPresent(key, value);

    const bool low = minOpen ? !(value > minValue) : !(value >= minValue);
    if (low || !(value <= maxValue))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry '" << key << "' is " << value << ": allowed is "
            << minValue << (minOpen ? " < " : " <= ") << key << " <= "
            << maxValue << exit(FatalIOError);
    }
    log(key, str(value));
    return value;
}


Foam::label Foam::sphSettings::getLabel
(
    const word& key,
    const label deflt,
    const label minValue,
    const label maxValue
) const
{
    accept(key);
    label value = deflt;
    dict_.readIfPresent(key, value);
    if (value < minValue || value > maxValue)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry '" << key << "' is " << value << ": allowed is an"
            << " integer " << minValue << " <= " << key << " <= " << maxValue
            << exit(FatalIOError);
    }
    log(key, str(value));
    return value;
}


Foam::word Foam::sphSettings::getWord
(
    const word& key,
    const word& deflt
) const
{
    return getOrDefault<word>(key, deflt);
}


bool Foam::sphSettings::getOnOff(const word& key, const bool deflt) const
{
    enum class onOff { off, on };
    static const Enum<onOff> names({ { onOff::off, "off" }, { onOff::on, "on" } });
    return getEnum(names, key, deflt ? onOff::on : onOff::off) == onOff::on;
}


void Foam::sphSettings::addDerived
(
    const word& key,
    const string& value
) const
{
    derived_.append(Tuple2<word, string>(key, value));
}


void Foam::sphSettings::checkUnknownEntries() const
{
    for (const word& key : dict_.sortedToc())
    {
        if (!accepted_.found(key))
        {
            FatalIOErrorInFunction(dict_)
                << "Unknown entry '" << key << "'. Valid entries are:" << nl
                << accepted() << exit(FatalIOError);
        }
    }
}


Foam::wordList Foam::sphSettings::accepted() const
{
    return accepted_.sortedToc();
}


void Foam::sphSettings::report(Ostream& os) const
{
    auto write = [&os](const DynamicList<Tuple2<word, string>>& entries)
    {
        for (const auto& e : entries)
        {
            os  << "    " << e.first();
            for (label i = e.first().size(); i < 26; ++i)
            {
                os  << ' ';
            }
            os  << e.second().c_str() << nl;
        }
    };
    os  << "SPH settings (" << dict_.name() << "):" << nl;
    write(log_);
    os  << nl << "Derived from the settings and the case:" << nl;
    write(derived_);
    os  << endl;
}
