#pragma once
/// @file
/// The fast forward model (§8): the plantarflexor MTU, the clutched exo spring and, in free
/// mode, the foot, as an OdeSystem for CvodeIntegrator. Its right-hand side calls the same core
/// functions as the Simbody force elements (core/ContractionDynamics.h,
/// core/ActivationDynamics.h, core/ClutchEvents.h, forward/StrideSignals.h) and takes the path
/// from a PathTable sampled from the Simbody system, so it never realizes Simbody;
/// forward/SimbodyForwardModel.h is the Simbody system of record that it is tested against.
///
/// Continuous state (normalised for sensible tolerances):
///   prescribed mode: [L_CE/L_CE0, (a)]             θ(t), θ̇(t) from the data's spline;
///   free mode:       [θ, θ̇, L_CE/L_CE0, (a)]       θ [rad], θ̇ [rad/s];
/// a is a state only with an excitation input (activation dynamics); an activation input is used
/// as given. Discrete state: the contraction branch and the clutch (ClutchEventState).
/// Witnesses: [θ̇ (clutch turning points), w₀, w₁, w₂ (contraction branch)], then θ − θ_engage
/// and θ − θ_disengage for clutch events placed by angle (core/ClutchEvents.h). Scheduled
/// events: heel strikes at t_0 + k·T (k ≥ 1) for a periodic stride, and clutch events placed by
/// stride percentage (calcNextClutchTime).

#include <memory>
#include <string>
#include <vector>

#include "exotendon/core/ActivationDynamics.h"
#include "exotendon/core/ClutchEvents.h"
#include "exotendon/core/ContractionDynamics.h"
#include "exotendon/core/ExoDevice.h"
#include "exotendon/core/ModelParams.h"
#include "exotendon/forward/OdeSystem.h"
#include "exotendon/forward/PathTable.h"
#include "exotendon/forward/StrideSignals.h"
#include "exotendon/forward/UnitPath.h"

namespace exotendon {

enum class ForwardMode {
    Prescribed,  ///< θ(t) follows the data; only the muscle integrates
    Free         ///< the foot rotates under the moments of StrideSignals.h
};

/// Everything the forward model is made of besides geometry and data.
struct ForwardModelConfig {
    ForwardMode mode = ForwardMode::Prescribed;
    MuscleParams muscle{};
    ContractionOptions contraction;
    ActivationTimeConstants activationTimeConstants;
    NeuralSignal neural;     ///< activation or excitation input
    ClutchEventRule clutch;  ///< guard and timing of the clutch events
    /// the device of §11 (the linear spring of §5 is ExoDevice::linearSpring(K_EXO)); its
    /// ratchet, if any, takes `clutch`; in free mode its moment m_EXO acts on the foot
    ExoDevice device;
    double footInertia = 0;  ///< I_foot about the ankle [kg·m²] (free mode)
    PassiveExcessPolicy passiveExcess = PassiveExcessPolicy::Deviate;  ///< §6.4, §8 (free mode)
    /// the split triceps's gastrocnemius (§13.2): its path over the prescribed ankle and knee
    /// angles in place of the PathTable (prescribed mode only); null: the PathTable's (the lumped
    /// unit, the soleus)
    std::shared_ptr<const UnitPath> unitPath;
};

/// Every quantity of the model at one instant (SI; signs as in StrideSeries).
struct ForwardSample {
    double time, angle, angularVelocity;
    double mtuLength, momentArm, mtuVelocity;
    double fascicleLength, fascicleVelocity, activation, excitation;
    double tendonForce, passiveForce, activeForce, forceLength, forceVelocity;
    double exoForce, exoMoment;
    double exoPower;  ///< power the exo delivers, −m_EXO·θ̇ [W]
    bool exoEngaged;
    double pfMomentTotal, dfBaseline, dfCompensation;
    double externalMoment;  ///< M_ext of the free ankle (StrideSignals.h) [N·m]
    ContractionBranch branch;
};

class ForwardModel : public OdeSystem {
  public:
    ForwardModel(ForwardModelConfig config, std::shared_ptr<const PathTable> path,
                 std::shared_ptr<const StrideSignals> signals);

    std::size_t getStateCount() const override { return stateCount_; }
    std::size_t getWitnessCount() const override {
        return static_cast<std::size_t>(1 + kContractionWitnessCount +
                                        config_.clutch.angleWitnessCount());
    }
    std::string getStateName(std::size_t i) const override;
    void calcDerivative(double t, const double* y, double* ydot) override;
    void calcWitnesses(double t, const double* y, double* g) override;
    std::vector<SystemEvent> handleWitnessEvents(double t, double* y,
                                                 const std::vector<int>& crossing) override;
    double getNextScheduledTime(double t) const override;
    std::vector<SystemEvent> handleScheduledEvent(double t, double* y) override;
    /// Branch switches change the right-hand side; the clutch changes it in free mode only (the
    /// exo's moment moves the foot), where a heel strike that only re-arms it changes nothing.
    bool changesDynamics(const SystemEvent& event) const override;

    /// Initial continuous state at t0 [s]: θ, θ̇ from the data (free mode), fascicle length
    /// [m], activation [-] (used with an excitation input). Also sets the discrete state: the
    /// heel strike at t0 (clutch armed) and the starting contraction branch.
    std::vector<double> initialize(double t0, double fascicleLength, double activation);

    /// All quantities at (t, y) in the current discrete state.
    ForwardSample calcSample(double t, const double* y) const;
    /// The muscle's quantities of calcSample under prescribed kinematics, the same values: time,
    /// θ, θ̇, the path, excitation, activation and the contraction's fields (the exo and the
    /// ankle moments are left 0).
    ForwardSample calcMuscleSample(double t, const double* y) const;

    ContractionBranch getBranch() const { return branch_; }
    const ClutchEventState& getClutchState() const { return clutch_; }
    const ForwardModelConfig& getConfig() const { return config_; }
    const StrideSignals& getSignals() const { return *signals_; }

    /// index of θ in the state (free mode), of L_CE/L_CE0, of a (excitation input; else −1)
    int getAngleIndex() const { return config_.mode == ForwardMode::Free ? 0 : -1; }
    int getFascicleIndex() const { return fascicleIndex_; }
    int getActivationIndex() const { return activationIndex_; }

  private:
    // calcSample; with `muscleOnly` (prescribed kinematics' right-hand side) only the time,
    // angles, path, activation and contraction fields
    ForwardSample evaluate(double t, const double* y, bool muscleOnly) const;

    ForwardModelConfig config_;
    std::shared_ptr<const PathTable> path_;
    std::shared_ptr<const StrideSignals> signals_;
    std::size_t stateCount_;
    int fascicleIndex_, activationIndex_;
    bool neuralOnStrideKnots_;  // the neural signal shares the stride's located point
    // the neural input at t, located at `stridePoint` on the stride's knots
    double neuralAt(double t, const CubicSpline::Point& stridePoint) const;
    // L_MTU at the located point `p` and ankle angle θ [rad], rate θ̇ [rad/s]
    double mtuLengthAt(const CubicSpline::Point& p, double angle, double angularVelocity) const;
    ContractionBranch branch_ = ContractionBranch::Passive;
    ClutchEventState clutch_;
};

/// The event of a switch to contraction branch `to`, the witnesses that crossed `crossing`.
SystemEvent branchSwitchEvent(ContractionBranch to, const std::array<int, 3>& crossing);

/// The clutch's pieces of a forward model with the foot (ForwardModel, TricepsForwardModel): what
/// its events read of a sample, the exo's line (§5) at the foot's angle.
struct ClutchSample {
    double angle;      ///< θ [rad]
    double mtuLength;  ///< L_MTU of the line the exo acts along [m]
    double exoForce;   ///< F_EXO [N]
};
ClutchSample clutchSampleOf(const ForwardSample& s);
/// The event record of a clutch transition at a sample taken before it (`slackLength` L_EXO0
/// after an engagement [m]).
SystemEvent clutchEvent(ClutchTransition tr, const ClutchSample& before, double slackLength);
/// θ − θ_engage and θ − θ_disengage into g[0..] for the clutch events placed by angle
/// (rule.angleWitnessCount() of them).
void calcClutchAngleWitnesses(const ClutchEventRule& rule, double angle, double* g);
/// The turning-point witness crossed in `direction` (0: not) at t [s]; a transition joins `acted`.
void applyClutchTurn(const ClutchEventRule& rule, ClutchEventState& state, double t, int direction,
                     const ClutchSample& s, std::vector<SystemEvent>& acted);
/// The angle witnesses' crossings `crossing[0..]` (as calcClutchAngleWitnesses orders them).
void applyClutchAngleCrossings(const ClutchEventRule& rule, ClutchEventState& state, double t,
                               const int* crossing, const ClutchSample& s,
                               std::vector<SystemEvent>& acted);
/// The next clutch event placed by percentage or heel strike (periodic stride) after t [s].
double calcNextScheduledTime(const ClutchEventRule& rule, const ClutchEventState& state,
                             const StrideSignals& signals, double t);
/// The scheduled clutch event and heel strike due at t [s], acted on.
std::vector<SystemEvent> applyScheduledClutchEvents(const ClutchEventRule& rule,
                                                    ClutchEventState& state,
                                                    const StrideSignals& signals, double t,
                                                    const ClutchSample& s);
/// The device's F_EXO, m_EXO, P_EXO and engagement at sample `s` (its angle, L_MTU, r and V_MTU
/// of the exo's line set) and time t [s]: the stride percentage since `state`'s stride start
/// (`period` [s]; 0: none) for a powered profile, the clutch's state for a ratchet spring.
void applyExoOutput(const ExoDevice& device, const ClutchEventState& state, double period, double t,
                    ForwardSample& s);
/// Whether a clutch event changes the free foot's right-hand side (a heel strike that only
/// re-arms does not); false for events of other kinds.
bool clutchChangesFreeDynamics(const SystemEvent& event);

}  // namespace exotendon
