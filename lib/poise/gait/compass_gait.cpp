#include "poise/gait/compass_gait.hpp"

#include <algorithm>
#include <cmath>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"

namespace poise::gait {

CompassModel make_compass_model(const CompassParams& p) {
  POISE_CHECK_ARG(p.m >= 0 && p.mH >= 0 && p.m + p.mH > 0, "masses must be >= 0, not both 0");
  POISE_CHECK_ARG(p.a > 0 && p.b > 0, "a and b must be positive");
  POISE_CHECK_ARG(p.g > 0, "gravity must be positive");
  CompassModel m;
  m.params = p;
  const double l = p.a + p.b;
  m.chain = make_chain({{p.m, 0, p.a, l, p.mH}, {p.m, 0, p.b, l, 0}}, p.g);
  return m;
}


std::pair<VecN, VecN> compass_heel_strike(const CompassModel& model, const VecN& theta, const VecN& theta_dot) {
  POISE_CHECK_SIZE(theta.size(), 2);
  POISE_CHECK_SIZE(theta_dot.size(), 2);
  const Eigen::Vector2d v_F = joint_velocity(model.chain, theta, theta_dot, 1);
  const VecN theta_plus = vec2(kPi + theta(1), theta(0) - kPi);
  const VecN rates_minus = vec2(theta_dot(1), theta_dot(0));
  // symmetric legs: the relabelled chain has the same coefficients (hip mass at the tip of link 1)
  return {theta_plus, pinned_impact(model.chain, theta_plus, rates_minus, v_F)};
}


double compass_energy(const CompassModel& model, const VecN& theta, const VecN& theta_dot) {
  return kinetic_energy(model.chain, theta, theta_dot) + potential_energy(model.chain, theta);
}


StepOutcome compass_step(const CompassModel& model, const Ground& ground, const Eigen::Vector2d& p_WS,
                         const VecN& theta, const VecN& theta_dot, const StepOptions& opt, double t_start,
                         int step_index) {
  POISE_CHECK_SIZE(theta.size(), 2);
  POISE_CHECK_SIZE(theta_dot.size(), 2);
  const double l = model.params.a + model.params.b;
  StepOutcome out;
  StepRecord& rec = out.record;
  double clearance = -1e300, min_h = 1e300, vx_min = 1e300, vx_max = -1e300;
  double next_sample = 0;

  auto fall_check = [&](double th1) {
    if (std::abs(th1 - kPi) > kPi / 2) {
      return FallReason::StancePastHorizontal;
    }
    if (-l * std::cos(th1) < opt.hip_min_fraction * l) {
      return FallReason::HipTooLow;
    }
    return FallReason::None;
  };
  const OdeRhs rhs = [&](const OdeState& x, OdeState& dx, double) {
    const VecN th = vec2(x[0], x[1]);
    const VecN thd = vec2(x[2], x[3]);
    const VecN thdd = mass_matrix(model.chain, th).ldlt().solve(-bias_forces(model.chain, th, thd));
    dx.fill(0);
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = thdd(0);
    dx[3] = thdd(1);
  };
  const double min_len = opt.min_step_fraction * l;
  auto foot_event = [&](double, const OdeState& x) {
    return ground_height(ground, p_WS, joint_position(model.chain, vec2(x[0], x[1]), 1));
  };
  // heel strike only with the swing foot ahead (−x) of the stance foot: mid-swing scuffing is ignored
  auto foot_ahead = [&](double, const OdeState& x) {
    return joint_position(model.chain, vec2(x[0], x[1]), 1).x() < -min_len;
  };
  auto sample = [&](const OdeState& x) {
    Sample s;
    s.theta = vec2(x[0], x[1]);
    s.theta_dot = vec2(x[2], x[3]);
    s.p_WS = p_WS;
    s.foot_height = ground_height(ground, p_WS, joint_position(model.chain, s.theta, 1));
    s.hip_vx = l * std::cos(x[0]) * x[2];
    return s;
  };
  OdeState x0{};
  x0[0] = theta(0);
  x0[1] = theta(1);
  x0[2] = theta_dot(0);
  x0[3] = theta_dot(1);
  std::vector<OdeEvent> ev{{foot_event, Crossing::Down, foot_ahead}};
  const OdeResult r = integrate_until_event(
      rhs, 0.0, x0, ev, opt.ode, [&](double, const OdeState& x) { return fall_check(x[0]) != FallReason::None; },
      [&](double t_old, double t_new, const std::function<void(double, OdeState&)>& interp) {
        for (int k = 1; k <= 4; ++k) {
          OdeState x;
          interp(t_old + (t_new - t_old) * k / 4.0, x);
          const Sample s = sample(x);
          // clearance only counts once the swing foot is ahead (the compass scuffs at mid-swing)
          if (foot_ahead(0, x)) {
            clearance = std::max(clearance, s.foot_height);
          }
          min_h = std::min(min_h, s.foot_height);
          vx_min = std::min(vx_min, s.hip_vx);
          vx_max = std::max(vx_max, s.hip_vx);
        }
        while (opt.record && next_sample <= t_new) {
          OdeState x;
          interp(next_sample, x);
          Sample s = sample(x);
          s.t = t_start + next_sample;
          s.step = step_index;
          out.samples.push_back(s);
          next_sample += opt.sample_dt;
        }
      });
  out.t_end = r.t;
  rec.clearance = std::max(clearance, 0.0);
  rec.min_foot_height = min_h;
  rec.hip_vx_min = vx_min;
  rec.hip_vx_max = vx_max;
  if (r.event == -2) {
    out.fall = fall_check(r.x[0]);
    return out;
  }
  if (r.event == -1) {
    out.fall = FallReason::NoHeelStrike;
    return out;
  }
  rec.time = r.t;
  rec.theta_minus = vec2(r.x[0], r.x[1]);
  rec.theta_dot_minus = vec2(r.x[2], r.x[3]);
  const Eigen::Vector2d p_SF = joint_position(model.chain, rec.theta_minus, 1);
  rec.length = p_SF.norm();
  rec.p_WS_next = p_WS + p_SF;
  const auto [th_p, thd_p] = compass_heel_strike(model, rec.theta_minus, rec.theta_dot_minus);
  rec.theta_plus = th_p;
  rec.theta_dot_plus = thd_p;
  const Eigen::Vector2d v_F = joint_velocity(model.chain, rec.theta_minus, rec.theta_dot_minus, 1);
  rec.heel_impulse = pinned_impact_impulse(model.chain, th_p, vec2(r.x[3], r.x[2]), v_F, thd_p);
  return out;
}

}  // namespace poise::gait
