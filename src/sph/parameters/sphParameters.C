#include "sphParameters.H"
#include "IOobject.H"

const Foam::Enum<Foam::sphParameters::momentumForm>
Foam::sphParameters::momentumFormNames
({
    { momentumForm::symmetric, "symmetric" },
    { momentumForm::asymmetric, "asymmetric" },
});


namespace
{

const Foam::wordList knownEntries
({
    "dx", "kernel", "coefh", "rho0", "gamma", "coefSound", "c0", "momentum",
    "alpha", "xsphEpsilon", "CFL", "verletSteps", "shepardSteps",
    "boundaryLayers", "alphaField", "maxLostFraction", "densityRange",
    "logInterval", "writeFormats"
});

template<class T>
Foam::string str(const T& value)
{
    Foam::OStringStream os;
    os << value;
    return os.str();
}

}


void Foam::sphParameters::addLog
(
    const word& key,
    const string& value,
    const bool found
)
{
    log_.append
    (
        Tuple2<word, string>(key, found ? value : string(value + "  (default)"))
    );
}


Foam::scalar Foam::sphParameters::readScalar
(
    const word& key,
    const scalar deflt,
    const scalar minValue,
    const scalar maxValue,
    const bool minOpen
)
{
    scalar value = deflt;
    const bool found = dict_.readIfPresent(key, value);

    const bool low = minOpen ? !(value > minValue) : !(value >= minValue);
    if (low || !(value <= maxValue))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry '" << key << "' is " << value << ": allowed is "
            << minValue << (minOpen ? " < " : " <= ") << key << " <= "
            << maxValue << exit(FatalIOError);
    }
    addLog(key, str(value), found);
    return value;
}


Foam::label Foam::sphParameters::readLabel
(
    const word& key,
    const label deflt,
    const label minValue,
    const label maxValue
)
{
    label value = deflt;
    const bool found = dict_.readIfPresent(key, value);
    if (value < minValue || value > maxValue)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry '" << key << "' is " << value << ": allowed is an"
            << " integer " << minValue << " <= " << key << " <= " << maxValue
            << exit(FatalIOError);
    }
    addLog(key, str(value), found);
    return value;
}


void Foam::sphParameters::checkUnknownEntries() const
{
    for (const word& key : dict_.toc())
    {
        if (!knownEntries.found(key))
        {
            FatalIOErrorInFunction(dict_)
                << "Unknown entry '" << key << "'. Valid entries are:" << nl
                << knownEntries << exit(FatalIOError);
        }
    }
}


Foam::sphParameters::sphParameters(const dictionary& dict)
:
    dict_(dict)
{
    checkUnknownEntries();

    if (!dict_.found("dx"))
    {
        FatalIOErrorInFunction(dict_)
            << "Required entry 'dx' (the initial particle spacing in m, > 0)"
            << " is missing" << exit(FatalIOError);
    }
    dx = readScalar("dx", 0, 0, GREAT, true);

    kernel = dict_.getOrDefault<word>("kernel", "wendlandC2");
    addLog("kernel", kernel, dict_.found("kernel"));

    coefh = readScalar("coefh", 1.0, 0.5, 2.0);
    rho0 = readScalar("rho0", 1000, 0, GREAT, true);
    gamma = readScalar("gamma", 7, 1, 10);
    coefSound = readScalar("coefSound", 10, 1, 100);
    c0 = -1;
    if (dict_.found("c0"))
    {
        c0 = readScalar("c0", 0, 0, GREAT, true);
    }

    momentum = momentumFormNames.getOrDefault
    (
        "momentum",
        dict_,
        momentumForm::symmetric
    );
    addLog("momentum", momentumFormNames[momentum], dict_.found("momentum"));

    alpha = readScalar("alpha", 0.05, 0, 1);
    xsphEpsilon = readScalar("xsphEpsilon", 0.5, 0, 1);
    CFL = readScalar("CFL", 0.2, 0, 1, true);
    verletSteps = readLabel("verletSteps", 40, 1, 1000000);
    shepardSteps = readLabel("shepardSteps", 30, 0, 1000000);
    boundaryLayers = readLabel("boundaryLayers", 0, 0, 20);

    alphaField = dict_.getOrDefault<word>("alphaField", "alpha.water");
    addLog("alphaField", alphaField, dict_.found("alphaField"));

    maxLostFraction = readScalar("maxLostFraction", 0.01, 0, 1);

    Pair<scalar> band(0.7, 1.3);
    const bool bandFound = dict_.readIfPresent("densityRange", band);
    if (!(band.first() > 0 && band.first() < 1 && band.second() > 1))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'densityRange' is " << band << ": allowed is"
            << " (min max) relative to rho0 with 0 < min < 1 < max"
            << exit(FatalIOError);
    }
    minDensityRatio = band.first();
    maxDensityRatio = band.second();
    addLog("densityRange", str(band), bandFound);

    logInterval = readLabel("logInterval", 100, 1, labelMax);
}


Foam::scalar Foam::sphParameters::h(const label nDims) const
{
    return coefh*std::sqrt(scalar(nDims))*dx;
}


Foam::label Foam::sphParameters::nBoundaryLayers(const label nDims) const
{
    const label needed = label(std::ceil(2*h(nDims)/dx - 1e-9));
    if (boundaryLayers == 0)
    {
        return max(label(3), needed);
    }
    if (boundaryLayers < needed)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'boundaryLayers' is " << boundaryLayers
            << ": the kernel support 2h = " << 2*h(nDims) << " m needs at"
            << " least " << needed << " layers of spacing dx = " << dx
            << " (or 0 for automatic)" << exit(FatalIOError);
    }
    return boundaryLayers;
}


void Foam::sphParameters::addDerived(const word& key, const string& value)
{
    log_.append(Tuple2<word, string>(key, string(value + "  (derived)")));
}


void Foam::sphParameters::report(Ostream& os) const
{
    os  << "SPH settings (" << dict_.name() << "):" << nl;
    for (const auto& entry : log_)
    {
        os  << "    " << entry.first();
        for (label i = entry.first().size(); i < 18; ++i)
        {
            os  << ' ';
        }
        os  << entry.second().c_str() << nl;
    }
    os  << endl;
}
