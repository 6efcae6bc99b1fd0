// Compass gait (theory §5.4 parameters): passive energy conservation, heel-strike momentum balance by
// explicit sums, and the per-step energy balance of its period-one cycle on a slope.
#include "poise/gait/compass_gait.hpp"

#include "poise/core/constants.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "poise/gait/limit_cycle.hpp"

using namespace poise::gait;
using Catch::Matchers::WithinAbs;

namespace {
using poise::kPi;

Walker compass_walker() {
  Walker w;
  w.model = ModelType::Compass;
  w.compass = make_compass_model(CompassParams{});
  w.ground.type = GroundType::Incline;
  w.ground.slope = 3 * kPi / 180;
  return w;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
Eigen::Vector2d u(double phi) { return {std::sin(phi), -std::cos(phi)}; }
Eigen::Vector2d du(double phi) { return {std::cos(phi), std::sin(phi)}; }
}  // namespace


TEST_CASE("compass_step: energy is conserved during the passive swing", "[gait]") {
  const Walker w = compass_walker();
  StepOptions opt;
  opt.record = true;
  opt.sample_dt = 0.005;
  const WalkState s = default_initial_state(w);
  const StepOutcome o = compass_step(w.compass, w.ground, Eigen::Vector2d::Zero(), s.theta, s.theta_dot, opt, 0, 0);
  REQUIRE(o.fall == FallReason::None);
  const double E0 = compass_energy(w.compass, s.theta, s.theta_dot);
  double worst = 0;
  for (const Sample& x : o.samples) {
    worst = std::max(worst, std::abs(compass_energy(w.compass, x.theta, x.theta_dot) - E0));
  }
  CHECK(o.samples.size() > 100);
  CHECK(worst < 1e-7);  // energy ~ 100 J, integrator tolerance 1e-11 per step
}


TEST_CASE("compass_heel_strike: angular momenta about the new contact and about the hip", "[gait]") {
  // independent route: point masses, explicit r × m v, impulse only at the landing foot
  const CompassModel cm = make_compass_model(CompassParams{});
  const CompassParams p = cm.params;
  const double l = p.a + p.b;
  VecN q(2), qd(2);
  q << kPi + 0.25, -0.3;
  qd << 1.1, 0.6;
  const auto [qp, qdp] = compass_heel_strike(cm, q, qd);
  const Eigen::Vector2d H = l * u(q(0)), vH = l * du(q(0)) * qd(0);
  const Eigen::Vector2d F = H + l * u(q(1));
  // before: stance mass, hip mass, swing mass; after (pinned at F): new stance = old swing leg
  const Eigen::Vector2d p_st = p.a * u(q(0)), v_st = p.a * du(q(0)) * qd(0);
  const Eigen::Vector2d p_sw = H + p.b * u(q(1)), v_sw = vH + p.b * du(q(1)) * qd(1);
  const double L_F = p.m * cross(p_st - F, v_st) + p.mH * cross(H - F, vH) + p.m * cross(p_sw - F, v_sw);
  const double L_H = p.m * cross(p_st - H, v_st);
  const Eigen::Vector2d H2 = F + l * u(qp(0)), vH2 = l * du(qp(0)) * qdp(0);
  const Eigen::Vector2d p_st2 = F + p.a * u(qp(0)), v_st2 = p.a * du(qp(0)) * qdp(0);
  const Eigen::Vector2d p_sw2 = H2 + p.b * u(qp(1)), v_sw2 = vH2 + p.b * du(qp(1)) * qdp(1);
  const double L_F2 = p.m * cross(p_st2 - F, v_st2) + p.mH * cross(H2 - F, vH2) + p.m * cross(p_sw2 - F, v_sw2);
  const double L_H2 = p.m * cross(p_sw2 - H2, v_sw2);
  CHECK_THAT((H2 - H).norm(), WithinAbs(0, 1e-12));
  CHECK_THAT(L_F2, WithinAbs(L_F, 1e-12));
  CHECK_THAT(L_H2, WithinAbs(L_H, 1e-12));
  // the library's own explicit sum agrees
  CHECK_THAT(angular_momentum_about(cm.chain, qp, qdp, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()),
             WithinAbs(L_F2, 1e-12));
}


TEST_CASE("find_limit_cycle: compass gait on 3°, impact loss equals the potential energy of one step", "[gait]") {
  const Walker w = compass_walker();
  const LimitCycle lc = find_limit_cycle(w, default_initial_state(w), LimitCycleOptions{});
  REQUIRE(lc.converged);
  CHECK(lc.stable);
  // on a period-one cycle the kinetic energy lost at heel strike is the potential energy released by
  // descending one step: (2m + mH) g L sin α
  const CompassParams p = w.compass.params;
  const double ke_minus = kinetic_energy(w.compass.chain, lc.step.theta_minus, lc.step.theta_dot_minus);
  const double ke_plus = kinetic_energy(w.compass.chain, lc.step.theta_plus, lc.step.theta_dot_plus);
  const double drop = (2 * p.m + p.mH) * p.g * lc.step.length * std::sin(w.ground.slope);
  CHECK_THAT(ke_minus - ke_plus, WithinAbs(drop, 1e-8));
  // and the ground impulse pushes up (no pulling contact)
  CHECK(lc.step.heel_impulse.y() > 0);
}
