#include "exotendon/forward/CvodeIntegrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>

#include "exotendon/core/Errors.h"

namespace exotendon {

IntegratorStats& IntegratorStats::operator+=(const IntegratorStats& o) {
    steps += o.steps;
    rhsEvaluations += o.rhsEvaluations;
    jacobianEvaluations += o.jacobianEvaluations;
    errorTestFailures += o.errorTestFailures;
    nonlinearConvergenceFailures += o.nonlinearConvergenceFailures;
    rootEvaluations += o.rootEvaluations;
    reinitializations += o.reinitializations;
    return *this;
}

struct CvodeIntegrator::Impl {
    SUNContext context = nullptr;
    void* cvode = nullptr;
    N_Vector y = nullptr;
    SUNMatrix matrix = nullptr;
    SUNLinearSolver solver = nullptr;
    OdeSystem* system = nullptr;
    std::size_t n = 0, nw = 0;
    std::exception_ptr error;  // thrown inside a callback
    std::string message;       // CVODE's last error message
    std::vector<int> rootsFound;

    ~Impl() {
        if (cvode) CVodeFree(&cvode);
        if (solver) SUNLinSolFree(solver);
        if (matrix) SUNMatDestroy(matrix);
        if (y) N_VDestroy(y);
        if (context) SUNContext_Free(&context);
    }

    static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
        Impl& self = *static_cast<Impl*>(data);
        try {
            self.system->calcDerivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
        } catch (...) {
            self.error = std::current_exception();
            return -1;  // unrecoverable
        }
        const double* d = N_VGetArrayPointer(ydot);
        for (std::size_t i = 0; i < self.n; ++i)
            if (!std::isfinite(d[i])) return 1;  // recoverable: CVODE retries with a smaller step
        return 0;
    }

    static int roots(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
        Impl& self = *static_cast<Impl*>(data);
        try {
            self.system->calcWitnesses(t, N_VGetArrayPointer(y), g);
        } catch (...) {
            self.error = std::current_exception();
            return -1;
        }
        return 0;
    }

    static void errorHandler(int, const char* module, const char* function, char* msg, void* data) {
        Impl& self = *static_cast<Impl*>(data);
        self.message = std::string(module ? module : "") + "/" + (function ? function : "") + ": " +
                       (msg ? msg : "");
    }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const CvodeOptions& options)
    : system_(system), options_(options), impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.system = &system;
    m.n = system.getStateCount();
    m.nw = system.getWitnessCount();
    m.rootsFound.assign(m.nw, 0);
    if (m.n == 0) throw std::invalid_argument("CvodeIntegrator: the system has no states");
    if (!(options.relativeTolerance > 0) || !(options.absoluteTolerance > 0))
        throw InputError("integrator tolerances must be > 0 (rtol " +
                         std::to_string(options.relativeTolerance) + ", atol " +
                         std::to_string(options.absoluteTolerance) + ")");
    if (SUNContext_Create(nullptr, &m.context) != 0)
        throw NumericalError("SUNDIALS: SUNContext_Create failed");
    m.y = N_VNew_Serial(static_cast<sunindextype>(m.n), m.context);
    // Guard against a foreign N_Vector implementation (SimTKmath's old SUNDIALS copy).
    if (!m.y || N_VGetVectorID(m.y) != SUNDIALS_NVEC_SERIAL ||
        N_VGetLength(m.y) != static_cast<sunindextype>(m.n))
        throw NumericalError(
            "SUNDIALS: N_VNew_Serial returned a foreign or wrong-sized vector (link SUNDIALS "
            "statically with hidden symbols; see STACK.md)");
    m.cvode = CVodeCreate(CV_BDF, m.context);
    if (!m.cvode) throw NumericalError("SUNDIALS: CVodeCreate failed");
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::fail(int flag, const char* call) const {
    const Impl& m = *impl_;
    if (m.error) std::rethrow_exception(m.error);
    sunrealtype t = time_;
    CVodeGetCurrentTime(m.cvode, &t);
    std::ostringstream o;
    o.precision(9);
    char* name = CVodeGetReturnFlagName(flag);  // allocated by CVODE
    const std::string flagName = name ? name : "?";
    std::free(name);
    o << "CVODE " << call << " failed (" << flagName << ", flag " << flag << ") at t = " << t
      << " s";
    if (!m.message.empty()) o << ": " << m.message;
    o << "; state:";
    const double* y = N_VGetArrayPointer(m.y);
    for (std::size_t i = 0; i < m.n; ++i) o << " " << system_.getStateName(i) << " = " << y[i];
    throw NumericalError(o.str());
}

void CvodeIntegrator::initialize(double t0, const std::vector<double>& y0) {
    Impl& m = *impl_;
    if (y0.size() != m.n) throw std::invalid_argument("CvodeIntegrator: wrong state size");
    std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(m.y));
    int flag = 0;
    if (!initialized_) {
        if ((flag = CVodeInit(m.cvode, &Impl::rhs, t0, m.y)) < 0) fail(flag, "CVodeInit");
        CVodeSetErrHandlerFn(m.cvode, &Impl::errorHandler, &m);
        if ((flag = CVodeSetUserData(m.cvode, &m)) < 0) fail(flag, "CVodeSetUserData");
        if ((flag = CVodeSStolerances(m.cvode, options_.relativeTolerance,
                                      options_.absoluteTolerance)) < 0)
            fail(flag, "CVodeSStolerances");
        m.matrix = SUNDenseMatrix(static_cast<sunindextype>(m.n), static_cast<sunindextype>(m.n),
                                  m.context);
        m.solver = SUNLinSol_Dense(m.y, m.matrix, m.context);
        if (!m.matrix || !m.solver) throw NumericalError("SUNDIALS: dense linear solver failed");
        if ((flag = CVodeSetLinearSolver(m.cvode, m.solver, m.matrix)) < 0)
            fail(flag, "CVodeSetLinearSolver");
        if ((flag = CVodeSetMaxNumSteps(m.cvode, options_.maxSteps)) < 0)
            fail(flag, "CVodeSetMaxNumSteps");
        if (options_.maxStepSize > 0 && (flag = CVodeSetMaxStep(m.cvode, options_.maxStepSize)) < 0)
            fail(flag, "CVodeSetMaxStep");
        if (m.nw > 0) {
            if ((flag = CVodeRootInit(m.cvode, static_cast<int>(m.nw), &Impl::roots)) < 0)
                fail(flag, "CVodeRootInit");
            CVodeSetNoInactiveRootWarn(m.cvode);
        }
        initialized_ = true;
        time_ = t0;
    } else {
        reinitialize(t0, y0.data());
        --accumulated_.reinitializations;  // a restart by the caller, not an event
    }
    time_ = t0;
}

void CvodeIntegrator::reinitialize(double t, const double* y) {
    Impl& m = *impl_;
    accumulated_ = getStats();  // CVodeReInit zeroes CVODE's own counters
    std::copy(y, y + m.n, N_VGetArrayPointer(m.y));
    const int flag = CVodeReInit(m.cvode, t, m.y);
    if (flag < 0) fail(flag, "CVodeReInit");
    ++accumulated_.reinitializations;
    restarted_ = true;
}

IntegratorStats CvodeIntegrator::getStats() const {
    const Impl& m = *impl_;
    IntegratorStats s;
    // Until the next CVode call CVODE's counters (the linear solver's among them) may still hold
    // the values already added to accumulated_.
    if (!initialized_ || restarted_) return accumulated_;
    long v = 0, w = 0;
    CVodeGetNumSteps(m.cvode, &v), s.steps = v;
    CVodeGetNumRhsEvals(m.cvode, &v);
    CVodeGetNumLinRhsEvals(m.cvode, &w), s.rhsEvaluations = v + w;
    CVodeGetNumJacEvals(m.cvode, &v), s.jacobianEvaluations = v;
    CVodeGetNumErrTestFails(m.cvode, &v), s.errorTestFailures = v;
    CVodeGetNumNonlinSolvConvFails(m.cvode, &v), s.nonlinearConvergenceFailures = v;
    CVodeGetNumGEvals(m.cvode, &v), s.rootEvaluations = v;
    s += accumulated_;
    return s;
}

void CvodeIntegrator::advanceTo(double tout, std::vector<double>& y) {
    Impl& m = *impl_;
    if (!initialized_) throw std::logic_error("CvodeIntegrator: advanceTo before initialize");
    y.resize(m.n);
    while (time_ < tout) {
        const double next = system_.getNextScheduledTime(time_);
        int flag = 0;
        if (std::isfinite(next) && (flag = CVodeSetStopTime(m.cvode, next)) < 0)
            fail(flag, "CVodeSetStopTime");
        const double target = std::min(tout, std::isfinite(next) ? next : tout);
        sunrealtype tret = time_;
        m.error = nullptr;
        flag = CVode(m.cvode, target, m.y, &tret, CV_NORMAL);
        restarted_ = false;
        if (flag < 0) fail(flag, "CVode");
        time_ = tret;
        double* yp = N_VGetArrayPointer(m.y);
        std::vector<SystemEvent> acted;
        if (flag == CV_ROOT_RETURN) {
            if ((flag = CVodeGetRootInfo(m.cvode, m.rootsFound.data())) < 0)
                fail(flag, "CVodeGetRootInfo");
            try {
                acted = system_.handleWitnessEvents(time_, yp, m.rootsFound);
            } catch (...) {
                m.error = std::current_exception();
                fail(-1, "event handler");
            }
        } else if (flag == CV_TSTOP_RETURN || (std::isfinite(next) && time_ >= next)) {
            time_ = next;
            acted = system_.handleScheduledEvent(time_, yp);
            // Always restart at a scheduled time: the stop time is consumed.
            for (const SystemEvent& a : acted) events_.push_back({time_, a});
            reinitialize(time_, yp);
            continue;
        }
        for (const SystemEvent& a : acted) events_.push_back({time_, a});
        if (!acted.empty()) reinitialize(time_, yp);
    }
    std::copy(N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.y) + m.n, y.begin());
}

}  // namespace exotendon
