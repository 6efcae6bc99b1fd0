#include "poise/gait/simplest_walker.hpp"

#include <algorithm>
#include <cmath>
#include "poise/core/constants.hpp"

namespace poise::gait {

Eigen::Vector4d simplest_heel_strike(const Eigen::Vector4d& x) {
  const double c = std::cos(2 * x(0));
  return {-x(0), -2 * x(0), c * x(2), c * (1 - c) * x(2)};
}


Eigen::Vector4d simplest_rhs(const SimplestParams& params, const Eigen::Vector4d& x) {
  const double s = std::sin(x(0) - params.slope);
  return {x(2), x(3), s, std::sin(x(1)) * (x(2) * x(2) - std::cos(x(0) - params.slope)) + s};
}


StepOutcome simplest_step(const SimplestParams& params, const Eigen::Vector4d& x0v, const StepOptions& opt,
                          double t_start, int step_index) {
  StepOutcome out;
  StepRecord& rec = out.record;
  double clearance = -1e300, min_h = 1e300, next_sample = 0, vx_min = 1e300, vx_max = -1e300;
  const OdeRhs rhs = [&](const OdeState& x, OdeState& dx, double) {
    const Eigen::Vector4d f = simplest_rhs(params, Eigen::Vector4d(x[0], x[1], x[2], x[3]));
    dx.fill(0);
    for (int i = 0; i < 4; ++i) {
      dx[i] = f(i);
    }
  };
  // φ − 2θ = 0, accepted only well past the slope normal (θ < −|θ0|/2): the scuffing crossing near
  // mid-stance (φ ≈ 0 while θ ≈ 0) is ignored, also for the tiny angles of small slopes
  auto event = [](double, const OdeState& x) { return x[1] - 2 * x[0]; };
  const double theta_arm = -0.5 * std::abs(x0v(0));
  auto past_normal = [theta_arm](double, const OdeState& x) { return x[0] < theta_arm; };
  // swing-foot height above the slope: cos θ − cos(φ − θ)
  auto height = [](const OdeState& x) { return std::cos(x[0]) - std::cos(x[1] - x[0]); };
  auto fallen = [](double, const OdeState& x) { return std::abs(x[0]) > kPi / 2; };
  OdeState x0{};
  for (int i = 0; i < 4; ++i) {
    x0[i] = x0v(i);
  }
  OdeOptions ode = opt.ode;
  ode.max_dt = std::max(ode.max_dt, 0.05);
  ode.t_max = std::max(ode.t_max, 20.0);
  const OdeResult r = integrate_until_event(
      rhs, 0.0, x0, {{event, Crossing::Up, past_normal}}, ode, fallen,
      [&](double t_old, double t_new, const std::function<void(double, OdeState&)>& interp) {
        for (int k = 1; k <= 4; ++k) {
          OdeState x;
          interp(t_old + (t_new - t_old) * k / 4.0, x);
          if (x[0] < 0) {
            clearance = std::max(clearance, height(x));
          }
          min_h = std::min(min_h, height(x));
          // hip velocity along the slope (walking direction positive here; W is mirrored)
          vx_min = std::min(vx_min, -std::cos(x[0]) * x[2]);
          vx_max = std::max(vx_max, -std::cos(x[0]) * x[2]);
        }
        while (opt.record && next_sample <= t_new) {
          OdeState x;
          interp(next_sample, x);
          Sample s;
          s.t = t_start + next_sample;
          s.step = step_index;
          s.theta = vec2(x[0], x[1]);
          s.theta_dot = vec2(x[2], x[3]);
          s.foot_height = height(x);
          s.hip_vx = -std::cos(x[0]) * x[2];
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
    out.fall = FallReason::StancePastHorizontal;
    return out;
  }
  if (r.event == -1) {
    out.fall = FallReason::NoHeelStrike;
    return out;
  }
  rec.time = r.t;
  rec.theta_minus = vec2(r.x[0], r.x[1]);
  rec.theta_dot_minus = vec2(r.x[2], r.x[3]);
  const Eigen::Vector4d xp = simplest_heel_strike(Eigen::Vector4d(r.x[0], r.x[1], r.x[2], r.x[3]));
  rec.theta_plus = vec2(xp(0), xp(1));
  rec.theta_dot_plus = vec2(xp(2), xp(3));
  rec.length = 2 * std::sin(std::abs(r.x[0]));
  // slope frame: x along the slope in the walking direction, foot-to-foot
  rec.p_WS_next = Eigen::Vector2d(rec.length, 0);
  return out;
}

}  // namespace poise::gait
