#include "poise/gait/kneed_walker.hpp"

#include <algorithm>
#include <cmath>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"

namespace poise::gait {

namespace {

VecN vec3(double a, double b, double c) {
  VecN v(3);
  v << a, b, c;
  return v;
}

// tracks extremes of foot height and hip velocity, and records samples, over accepted integrator steps
struct Tracker {
  const StepOptions* opt;
  double t_start;
  int step;
  double next_sample;
  double clearance = -1e300, min_height = 1e300, vx_min = 1e300, vx_max = -1e300;
  std::vector<Sample> samples;

  template <class Eval>
  void visit(double t_old, double t_new, int phase, const Eval& eval) {
    // four interior points per step plus its end for the extremes
    for (int k = 1; k <= 4; ++k) {
      const double t = t_old + (t_new - t_old) * k / 4.0;
      Sample s = eval(t);
      clearance = std::max(clearance, s.foot_height);
      min_height = std::min(min_height, s.foot_height);
      vx_min = std::min(vx_min, s.hip_vx);
      vx_max = std::max(vx_max, s.hip_vx);
    }
    if (opt->record) {
      while (next_sample <= t_new) {
        Sample s = eval(next_sample);
        s.t = t_start + next_sample;
        s.step = step;
        s.phase = phase;
        samples.push_back(s);
        next_sample += opt->sample_dt;
      }
    }
  }
};
}  // namespace


KneedParams table41_normal() { return KneedParams{}; }


KneedParams table41_curved() {
  KneedParams p;
  p.m1 = 2.2;
  p.m2 = 1.6;
  p.m3 = 0.6;
  p.l1 = 0.64;
  p.l2 = 0.32;
  p.l3 = 0.32;
  p.a1 = 0.41;
  p.a2 = 0.13;
  p.a3 = 0.16;
  p.I1 = 0.0880;
  p.I2 = 0.0294;
  p.I3 = 0.0052;
  p.knee_damping = 0.033;
  p.locked_m = p.m1;
  p.locked_I = p.I1;
  p.locked_b = p.l1 - p.a1;
  p.foot_radius = 0.3;
  return p;
}


KneedModel make_kneed_model(const KneedParams& p) {
  POISE_CHECK_ARG(p.m1 > 0 && p.m2 > 0 && p.m3 > 0 && p.locked_m > 0, "masses must be positive");
  POISE_CHECK_ARG(p.l1 > 0 && p.l2 > 0 && p.l3 > 0, "lengths must be positive");
  POISE_CHECK_ARG(p.I1 >= 0 && p.I2 >= 0 && p.I3 >= 0 && p.locked_I >= 0, "inertias must be >= 0");
  POISE_CHECK_ARG(p.knee_damping >= 0, "knee damping must be >= 0");
  POISE_CHECK_ARG(p.g > 0, "gravity must be positive");
  KneedModel m;
  m.params = p;
  m.phase1 = make_chain({{p.m1, p.I1, p.a1, p.l1, 0}, {p.m2, p.I2, p.a2, p.l2, 0}, {p.m3, p.I3, p.a3, p.l3, 0}},
                        p.g);
  m.phase2 = make_chain({{p.m1, p.I1, p.a1, p.l1, 0}, {p.locked_m, p.locked_I, p.locked_b, p.l2 + p.l3, 0}}, p.g);
  return m;
}


VecN knee_strike_impact(const KneedModel& model, const VecN& theta, const VecN& theta_dot_minus) {
  POISE_CHECK_SIZE(theta.size(), 3);
  POISE_CHECK_SIZE(theta_dot_minus.size(), 3);
  const MatN M = mass_matrix(model.phase1, theta);
  const VecN e = vec3(0, 1, -1);
  const VecN Minv_e = M.ldlt().solve(e);
  // internal knee impulse ι that equalises thigh and shank rates
  const double iota = -e.dot(theta_dot_minus) / e.dot(Minv_e);
  return theta_dot_minus + iota * Minv_e;
}


std::pair<VecN, VecN> heel_strike_impact(const KneedModel& model, const Eigen::Vector2d& theta,
                                         const Eigen::Vector2d& theta_dot) {
  const VecN th = vec2(theta(0), theta(1));
  const VecN thd = vec2(theta_dot(0), theta_dot(1));
  // pre-impact velocity of the landing foot (old swing foot)
  const Eigen::Vector2d v_F = joint_velocity(model.phase2, th, thd, 1);
  // relabel: the old swing leg becomes the stance leg, the old stance leg the (free-kneed) swing leg
  const VecN theta_plus = vec3(kPi + theta(1), theta(0) - kPi, theta(0) - kPi);
  const VecN rates_minus = vec3(theta_dot(1), theta_dot(0), theta_dot(0));
  const VecN rates_plus = pinned_impact(model.phase1, theta_plus, rates_minus, v_F);
  return {theta_plus, rates_plus};
}


double phase1_energy(const KneedModel& model, const VecN& theta, const VecN& theta_dot) {
  return kinetic_energy(model.phase1, theta, theta_dot) + potential_energy(model.phase1, theta);
}


double phase2_energy(const KneedModel& model, const VecN& theta, const VecN& theta_dot) {
  return kinetic_energy(model.phase2, theta, theta_dot) + potential_energy(model.phase2, theta);
}


StepOutcome kneed_step(const KneedModel& model, const HipGains& gains, const Ground& ground,
                       const Eigen::Vector2d& p_WS, const VecN& theta, const VecN& theta_dot,
                       const StepOptions& opt, double t_start, int step_index) {
  POISE_CHECK_SIZE(theta.size(), 3);
  POISE_CHECK_SIZE(theta_dot.size(), 3);
  const KneedParams& p = model.params;
  StepOutcome out;
  StepRecord& rec = out.record;
  Tracker tr{&opt, t_start, step_index, 0.0, -1e300, 1e300, 1e300, -1e300, {}};
  const double hip_min = opt.hip_min_fraction * p.l1;

  auto fall_check = [&](double th1) {
    if (std::abs(th1 - kPi) > kPi / 2) {
      return FallReason::StancePastHorizontal;
    }
    if (-p.l1 * std::cos(th1) < hip_min) {
      return FallReason::HipTooLow;
    }
    return FallReason::None;
  };

  // phase 1: knee free, hip torque, knee damping; extra states integrate the works
  const OdeRhs rhs1 = [&](const OdeState& x, OdeState& dx, double) {
    const VecN th = vec3(x[0], x[1], x[2]);
    const VecN thd = vec3(x[3], x[4], x[5]);
    const double u = gains.kp * x[2] + gains.kd * x[5];
    const double knee_rate = x[4] - x[5];
    VecN Q = vec3(u, -u - p.knee_damping * knee_rate, p.knee_damping * knee_rate);
    const VecN thdd = mass_matrix(model.phase1, th).ldlt().solve(Q - bias_forces(model.phase1, th, thd));
    dx.fill(0);
    dx[0] = x[3];
    dx[1] = x[4];
    dx[2] = x[5];
    dx[3] = thdd(0);
    dx[4] = thdd(1);
    dx[5] = thdd(2);
    dx[6] = std::abs(u * x[4]);
    dx[7] = std::abs(u * (x[3] - x[4]));
    dx[8] = u * (x[3] - x[4]);
    dx[9] = p.knee_damping * knee_rate * knee_rate;
  };
  auto sample1 = [&](const OdeState& x) {
    Sample s;
    s.theta = vec3(x[0], x[1], x[2]);
    s.theta_dot = vec3(x[3], x[4], x[5]);
    s.p_WS = p_WS;
    s.foot_height = ground_height(ground, p_WS, joint_position(model.phase1, s.theta, 2));
    s.hip_vx = p.l1 * std::cos(x[0]) * x[3];
    s.u = gains.kp * x[2] + gains.kd * x[5];
    return s;
  };
  OdeState x0{};
  for (int i = 0; i < 3; ++i) {
    x0[i] = theta(i);
    x0[3 + i] = theta_dot(i);
  }
  std::vector<OdeEvent> ev1{{[](double, const OdeState& x) { return x[1] - x[2]; }, Crossing::Up, {}}};
  const OdeResult r1 = integrate_until_event(
      rhs1, 0.0, x0, ev1, opt.ode,
      [&](double, const OdeState& x) { return fall_check(x[0]) != FallReason::None; },
      [&](double t_old, double t_new, const std::function<void(double, OdeState&)>& interp) {
        tr.visit(t_old, t_new, 1, [&](double t) {
          OdeState x;
          interp(t, x);
          return sample1(x);
        });
      });
  auto finish = [&](FallReason reason, double t_end) {
    out.fall = reason;
    out.t_end = t_end;
    rec.clearance = tr.clearance;
    rec.min_foot_height = tr.min_height;
    rec.hip_vx_min = tr.vx_min;
    rec.hip_vx_max = tr.vx_max;
    out.samples = std::move(tr.samples);
    return out;
  };
  rec.work_repo = r1.x[6];
  rec.work_hip_abs = r1.x[7];
  rec.work_hip = r1.x[8];
  rec.work_damping = r1.x[9];
  if (r1.event == -2) {
    return finish(fall_check(r1.x[0]), r1.t);
  }
  if (r1.event == -1) {
    return finish(FallReason::NoKneeStrike, r1.t);
  }

  // knee strike: the knee locks
  const double t_knee = r1.t;
  rec.knee_strike = t_knee;
  rec.knee_theta = vec3(r1.x[0], r1.x[1], r1.x[2]);
  rec.knee_rate_minus = vec3(r1.x[3], r1.x[4], r1.x[5]);
  rec.knee_rate_plus = knee_strike_impact(model, rec.knee_theta, rec.knee_rate_minus);

  // phase 2: knee locked, passive compass; swing angle θ2 (= θ3)
  const OdeRhs rhs2 = [&](const OdeState& x, OdeState& dx, double) {
    const VecN th = vec2(x[0], x[1]);
    const VecN thd = vec2(x[2], x[3]);
    const VecN thdd = mass_matrix(model.phase2, th).ldlt().solve(-bias_forces(model.phase2, th, thd));
    dx.fill(0);
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = thdd(0);
    dx[3] = thdd(1);
  };
  auto sample2 = [&](const OdeState& x) {
    Sample s;
    s.theta = vec3(x[0], x[1], x[1]);
    s.theta_dot = vec3(x[2], x[3], x[3]);
    s.p_WS = p_WS;
    s.foot_height = ground_height(ground, p_WS, joint_position(model.phase2, vec2(x[0], x[1]), 1));
    s.hip_vx = p.l1 * std::cos(x[0]) * x[2];
    return s;
  };
  OdeState y0{};
  y0[0] = rec.knee_theta(0);
  y0[1] = rec.knee_theta(1);
  y0[2] = rec.knee_rate_plus(0);
  y0[3] = rec.knee_rate_plus(1);
  const double min_len = opt.min_step_fraction * p.l1;
  auto foot_event = [&](double, const OdeState& x) {
    const Eigen::Vector2d p_SF = joint_position(model.phase2, vec2(x[0], x[1]), 1);
    return ground_height(ground, p_WS, p_SF);
  };
  // heel strike only with the swing foot ahead (−x) of the stance foot: scuffing is ignored
  auto foot_ahead = [&](double, const OdeState& x) {
    return joint_position(model.phase2, vec2(x[0], x[1]), 1).x() < -min_len;
  };
  std::vector<OdeEvent> ev2{{foot_event, Crossing::Down, foot_ahead}};
  const OdeResult r2 = integrate_until_event(
      rhs2, t_knee, y0, ev2, opt.ode,
      [&](double, const OdeState& x) { return fall_check(x[0]) != FallReason::None; },
      [&](double t_old, double t_new, const std::function<void(double, OdeState&)>& interp) {
        tr.visit(t_old, t_new, 2, [&](double t) {
          OdeState x;
          interp(t, x);
          return sample2(x);
        });
      });
  if (r2.event == -2) {
    return finish(fall_check(r2.x[0]), r2.t);
  }
  if (r2.event == -1) {
    return finish(FallReason::NoHeelStrike, r2.t);
  }

  // heel strike with leg exchange
  rec.time = r2.t;
  rec.theta_minus = vec2(r2.x[0], r2.x[1]);
  rec.theta_dot_minus = vec2(r2.x[2], r2.x[3]);
  const Eigen::Vector2d p_SF = joint_position(model.phase2, rec.theta_minus, 1);
  rec.length = p_SF.norm();
  rec.p_WS_next = p_WS + p_SF;
  const auto [th_plus, thd_plus] =
      heel_strike_impact(model, Eigen::Vector2d(r2.x[0], r2.x[1]), Eigen::Vector2d(r2.x[2], r2.x[3]));
  rec.theta_plus = th_plus;
  rec.theta_dot_plus = thd_plus;
  const Eigen::Vector2d v_F = joint_velocity(model.phase2, rec.theta_minus, rec.theta_dot_minus, 1);
  rec.heel_impulse = pinned_impact_impulse(model.phase1, th_plus, vec3(r2.x[3], r2.x[2], r2.x[2]), v_F, thd_plus);
  if (p_SF.x() > 0) {
    return finish(FallReason::BackwardStep, r2.t);
  }
  return finish(FallReason::None, r2.t);
}

}  // namespace poise::gait
