#pragma once
// Per-step results, trajectory samples and options shared by every walker model of the gait module.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "poise/gait/chain.hpp"
#include "poise/gait/integrate.hpp"

namespace poise::gait {

/// Why a walk stopped early.
enum class FallReason {
  None,                  ///< did not fall
  HipTooLow,             ///< hip height above the stance foot below the threshold
  StancePastHorizontal,  ///< stance leg rotated past the horizontal
  NoKneeStrike,          ///< knee never locked within the time limit (kneed walker)
  NoHeelStrike,          ///< swing foot never reached the ground within the time limit
  BackwardStep           ///< the swing foot landed behind the stance foot
};

/// Text name of a fall reason ("none", "hip-too-low", ...).
std::string to_string(FallReason reason);

/// Options of a simulated step.
struct StepOptions {
  OdeOptions ode;                     ///< integrator tolerances, event tolerance, time limit per phase
  double hip_min_fraction = 0.7;      ///< fall if hip height < this × stance-leg length [-]
  bool record = false;                ///< keep trajectory samples
  double sample_dt = 0.005;           ///< sample spacing of the recorded trajectory [s] (model time)
  double min_step_fraction = 0.02;    ///< heel strikes with |p_SF| below this × leg length are ignored [-]
};

/// One trajectory sample (model units: SI for kneed/compass, nondimensional for the simplest walker).
struct Sample {
  double t = 0;        ///< time since the walk started
  int step = 0;        ///< 0-based step index
  int phase = 1;       ///< 1 knee free / single phase, 2 knee locked
  VecN theta;          ///< absolute link angles (kneed: 3 with θ3 = θ2 in phase 2; compass: 2; simplest: θ, φ)
  VecN theta_dot;      ///< their rates
  Eigen::Vector2d p_WS = Eigen::Vector2d::Zero();  ///< stance foot in W
  double foot_height = 0;  ///< swing-foot height above the ground
  double hip_vx = 0;       ///< hip velocity along x of W
  double u = 0;            ///< hip torque (kneed phase 1) [N m]
};

/// Results of one step (heel strike to heel strike).
struct StepRecord {
  double time = 0;         ///< duration from the start of the step to the heel strike
  double knee_strike = std::numeric_limits<double>::quiet_NaN();  ///< knee-strike time from the step start
  double length = 0;       ///< distance between the old and the new contact point
  double clearance = 0;    ///< largest swing-foot height above the ground during the step
  double min_foot_height = 0;  ///< lowest swing-foot height in the step (< 0: scuffing, ignored as the thesis)
  double hip_vx_min = 0;   ///< extremes of the hip velocity along x of W
  double hip_vx_max = 0;
  double work_repo = 0;    ///< ∫|u θ̇2| dt over the step (the thesis' "actuation power" numerator) [J]
  double work_hip_abs = 0; ///< ∫|u (θ̇1 − θ̇2)| dt, physical absolute hip work [J]
  double work_hip = 0;     ///< ∫u (θ̇1 − θ̇2) dt, net hip work on the walker [J]
  double work_damping = 0; ///< ∫G (θ̇2 − θ̇3)² dt, dissipated in the knee damper [J]
  Eigen::Vector2d p_WS_next = Eigen::Vector2d::Zero();  ///< new stance foot in W
  VecN theta_minus, theta_dot_minus;  ///< just before heel strike (old labelling)
  VecN theta_plus, theta_dot_plus;    ///< just after heel strike (new labelling)
  VecN knee_theta, knee_rate_minus, knee_rate_plus;  ///< kneed: state at the knee strike
  Eigen::Vector2d heel_impulse = Eigen::Vector2d::Zero();  ///< ground impulse at heel strike (W)
};

/// Outcome of one step.
struct StepOutcome {
  StepRecord record;
  FallReason fall = FallReason::None;
  double t_end = 0;              ///< time reached when the step ended (fall or heel strike), from its start
  std::vector<Sample> samples;   ///< when StepOptions::record
};

}  // namespace poise::gait
