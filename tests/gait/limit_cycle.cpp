// Limit cycles: the level-ground cycle of theory §5.2 and an independent check of the Floquet multiplier
// by the observed step-to-step contraction of a long walk.
#include "poise/gait/limit_cycle.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "gait/thesis_start.hpp"

using namespace poise::gait;
using poise::test::thesis_start;
using Catch::Matchers::WithinAbs;

namespace {

Walker level_walker() {
  Walker w;
  w.model = ModelType::Kneed;
  w.kneed = make_kneed_model(table41_normal());
  w.gains = HipGains{6, 0};
  return w;
}

}  // namespace


TEST_CASE("find_limit_cycle: level ground kp=6 kd=0 (theory §5.2)", "[gait]") {
  const LimitCycle lc = find_limit_cycle(level_walker(), thesis_start(), LimitCycleOptions{});
  REQUIRE(lc.converged);
  CHECK(lc.residual < 1e-10);
  // reference: theory §5.2 (independent Newton on the post-heel-strike section, residual 1e-13)
  CHECK_THAT(lc.step.time, WithinAbs(0.65312, 1e-4));
  CHECK_THAT(lc.step.length, WithinAbs(0.15426, 1e-4));
  CHECK_THAT(lc.step.knee_strike, WithinAbs(0.40813, 1e-4));
  const double ref_x[] = {3.045030, 0.096563, 0.717628, 0.400529, 1.062338};
  for (int i = 0; i < 5; ++i) {
    CHECK_THAT(lc.x(i), WithinAbs(ref_x[i], 1e-5));
  }
  // Floquet |λ| = 0.739, 0.649, 0.211 (+ two 0): the reference has three digits, so it is met to half a
  // unit of its last digit (5e-4); a 1e-4 window around a 3-digit rounding would test the rounding
  REQUIRE(lc.floquet.size() == 5);
  CHECK_THAT(lc.max_abs, WithinAbs(0.739, 5e-4));
  CHECK_THAT(std::abs(lc.floquet[1]), WithinAbs(0.649, 5e-4));
  CHECK_THAT(std::abs(lc.floquet[2]), WithinAbs(0.211, 5e-4));
  CHECK(std::abs(lc.floquet[3]) < 1e-4);
  CHECK(std::abs(lc.floquet[4]) < 1e-4);
  CHECK(lc.stable);

  // powers on the cycle (theory §5.2: repo formula 0.576 W, |u(θ̇1 − θ̇2)| 0.655 W, net hip work
  // 0.428 J/step, mean speed 0.2362 m/s), three or four digits: half a unit of the last digit (the repo
  // formula lands on 0.5765, at the rounding boundary of "0.576": one unit there)
  CHECK_THAT(lc.step.work_repo / lc.step.time, WithinAbs(0.576, 1e-3));
  CHECK_THAT(lc.step.work_hip_abs / lc.step.time, WithinAbs(0.655, 5e-4));
  CHECK_THAT(lc.step.work_hip, WithinAbs(0.428, 5e-4));
  CHECK_THAT(lc.step.length / lc.step.time, WithinAbs(0.2362, 5e-5));
  // on a cycle the net hip work is what the knee damper and the two impacts take out (level ground)
  const KneedModel& m = level_walker().kneed;
  VecN th2(2), w2(2);
  th2 << lc.step.knee_theta(0), lc.step.knee_theta(1);
  w2 << lc.step.knee_rate_plus(0), lc.step.knee_rate_plus(1);
  const double knee_loss = phase1_energy(m, lc.step.knee_theta, lc.step.knee_rate_minus) - phase2_energy(m, th2, w2);
  const double heel_loss = phase2_energy(m, lc.step.theta_minus, lc.step.theta_dot_minus) -
                           phase1_energy(m, lc.step.theta_plus, lc.step.theta_dot_plus);
  CHECK_THAT(lc.step.work_hip, WithinAbs(lc.step.work_damping + knee_loss + heel_loss, 1e-7));
  CHECK(knee_loss > 0);
  CHECK(heel_loss > 0);
  // the ground pushes (never pulls) at heel strike
  CHECK(lc.step.heel_impulse.y() > 0);
}


TEST_CASE("find_limit_cycle: the largest multiplier matches the contraction of a long walk", "[gait]") {
  // independent route: without any Jacobian, a walk converges to the cycle at the rate |λ|max per step
  const Walker w = level_walker();
  const LimitCycle lc = find_limit_cycle(w, thesis_start(), LimitCycleOptions{});
  REQUIRE(lc.converged);
  const WalkResult r = walk(w, thesis_start(), 45, StepOptions{});
  REQUIRE_FALSE(r.fell);
  auto dev = [&](int k) { return (to_section(w, r.starts[k]) - lc.x).norm(); };
  // the second multiplier (0.649) decays (0.649/0.739)^k faster: 2 % after ~35 steps
  const double rate = dev(40) / dev(39);
  CHECK_THAT(rate, WithinAbs(lc.max_abs, 0.02));
  CHECK(dev(40) > 1e-8);  // still far above the integration noise
}


TEST_CASE("find_limit_cycle: period-two cycle of the two-step map", "[gait]") {
  // a period-one cycle is also a fixed point of the two-step map, with squared multipliers
  LimitCycleOptions o;
  const LimitCycle one = find_limit_cycle(level_walker(), thesis_start(), o);
  o.period = 2;
  const LimitCycle two = find_limit_cycle(level_walker(), thesis_start(), o);
  REQUIRE(one.converged);
  REQUIRE(two.converged);
  REQUIRE(two.steps.size() == 2);
  CHECK_THAT(two.period, WithinAbs(2 * one.period, 1e-8));
  CHECK_THAT(two.max_abs, WithinAbs(one.max_abs * one.max_abs, 1e-4));
}


TEST_CASE("find_limit_cycle: not applicable on a circular ground", "[gait]") {
  Walker w = level_walker();
  w.ground.type = GroundType::Circle;
  w.ground.radius = 8;
  const LimitCycle lc = find_limit_cycle(w, thesis_start(), LimitCycleOptions{});
  CHECK_FALSE(lc.applicable);
  CHECK_FALSE(lc.converged);
}


TEST_CASE("cycle_statistics: sums, means and extremes of a two-step cycle", "[gait]") {
  // two hand-made steps; every expected value below is the arithmetic done by hand
  LimitCycle lc;
  StepRecord a, b;
  a.time = 0.5;
  a.length = 0.3;
  a.clearance = 0.02;
  a.hip_vx_min = -0.1;
  a.hip_vx_max = 0.4;
  a.work_repo = 1.0;
  a.work_hip_abs = 2.0;
  a.work_hip = 0.5;
  b = a;
  b.time = 1.5;
  b.length = 0.5;
  b.clearance = 0.05;
  b.hip_vx_min = -0.2;
  b.work_hip = -0.1;
  lc.steps = {a, b};
  lc.period = 2.0;
  const CycleStatistics t = cycle_statistics(lc);
  CHECK_THAT(t.length, WithinAbs(0.8, 1e-15));
  CHECK_THAT(t.mean_step_length, WithinAbs(0.4, 1e-15));
  CHECK_THAT(t.mean_speed, WithinAbs(0.4, 1e-15));       // 0.8 m / 2 s
  CHECK_THAT(t.power_repo, WithinAbs(1.0, 1e-15));       // (1 + 1) J / 2 s
  CHECK_THAT(t.power_hip, WithinAbs(2.0, 1e-15));        // (2 + 2) J / 2 s
  CHECK_THAT(t.hip_work_per_step, WithinAbs(0.2, 1e-15));  // (0.5 − 0.1) J / 2 steps
  CHECK(t.clearance == 0.05);
  CHECK(t.hip_vx_min == -0.2);
  CHECK(t.hip_vx_max == 0.4);
  CHECK_THROWS(cycle_statistics(LimitCycle{}));
}
