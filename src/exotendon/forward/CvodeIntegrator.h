#pragma once
/// @file
/// A small wrapper of SUNDIALS CVODE 6.4 (§8): variable-order BDF with a Newton iteration
/// and a dense direct linear solver (difference-quotient Jacobian), scalar relative and absolute
/// tolerances, CVODE's root finding on the OdeSystem's witness functions, stop times at its
/// scheduled events. At every located root or scheduled time it calls the system's handler and,
/// when the handler acted, re-initialises CVODE (CVodeReInit: the right-hand side may have
/// changed discontinuously, so the method restarts at order 1). Statistics accumulate over
/// re-initialisations.
///
/// Errors: a CVODE failure (convergence, error test, too many steps, a failing right-hand side)
/// throws NumericalError naming the CVODE return flag, CVODE's own message, the time and every
/// state value. An exception thrown inside the system's callbacks is carried across CVODE's C
/// code and rethrown. A non-finite derivative is reported to CVODE as a recoverable failure
/// (CVODE retries with a smaller step) and becomes an error only if it persists.
///
/// Link note (STACK.md trap 2): SUNDIALS is linked statically with hidden symbols, because
/// SimTKmath exports an old copy of the same C symbols; the constructor checks the N_Vector it
/// gets (N_VGetVectorID / N_VGetLength) and throws if a foreign implementation answered.

#include <memory>
#include <string>
#include <vector>

#include "exotendon/forward/OdeSystem.h"

namespace exotendon {

struct CvodeOptions {
    double relativeTolerance = 1e-6;  ///< rtol [-]
    double absoluteTolerance = 1e-8;  ///< atol, in the units of the (normalised) states
    long maxSteps = 200000;           ///< per call of advanceTo() between events
    double maxStepSize = 0;           ///< 0 = unlimited [s]
};

/// Integrator statistics (sums over re-initialisations).
struct IntegratorStats {
    long steps = 0;                         ///< internal steps
    long rhsEvaluations = 0;                ///< right-hand sides (including those for Jacobians)
    long jacobianEvaluations = 0;           ///< (difference-quotient) Jacobians
    long errorTestFailures = 0;             ///< local error test failures
    long nonlinearConvergenceFailures = 0;  ///< Newton convergence failures
    long rootEvaluations = 0;               ///< witness evaluations
    long reinitializations = 0;             ///< restarts after events

    IntegratorStats& operator+=(const IntegratorStats& o);
};

/// One event the system acted on.
struct IntegratorEvent {
    double time;        ///< [s]
    SystemEvent event;  ///< what the system did
};

class CvodeIntegrator {
  public:
    /// Creates the CVODE solver for `system` (which must outlive the integrator).
    CvodeIntegrator(OdeSystem& system, const CvodeOptions& options);
    ~CvodeIntegrator();
    CvodeIntegrator(const CvodeIntegrator&) = delete;
    CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

    /// Starts (or restarts) at time t0 [s] with state y0 (getStateCount() values).
    void initialize(double t0, const std::vector<double>& y0);
    /// Integrates to tout > getTime(), handling every event on the way; `y` receives the state at
    /// tout (interpolated by CVODE between internal steps).
    void advanceTo(double tout, std::vector<double>& y);

    double getTime() const { return time_; }
    /// statistics so far
    IntegratorStats getStats() const;
    /// every event acted on, in time order
    const std::vector<IntegratorEvent>& getEvents() const { return events_; }
    const CvodeOptions& getOptions() const { return options_; }

  private:
    struct Impl;
    void reinitialize(double t, const double* y);
    [[noreturn]] void fail(int flag, const char* call) const;

    OdeSystem& system_;
    CvodeOptions options_;
    std::unique_ptr<Impl> impl_;
    double time_ = 0;
    bool initialized_ = false;
    bool restarted_ = false;  // re-initialised, no CVode call since
    IntegratorStats accumulated_;
    std::vector<IntegratorEvent> events_;
};

}  // namespace exotendon
