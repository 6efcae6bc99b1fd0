#include "poise/gait/walker.hpp"

#include <cmath>
#include <initializer_list>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"

namespace poise::gait {

namespace {

VecN vec(std::initializer_list<double> v) {
  VecN x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) {
    x(i++) = d;
  }
  return x;
}
}  // namespace


std::string to_string(FallReason reason) {
  switch (reason) {
    case FallReason::None:
      return "none";
    case FallReason::HipTooLow:
      return "hip-too-low";
    case FallReason::StancePastHorizontal:
      return "stance-past-horizontal";
    case FallReason::NoKneeStrike:
      return "no-knee-strike";
    case FallReason::NoHeelStrike:
      return "no-heel-strike";
    case FallReason::BackwardStep:
      return "backward-step";
  }
  return "?";
}


std::string to_string(ModelType model) {
  switch (model) {
    case ModelType::Kneed:
      return "kneed";
    case ModelType::Compass:
      return "compass";
    case ModelType::Simplest:
      return "simplest";
  }
  return "?";
}


StepOutcome walker_step(const Walker& walker, const WalkState& state, const Eigen::Vector2d& p_WS,
                        const StepOptions& opt, double t_start, int step_index) {
  switch (walker.model) {
    case ModelType::Kneed:
      POISE_CHECK_SIZE(state.theta.size(), 3);
      POISE_CHECK_SIZE(state.theta_dot.size(), 3);
      return kneed_step(walker.kneed, walker.gains, walker.ground, p_WS, state.theta, state.theta_dot, opt,
                        t_start, step_index);
    case ModelType::Compass:
      POISE_CHECK_SIZE(state.theta.size(), 2);
      POISE_CHECK_SIZE(state.theta_dot.size(), 2);
      return compass_step(walker.compass, walker.ground, p_WS, state.theta, state.theta_dot, opt, t_start,
                          step_index);
    case ModelType::Simplest: {
      POISE_CHECK_SIZE(state.theta.size(), 2);
      POISE_CHECK_SIZE(state.theta_dot.size(), 2);
      StepOutcome o = simplest_step(walker.simplest,
                                    Eigen::Vector4d(state.theta(0), state.theta(1), state.theta_dot(0),
                                                    state.theta_dot(1)),
                                    opt, t_start, step_index);
      o.record.p_WS_next += p_WS;
      for (auto& s : o.samples) {
        s.p_WS = p_WS;
      }
      return o;
    }
  }
  throw InternalError("unknown walker model");
}


WalkResult walk(const Walker& walker, const WalkState& initial, int steps, const StepOptions& opt) {
  POISE_CHECK_ARG(steps >= 0, "the number of steps must be >= 0");
  WalkResult res;
  WalkState state = initial;
  Eigen::Vector2d p_WS = Eigen::Vector2d::Zero();
  res.starts.push_back(state);
  res.contacts.push_back(p_WS);
  double work_repo = 0, work_hip = 0, t_done = 0;
  for (int k = 0; k < steps; ++k) {
    StepOutcome o = walker_step(walker, state, p_WS, opt, res.total_time, k);
    res.samples.insert(res.samples.end(), o.samples.begin(), o.samples.end());
    if (o.fall != FallReason::None) {
      res.fell = true;
      res.fall = o.fall;
      res.fall_step = k;
      res.total_time += o.t_end;
      break;
    }
    res.total_time += o.record.time;
    t_done += o.record.time;
    work_repo += o.record.work_repo;
    work_hip += o.record.work_hip_abs;
    state = WalkState{o.record.theta_plus, o.record.theta_dot_plus};
    p_WS = o.record.p_WS_next;
    res.steps.push_back(o.record);
    res.starts.push_back(state);
    res.contacts.push_back(p_WS);
  }
  if (t_done > 0) {
    res.power_repo = work_repo / t_done;
    res.power_hip = work_hip / t_done;
  }
  return res;
}


int section_dim(const Walker& walker) {
  switch (walker.model) {
    case ModelType::Kneed:
      return 5;
    case ModelType::Compass:
      return 4;
    case ModelType::Simplest:
      return 2;
  }
  return 0;
}


Eigen::VectorXd to_section(const Walker& walker, const WalkState& s) {
  Eigen::VectorXd x(section_dim(walker));
  switch (walker.model) {
    case ModelType::Kneed:
      x << s.theta(0), s.theta(1), s.theta_dot(0), s.theta_dot(1), s.theta_dot(2);
      break;
    case ModelType::Compass:
      x << s.theta(0), s.theta(1), s.theta_dot(0), s.theta_dot(1);
      break;
    case ModelType::Simplest:
      x << s.theta(0), s.theta_dot(0);
      break;
  }
  return x;
}


WalkState from_section(const Walker& walker, const Eigen::VectorXd& x) {
  POISE_CHECK_SIZE(x.size(), section_dim(walker));
  WalkState s;
  switch (walker.model) {
    case ModelType::Kneed:
      s.theta = vec({x(0), x(1), x(1)});
      s.theta_dot = vec({x(2), x(3), x(4)});
      break;
    case ModelType::Compass:
      s.theta = vec({x(0), x(1)});
      s.theta_dot = vec({x(2), x(3)});
      break;
    case ModelType::Simplest: {
      // just after heel strike φ = 2θ and φ̇ = (1 − cos 2θ) θ̇
      s.theta = vec({x(0), 2 * x(0)});
      s.theta_dot = vec({x(1), (1 - std::cos(2 * x(0))) * x(1)});
      break;
    }
  }
  return s;
}


bool is_translation_invariant(const Walker& walker) {
  return walker.model == ModelType::Simplest || walker.ground.type != GroundType::Circle;
}


WalkState default_initial_state(const Walker& walker) {
  WalkState s;
  switch (walker.model) {
    case ModelType::Kneed:
      s.theta = vec({kPi - 0.14, 0.14, 0.14});
      s.theta_dot = vec({7.53 * 0.14, 0, 0});
      break;
    case ModelType::Compass:
      // near the period-one cycle of the §5.4 parameters on a 3° descending slope
      s.theta = vec({2.9229, 0.3234});
      s.theta_dot = vec({1.0924, 0.3774});
      break;
    case ModelType::Simplest: {
      Eigen::VectorXd x(2);
      x << 0.2, -0.2;
      s = from_section(walker, x);
      break;
    }
  }
  return s;
}

}  // namespace poise::gait
