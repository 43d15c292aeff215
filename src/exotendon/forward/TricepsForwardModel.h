#pragma once
/// @file
/// The split triceps (§13.2) on the free foot (§8, mode b), fast engine: the soleus and the
/// gastrocnemius pull on the foot through their own ankle moment arms, the knee flexion
/// prescribed (forward/UnitPath.h), the exo on the lumped unit's line of action (§13.2: the
/// device keeps the lumped MTU's path, forward/PathTable.h). One set of equations with the
/// lumped free mode of forward/ForwardModel.h: the same core functions per unit (contraction
/// dynamics and its witnesses and branches), the same clutch pieces (ForwardModel.h) and the same
/// ankle equation (forward/StrideSignals.h) with Σ r_i·F_SEE,i in place of r·F_SEE:
///     I_foot·θ̈ = −r_SOL(θ)·F_SOL − r_A,GAS(θ, θ_K)·F_GAS − m_EXO + M_DF + M_ext,
/// M_DF and M_ext the lumped free mode's (calcAnkleMoments on the data's m_PF). The demand
/// max(0, m_PF − m_EXO) is shared by equal stress at the simulated posture (core/Triceps.h,
/// shareByEqualStress): each unit's share is the demand its series is classified against (as a
/// unit's under prescribed kinematics, no exo on its line), and under `compensate` the
/// dorsiflexors hold each unit's passive excess over its own share, Σ max(0, r_i·F_PE,i − m_i)
/// (with one unit the lumped mode's max(0, r·F_PE − demand)). The same M_ext holds: by equal-stress
/// sharing the units' inverse moments sum to the lumped demand max(0, m_PF − m_EXO) at every
/// sample, so at K_EXO = 0 with both units at their split inverse activation (and no passive
/// excess) θ̈ = θ̈_data and θ follows the data.
///
/// Continuous state: [θ, θ̇, L_CE,SOL/L_CE0,SOL, L_CE,GAS/L_CE0,GAS]; each unit's activation is
/// an activation input (its split inverse replay's, used as given). Discrete state: each unit's
/// contraction branch, the clutch. Witnesses: [θ̇, the soleus's three, the gastrocnemius's three],
/// then the clutch's angle witnesses.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "exotendon/core/CubicSpline.h"
#include "exotendon/forward/ForwardModel.h"

namespace exotendon {

/// One unit of the split triceps on the free foot.
struct TricepsForwardUnit {
    MuscleParams muscle{};
    std::shared_ptr<const PathTable> path;     ///< its path of θ (the soleus)
    std::shared_ptr<const UnitPath> unitPath;  ///< or over θ and θ_K (the gastrocnemius)
    NeuralSignal activation;                   ///< its activation input, on the stride's knots
};

class TricepsForwardModel : public OdeSystem {
  public:
    static constexpr std::size_t kUnits = 2;  ///< soleus, gastrocnemius

    /// `foot`: the mode (Free), contraction options, clutch rule, device, foot inertia and passive
    /// policy (its muscle is the lumped unit's, whose path `exoLine` the exo acts along).
    TricepsForwardModel(ForwardModelConfig foot, std::array<TricepsForwardUnit, kUnits> units,
                        std::shared_ptr<const PathTable> exoLine,
                        std::shared_ptr<const StrideSignals> signals);

    std::size_t getStateCount() const override { return 2 + kUnits; }
    std::size_t getWitnessCount() const override {
        return 1 + kUnits * kContractionWitnessCount +
               static_cast<std::size_t>(foot_.clutch.angleWitnessCount());
    }
    std::string getStateName(std::size_t i) const override;
    void calcDerivative(double t, const double* y, double* ydot) override;
    void calcWitnesses(double t, const double* y, double* g) override;
    std::vector<SystemEvent> handleWitnessEvents(double t, double* y,
                                                 const std::vector<int>& crossing) override;
    double getNextScheduledTime(double t) const override;
    std::vector<SystemEvent> handleScheduledEvent(double t, double* y) override;
    bool changesDynamics(const SystemEvent& event) const override;

    /// Initial state at t0 [s]: θ, θ̇ from the data, each unit's fascicle length [m]; sets the
    /// heel strike at t0 and each unit's starting branch.
    std::vector<double> initialize(double t0, const std::array<double, kUnits>& fascicleLength);

    /// Every quantity at (t, y): each unit's sample (its path, contraction, activation and its
    /// share's moments; the exo 0: it is on neither unit's line) and the foot's (θ, θ̇, the exo's
    /// line and its force, moment and power, M_DF, M_ext; its muscle fields 0).
    struct Sample {
        std::array<ForwardSample, kUnits> units;
        ForwardSample foot;
    };
    Sample calcSample(double t, const double* y) const;

  private:
    // unit u's path, activation and contraction at (t, y), `p` t located
    ForwardSample unitSample(std::size_t u, double t, const CubicSpline::Point& p,
                             const double* y) const;
    // the exo on the lumped line and the foot's moments into `out.foot`, the units' shares of
    // the demand into their samples
    void addMoments(Sample& out, const StrideSignals::Values& data) const;

    ForwardModelConfig foot_;
    std::array<TricepsForwardUnit, kUnits> units_;
    std::shared_ptr<const PathTable> exoLine_;
    std::shared_ptr<const StrideSignals> signals_;
    std::array<ContractionBranch, kUnits> branches_{};
    ClutchEventState clutch_;
};

}  // namespace exotendon
