#pragma once
/// @file
/// First-order activation dynamics and prescribed neural signals (§8).
///
/// Theory. Excitation u(t) ∈ [0, 1] (the neural drive) is low-pass filtered into activation
/// a ∈ [0, 1] by a first-order equation with a faster time constant when activation rises than
/// when it falls:
///     da/dt = (u − a)/τ,   τ = τ_act if u > a, else τ_deact.
/// This is OpenSim's FirstOrderMuscleActivationDynamics (the form of Zajac 1989, CRC Crit Rev
/// Biomed Eng 17:359, with separate activation/deactivation constants as in Winters 1995,
/// Ann Biomed Eng 23:359), with its default constants τ_act = 10 ms and τ_deact = 40 ms (also
/// the defaults of OpenSim's Millard2012EquilibriumMuscle; Thelen 2003 used 15/50 ms for older
/// adults). The right-hand side is continuous in (u, a): at u = a both branches give 0.
///
/// An *activation* signal is used as given (no dynamics); an *excitation* signal passes through
/// the equation above. Both are tabulated (time, value) and interpolated by a cubic spline
/// (periodic when the stride is), clamped to [0, 1] because a spline may overshoot between
/// samples.

#include <algorithm>
#include <memory>
#include <vector>

#include "exotendon/core/CubicSpline.h"

namespace exotendon {

/// Time constants of the activation dynamics [s].
struct ActivationTimeConstants {
    double activation = 0.010;    ///< τ_act: rising activation [s]
    double deactivation = 0.040;  ///< τ_deact: falling activation [s]
};

/// da/dt [1/s] for excitation u and activation a (both [-]).
inline double calcActivationRate(const ActivationTimeConstants& tau, double excitation,
                                 double activation) {
    const double t = excitation > activation ? tau.activation : tau.deactivation;
    return (excitation - activation) / t;
}

/// What a tabulated neural signal means.
enum class NeuralSignalKind {
    Activation,  ///< a(t) directly, no dynamics
    Excitation   ///< u(t), filtered by the activation dynamics
};

/// A neural signal of time: samples (time [s], value [-]) interpolated by a cubic spline and
/// clamped to [0, 1]. Cheap to copy (the spline is shared and immutable).
class NeuralSignal {
  public:
    NeuralSignal() = default;
    /// `time` strictly increasing, at least 4 samples; `periodic` wraps with `period` [s]
    /// (> time span). Throws std::invalid_argument as CubicSpline does.
    NeuralSignal(NeuralSignalKind kind, std::vector<double> time, std::vector<double> value,
                 bool periodic, double period)
        : kind_(kind),
          spline_(std::make_shared<const CubicSpline>(std::move(time), std::move(value), periodic,
                                                      period)) {}

    NeuralSignalKind getKind() const { return kind_; }
    bool isExcitation() const { return kind_ == NeuralSignalKind::Excitation; }
    bool empty() const { return !spline_; }
    /// the signal at time t [s], clamped to [0, 1]
    double getValue(double t) const { return std::clamp((*spline_)(t), 0.0, 1.0); }
    const CubicSpline& getSpline() const { return *spline_; }  ///< the interpolating spline

  private:
    NeuralSignalKind kind_ = NeuralSignalKind::Activation;
    std::shared_ptr<const CubicSpline> spline_;
};

}  // namespace exotendon
