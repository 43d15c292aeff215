#include "exotendon/forward/CvodeIntegrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>

#include "exotendon/core/Errors.h"
#include "exotendon/core/Format.h"
#include "exotendon/forward/ShortVectorOps.h"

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
    N_Vector y = nullptr;   // CVODE's output: the state at its last return
    N_Vector yi = nullptr;  // interpolated outputs (one-step mode)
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
        if (yi) N_VDestroy(yi);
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
    if (m.n == 0) throw SettingError("system", "0 states", "CvodeIntegrator: needs a state");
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
    // CVODE's internal vectors are clones of this one: its fused operations (a linear
    // combination of the Nordsieck array in one call instead of one call per term) then serve
    // the whole integration.
    if (N_VEnableFusedOps_Serial(m.y, SUNTRUE) != 0)
        throw NumericalError("SUNDIALS: N_VEnableFusedOps_Serial failed");
    // ... and the short-vector versions of the most called operations (the same bits)
    installShortVectorOps(m.y);
    m.yi = N_VClone(m.y);
    if (!m.yi) throw NumericalError("SUNDIALS: N_VClone failed");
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
    if (y0.size() != m.n)
        throw SettingError("y0", std::to_string(y0.size()) + " values",
                           "CvodeIntegrator::initialize: expected one per state of the system (" +
                               std::to_string(m.n) + ")");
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
        if (options_.jacobianEvalFrequency > 0 &&
            (flag = CVodeSetJacEvalFrequency(m.cvode, options_.jacobianEvalFrequency)) < 0)
            fail(flag, "CVodeSetJacEvalFrequency");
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
    time_ = reached_ = t0;
    pending_ = Pending::None;
    current_ = y0;
    startTime_ = t0;
    startSteps_ = stepsSoFar();
    startEvents_ = events_.size();
}

long CvodeIntegrator::stepsSoFar() const {
    long steps = 0;
    if (initialized_ && !restarted_) CVodeGetNumSteps(impl_->cvode, &steps);
    return accumulated_.steps + steps;
}

void CvodeIntegrator::checkWorkBounds() const {
    const double span = std::max(0.0, reached_ - startTime_);
    const long steps = stepsSoFar() - startSteps_;
    if (static_cast<double>(steps) >
        static_cast<double>(options_.maxSteps) + options_.maxStepsPerSecond * span)
        failBound("internal steps", steps, options_.maxSteps, options_.maxStepsPerSecond,
                  "the steps shrink without end (the tolerances cannot be met, or the dynamics "
                  "are stiff there)");
    const long events = static_cast<long>(events_.size() - startEvents_);
    if (static_cast<double>(events) >
        static_cast<double>(options_.maxEvents) + options_.maxEventsPerSecond * span)
        failBound("events", events, options_.maxEvents, options_.maxEventsPerSecond,
                  "the witnesses chatter: an event, a restart and another event a step later, "
                  "which the data do not call for (loose tolerances let a contraction witness "
                  "cross zero and back)");
}

void CvodeIntegrator::failBound(const char* what, long count, long base, double perSecond,
                                const std::string& cause) const {
    std::ostringstream o;
    o.precision(9);
    o << "CVODE: " << count << " " << what << " from t = " << startTime_ << " s to t = " << reached_
      << " s, more than the run's bound of " << base << " + " << perSecond
      << " per simulated second: " << cause << "; rtol " << options_.relativeTolerance << ", atol "
      << options_.absoluteTolerance;
    if (!events_.empty()) o << "; the last event at t = " << events_.back().time << " s";
    throw NumericalError(o.str());
}

void CvodeIntegrator::reinitialize(double t, const double* y) {
    Impl& m = *impl_;
    accumulated_ = getStats();  // CVodeReInit zeroes CVODE's own counters
    std::copy(y, y + m.n, N_VGetArrayPointer(m.y));
    const int flag = CVodeReInit(m.cvode, t, m.y);
    if (flag < 0) fail(flag, "CVodeReInit");
    ++accumulated_.reinitializations;
    restarted_ = true;
    time_ = reached_ = t;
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
    // a call out of order by the integrator's owner, the library's own code: an internal invariant
    if (!initialized_) throw std::logic_error("CvodeIntegrator: advanceTo before initialize");
    y.resize(impl_->n);
    if (!(tout > time_)) {  // nothing to integrate: the current state
        y = current_;
        return;
    }
    integrate({tout}, tout,
              [&](std::size_t, double, const double* v) { std::copy(v, v + impl_->n, y.begin()); });
}

void CvodeIntegrator::integrate(const std::vector<double>& times, double tEnd,
                                const Output& output) {
    // a call out of order by the integrator's owner, the library's own code: an internal invariant
    if (!initialized_) throw std::logic_error("CvodeIntegrator: integrate before initialize");
    if (!(tEnd >= time_))
        throw SettingError(
            "tEnd", formatNumber(tEnd),
            "CvodeIntegrator::integrate: before the current time " + formatNumber(time_));
    for (std::size_t i = 0; i < times.size(); ++i)
        if (!(times[i] >= (i == 0 ? time_ : times[i - 1])) || !(times[i] <= tEnd))
            throw SettingError("times", formatNumber(times[i]),
                               "CvodeIntegrator::integrate: output times must be non-decreasing "
                               "within [now, {tEnd}] (time " +
                                   std::to_string(i + 1) + ")");
    if (options_.outputMode == CvodeOutputMode::Normal)
        integrateNormal(times, tEnd, output);
    else
        integrateOneStep(times, tEnd, output);
}

// The former loop: one CVode call in CV_NORMAL mode per output time, with the stop times of the
// scheduled events; CVODE interpolates at the output time and checks the roots up to it.
void CvodeIntegrator::integrateNormal(const std::vector<double>& times, double tEnd,
                                      const Output& output) {
    Impl& m = *impl_;
    std::size_t i = 0;
    for (;;) {
        for (; i < times.size() && times[i] <= time_; ++i) output(i, times[i], current_.data());
        if (time_ >= tEnd) return;
        const double tout = i < times.size() ? times[i] : tEnd;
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
            time_ = reached_ = tret;
            checkWorkBounds();
            if (flag == CV_ROOT_RETURN) {
                if ((flag = CVodeGetRootInfo(m.cvode, m.rootsFound.data())) < 0)
                    fail(flag, "CVodeGetRootInfo");
                pending_ = Pending::Root;
                handleReachedEvent();
            } else if (flag == CV_TSTOP_RETURN || (std::isfinite(next) && time_ >= next)) {
                reached_ = next;
                pending_ = Pending::Stop;
                handleReachedEvent();
            }
        }
        const double* yp = N_VGetArrayPointer(m.y);
        current_.assign(yp, yp + m.n);
    }
}

// One internal step per CVode call (CV_ONE_STEP); the outputs inside the step just taken are
// interpolated on its polynomial (CVodeGetDky), those at an event's time come after the event.
void CvodeIntegrator::integrateOneStep(const std::vector<double>& times, double tEnd,
                                       const Output& output) {
    Impl& m = *impl_;
    std::size_t i = 0;
    double* buffer = N_VGetArrayPointer(m.yi);
    // the outputs before `limit` (and at it when `inclusive`), all within [time_, reached_]
    const auto emit = [&](double limit, bool inclusive) {
        for (; i < times.size() && (times[i] < limit || (inclusive && times[i] == limit)); ++i) {
            if (times[i] == time_) {
                output(i, times[i], current_.data());
            } else {
                interpolate(times[i], buffer);
                output(i, times[i], buffer);
            }
        }
    };
    for (;;) {
        if (reached_ > time_ || pending_ != Pending::None) {
            if (reached_ > tEnd) {  // tEnd lies inside the last step, before its end (or event)
                emit(tEnd, true);
                if (tEnd > time_) {
                    interpolate(tEnd, current_.data());
                    time_ = tEnd;
                }
                return;
            }
            emit(reached_, pending_ == Pending::None);  // an event comes before outputs at its time
            if (pending_ != Pending::None) {
                handleReachedEvent();
            } else {
                time_ = reached_;
                const double* yp = N_VGetArrayPointer(m.y);
                current_.assign(yp, yp + m.n);
            }
        }
        emit(time_, true);
        if (time_ >= tEnd) return;
        const double next = system_.getNextScheduledTime(time_);
        int flag = 0;
        if (std::isfinite(next) && (flag = CVodeSetStopTime(m.cvode, next)) < 0)
            fail(flag, "CVodeSetStopTime");
        // tout only sets the first step after a (re)start (CVODE's initial step estimate): the
        // next output or event, as a CV_NORMAL call would have it
        double tout = i < times.size() ? times[i] : tEnd;
        if (std::isfinite(next)) tout = std::min(tout, next);
        sunrealtype tret = time_;
        m.error = nullptr;
        flag = CVode(m.cvode, tout, m.y, &tret, CV_ONE_STEP);
        restarted_ = false;
        if (flag < 0) fail(flag, "CVode");
        reached_ = tret;
        checkWorkBounds();
        if (flag == CV_ROOT_RETURN) {
            if ((flag = CVodeGetRootInfo(m.cvode, m.rootsFound.data())) < 0)
                fail(flag, "CVodeGetRootInfo");
            pending_ = Pending::Root;
        } else if (flag == CV_TSTOP_RETURN || (std::isfinite(next) && tret >= next)) {
            reached_ = next;
            pending_ = Pending::Stop;
        }
    }
}

void CvodeIntegrator::interpolate(double t, double* y) const {
    const Impl& m = *impl_;
    if (t == reached_) {  // CVODE's own return value there
        const double* yp = N_VGetArrayPointer(m.y);
        std::copy(yp, yp + m.n, y);
        return;
    }
    const int flag = CVodeGetDky(m.cvode, t, 0, m.yi);
    if (flag < 0) fail(flag, "CVodeGetDky");
    const double* yi = N_VGetArrayPointer(m.yi);
    if (yi != y) std::copy(yi, yi + m.n, y);
}

void CvodeIntegrator::handleReachedEvent() {
    Impl& m = *impl_;
    time_ = reached_;
    double* yp = N_VGetArrayPointer(m.y);
    std::vector<SystemEvent> acted;
    const Pending what = pending_;
    pending_ = Pending::None;
    try {
        acted = what == Pending::Root ? system_.handleWitnessEvents(time_, yp, m.rootsFound)
                                      : system_.handleScheduledEvent(time_, yp);
    } catch (...) {
        m.error = std::current_exception();
        fail(-1, "event handler");
    }
    // Restart where an event changed the dynamics; otherwise go on (a stop time, once reached,
    // is consumed: CVODE continues past it).
    bool restart = false;
    for (const SystemEvent& a : acted) {
        events_.push_back({time_, a});
        restart = restart || system_.changesDynamics(a);
    }
    if (restart) reinitialize(time_, yp);
    current_.assign(yp, yp + m.n);
    checkWorkBounds();
}

}  // namespace exotendon
