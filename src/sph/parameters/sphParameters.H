/*---------------------------------------------------------------------------*\
Class
    Foam::sphParameters

Description
    The settings of an SPH run, read from constant/sphProperties.
    Only dx is required; every other entry defaults to the source paper's
    dam-break run (DualSPHysics conventions). Values out of range, unknown
    names and unknown entries stop the run with a FatalIOError naming the
    file, the keyword and what is allowed. report() writes every value to
    the log, marking the defaults.

SourceFiles
    sphParameters.C

\*---------------------------------------------------------------------------*/

#ifndef sphParameters_H
#define sphParameters_H

#include "dictionary.H"
#include "Enum.H"
#include "DynamicList.H"
#include "Tuple2.H"

namespace Foam
{

class sphParameters
{
public:

    //- Form of the pressure term of the momentum equation
    enum class momentumForm { symmetric, asymmetric };
    static const Enum<momentumForm> momentumFormNames;

private:

        const dictionary& dict_;

        //- (entry, value, "default" or "") for the log
        DynamicList<Tuple2<word, string>> log_;

        scalar readScalar
        (
            const word& key,
            const scalar deflt,
            const scalar minValue,
            const scalar maxValue,
            const bool minOpen = false
        );

        label readLabel
        (
            const word& key,
            const label deflt,
            const label minValue,
            const label maxValue
        );

        void addLog(const word& key, const string& value, const bool found);

        void checkUnknownEntries() const;

public:

    // Settings

        //- Initial particle spacing [m] (required)
        scalar dx;

        //- Kernel name (run-time selected)
        word kernel;

        //- h = coefh*sqrt(nDims)*dx
        scalar coefh;

        //- Reference density [kg/m^3]
        scalar rho0;

        //- Tait exponent
        scalar gamma;

        //- c0 = coefSound*2*sqrt(g H) unless c0 is given (> 0)
        scalar coefSound;
        scalar c0;

        //- Momentum equation pressure term
        momentumForm momentum;

        //- Monaghan artificial viscosity coefficient
        scalar alpha;

        //- XSPH coefficient
        scalar xsphEpsilon;

        //- Courant number of the time-step conditions
        scalar CFL;

        //- Euler step every verletSteps steps
        label verletSteps;

        //- Shepard filter every shepardSteps steps (0: never)
        label shepardSteps;

        //- Layers of boundary particles (0: as many as the support needs)
        label boundaryLayers;

        //- Name of the volume-fraction field holding the water
        word alphaField;

        //- Stop when more than this fraction of fluid particles is lost
        scalar maxLostFraction;

        //- Allowed fluid density band, relative to rho0
        scalar minDensityRatio;
        scalar maxDensityRatio;

        //- Log every logInterval steps
        label logInterval;


    // Constructors

        explicit sphParameters(const dictionary& dict);


    // Member Functions

        const dictionary& dict() const { return dict_; }

        //- The smoothing length for nDims dimensions
        scalar h(const label nDims) const;

        //- Boundary layers needed by the kernel support, or as given
        label nBoundaryLayers(const label nDims) const;

        //- Record a derived value for the log
        void addDerived(const word& key, const string& value);

        //- Write every setting, marking defaults
        void report(Ostream& os) const;
};

} // End namespace Foam

#endif
