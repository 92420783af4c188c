/*---------------------------------------------------------------------------*\
  sphFoam: weakly compressible SPH on OpenFOAM cases
  Copyright (C) 2026 the sphFoam developers
  SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
-------------------------------------------------------------------------------
Class
    Foam::sphSettings

Description
    constant/sphProperties as the models read it. There is no central list
    of valid entries: every part of the solver (the global parameters, the
    kernel selector, each model, the output formats) reads its own entries
    through this class, which checks the value, writes it to the log
    (marking defaults) and records the keyword as accepted. Once every part
    has read its entries, checkUnknownEntries() rejects any other entry of
    the file (a misspelt keyword) with a FatalIOError that names the file,
    the keyword and the accepted ones.

SourceFiles
    sphSettings.C

\*---------------------------------------------------------------------------*/

#ifndef sphSettings_H
#define sphSettings_H

#include "dictionary.H"
#include "Enum.H"
#include "DynamicList.H"
#include "Tuple2.H"
#include "HashSet.H"
#include "StringStream.H"

namespace Foam
{

class sphSettings
{
    // Private Data

        const dictionary& dict_;

        //- (entry, value as logged) in the order read
        mutable DynamicList<Tuple2<word, string>> log_;

        //- (name, value) derived from the settings and the case
        mutable DynamicList<Tuple2<word, string>> derived_;

        //- Every keyword some part of the solver reads
        mutable wordHashSet accepted_;

        //- A value as the file would have it (a list without its size)
        template<class T>
        static string str(const T& value)
        {
            OStringStream os;
            os << value;
            return withoutListSize(os.str());
        }

        static string withoutListSize(const string& s);

        void log(const word& key, const string& value) const;

public:

    // Constructors

        explicit sphSettings(const dictionary& dict);


    // Member Functions

        const dictionary& dict() const { return dict_; }

        //- Record key as an entry of this file, read by its owner; returns
        //  whether the file has it
        bool accept(const word& key) const;

        //- Accept key and log value for it (an entry its owner reads in
        //  its own way, e.g. a sub-dictionary), marked default if the
        //  file lacks it
        void logEntry(const word& key, const string& value) const
        {
            accept(key);
            log(key, value);
        }

        //- The same for a list of names, written as the file would have
        //  it, on one line at any length
        void logEntry(const word& key, const wordList& names) const
        {
            OStringStream os;
            names.writeList(os, 0);
            logEntry(key, withoutListSize(os.str()));
        }

        //- A real number in [minValue, maxValue] ((minValue, maxValue] if
        //  minOpen), default deflt
        scalar getScalar
        (
            const word& key,
            const scalar deflt,
            const scalar minValue,
            const scalar maxValue,
            const bool minOpen = false
        ) const;

        //- An integer in [minValue, maxValue], default deflt
        label getLabel
        (
            const word& key,
            const label deflt,
            const label minValue,
            const label maxValue
        ) const;

        //- A word, default deflt (the caller checks the name, e.g. through
        //  a run-time selection table)
        word getWord(const word& key, const word& deflt) const;

        //- A switch written on or off (only those two), default deflt
        bool getOnOff(const word& key, const bool deflt) const;

        //- One of the names of an Enum, default deflt
        template<class EnumType>
        EnumType getEnum
        (
            const Enum<EnumType>& names,
            const word& key,
            const EnumType deflt
        ) const
        {
            accept(key);
            const EnumType value = names.getOrDefault(key, dict_, deflt);
            log(key, names[value]);
            return value;
        }

        //- Any value OpenFOAM can read, default deflt (the caller checks it)
        template<class T>
        T getOrDefault(const word& key, const T& deflt) const
        {
            accept(key);
            T value(deflt);
            dict_.readIfPresent(key, value);
            log(key, str(value));
            return value;
        }

        //- Record a value derived from the settings, for the log
        void addDerived(const word& key, const string& value) const;

        //- Stop on any entry that no part of the solver accepted
        void checkUnknownEntries() const;

        //- The accepted keywords, sorted
        wordList accepted() const;

        //- Write every setting (marking defaults), then the derived values
        void report(Ostream& os) const;
};

} // End namespace Foam

#endif
