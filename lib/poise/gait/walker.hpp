#pragma once
// One walker of any model (kneed, compass, simplest) on a ground, simulated step after step; and the
// step-to-step (Poincaré) map on the post-heel-strike section used for limit cycles.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "poise/gait/compass_gait.hpp"
#include "poise/gait/ground.hpp"
#include "poise/gait/kneed_walker.hpp"
#include "poise/gait/simplest_walker.hpp"
#include "poise/gait/step.hpp"

namespace poise::gait {

/// Walker model.
enum class ModelType { Kneed, Compass, Simplest };

/// "kneed", "compass", "simplest".
std::string to_string(ModelType model);

/// Immutable description of a walker and its ground.
struct Walker {
  ModelType model = ModelType::Kneed;
  KneedModel kneed = make_kneed_model(table41_normal());  ///< kneed only
  HipGains gains;                                          ///< kneed only
  CompassModel compass = make_compass_model(CompassParams{});  ///< compass only
  SimplestParams simplest;                                 ///< simplest only (its own slope; ground unused)
  Ground ground;                                           ///< kneed and compass
};

/// State at the start of a step (just after heel strike): kneed θ, θ̇ (3 each, θ3 = θ2 after heel strike);
/// compass (θ1, θ2) and rates; simplest (θ, φ) and (θ̇, φ̇).
struct WalkState {
  VecN theta;
  VecN theta_dot;
};

/// Result of a walk of several steps.
struct WalkResult {
  std::vector<StepRecord> steps;   ///< completed steps
  bool fell = false;
  FallReason fall = FallReason::None;
  int fall_step = -1;              ///< 0-based index of the step in which the walker fell
  double total_time = 0;           ///< time simulated (completed steps + the failed one)
  std::vector<Sample> samples;     ///< trajectory when StepOptions::record
  std::vector<WalkState> starts;   ///< state at the start of each step (steps.size() + 1 entries)
  std::vector<Eigen::Vector2d> contacts;  ///< stance-foot position of each step, in W
  double power_repo = 0;   ///< Σ∫|u θ̇2| dt / total time of the completed steps [W] (the thesis' formula)
  double power_hip = 0;    ///< Σ∫|u (θ̇1 − θ̇2)| dt / total time [W] (physical hip power)
};

/// Simulates up to `steps` steps from `initial`; stops at the first fall.
/// \throws poise::InvalidArgument if the state sizes do not fit the model.
WalkResult walk(const Walker& walker, const WalkState& initial, int steps, const StepOptions& opt);

/// One step from `state` with the stance foot at p_WS.
StepOutcome walker_step(const Walker& walker, const WalkState& state, const Eigen::Vector2d& p_WS,
                        const StepOptions& opt, double t_start, int step_index);

/// Dimension of the section coordinates: kneed 5 (θ1, θ2 = θ3, θ̇1, θ̇2, θ̇3), compass 4, simplest 2 (θ, θ̇).
int section_dim(const Walker& walker);

/// Section coordinates of a start-of-step state, and back (the dependent coordinates restored).
Eigen::VectorXd to_section(const Walker& walker, const WalkState& state);
WalkState from_section(const Walker& walker, const Eigen::VectorXd& x);

/// True when the step-to-step map does not depend on where the walker stands (level, incline; simplest).
bool is_translation_invariant(const Walker& walker);

/// Default start of a walk: kneed θ = (π − 0.14, 0.14, 0.14), θ̇ = (1.0542, 0, 0) (theory §5.1);
/// compass and simplest: a state near their period-one cycle on a few-degree slope.
WalkState default_initial_state(const Walker& walker);

}  // namespace poise::gait
