// Garcia et al. (1998) simplest walker: the closed-form heel-strike map against the generic floating-base
// impact of a compass gait with vanishing leg masses, the swing-phase first integral, and the published
// properties of its period-one gait (theory §5.3 [pub]: a stable cycle exists for 0 < γ < 0.015,
// θ* ∝ γ^(1/3) for small γ).
#include "poise/gait/simplest_walker.hpp"

#include "poise/core/constants.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "poise/gait/compass_gait.hpp"
#include "poise/gait/limit_cycle.hpp"

using namespace poise::gait;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
using poise::kPi;

Walker simplest(double slope) {
  Walker w;
  w.model = ModelType::Simplest;
  w.simplest.slope = slope;
  return w;
}

// Newton from θ = theta_guess, θ̇ = −rate_factor · theta_guess
LimitCycle cycle(double slope, double theta_guess, double rate_factor) {
  Eigen::VectorXd x(2);
  x << theta_guess, -rate_factor * theta_guess;
  LimitCycleOptions o;
  o.warmup_steps = 0;
  return find_limit_cycle(simplest(slope), from_section(simplest(slope), x), o);
}
}  // namespace


TEST_CASE("simplest_heel_strike: equals the compass-gait impact with vanishing leg mass", "[gait]") {
  // compass gait: hip mass 1, legs of mass 1e-9 at the feet (a → 0), l = g = 1; Garcia's θ = θ1 − π, the
  // swing leg angle θ2 = θ − φ; at heel strike θ2 = −θ (legs symmetric)
  CompassParams p;
  p.mH = 1;
  p.m = 1e-9;
  p.a = 1e-9;
  p.b = 1 - 1e-9;
  p.g = 1;
  const CompassModel cm = make_compass_model(p);
  for (const double th : {-0.2, -0.15, -0.3}) {
    const double thd = -0.25, phid = 0.4;
    VecN q(2), qd(2);
    q << kPi + th, -th;
    qd << thd, thd - phid;
    const auto [qp, qdp] = compass_heel_strike(cm, q, qd);
    const Eigen::Vector4d g = simplest_heel_strike(Eigen::Vector4d(th, 2 * th, thd, phid));
    CHECK_THAT(qp(0) - kPi, WithinAbs(g(0), 1e-12));           // θ⁺ = −θ⁻
    CHECK_THAT(qp(0) - kPi - qp(1), WithinAbs(g(1), 1e-12));   // φ⁺ = −2θ⁻
    CHECK_THAT(qdp(0), WithinAbs(g(2), 1e-6));                 // θ̇⁺ = cos 2θ θ̇
    CHECK_THAT(qdp(0) - qdp(1), WithinAbs(g(3), 1e-6));        // φ̇⁺ = cos 2θ (1 − cos 2θ) θ̇
  }
}


TEST_CASE("simplest_step: the stance-leg first integral is conserved", "[gait]") {
  // θ̈ = sin(θ − γ) has the first integral ½θ̇² + cos(θ − γ)
  const double gamma = 0.009;
  StepOptions opt;
  opt.record = true;
  opt.sample_dt = 0.01;
  const StepOutcome o = simplest_step(SimplestParams{gamma}, Eigen::Vector4d(0.2, 0.4, -0.2, -0.0155), opt, 0, 0);
  REQUIRE(o.fall == FallReason::None);
  const double E0 = 0.5 * 0.04 + std::cos(0.2 - gamma);
  double worst = 0;
  for (const Sample& s : o.samples) {
    worst = std::max(worst, std::abs(0.5 * s.theta_dot(0) * s.theta_dot(0) + std::cos(s.theta(0) - gamma) - E0));
  }
  CHECK(o.samples.size() > 300);
  CHECK(worst < 1e-9);
  // the heel strike happens on the far side with the legs symmetric: φ = 2θ, θ < 0
  CHECK(o.record.theta_minus(0) < 0);
  CHECK_THAT(o.record.theta_minus(1), WithinAbs(2 * o.record.theta_minus(0), 1e-9));
}


TEST_CASE("find_limit_cycle: simplest walker at γ = 0.009 has a stable period-one gait", "[gait]") {
  const LimitCycle lc = cycle(0.009, 0.2, 1.0);
  REQUIRE(lc.converged);
  REQUIRE(lc.floquet.size() == 2);
  // published: stable for 0 < γ < 0.015 (Garcia et al. 1998, theory §5.3)
  CHECK(lc.stable);
  CHECK(lc.max_abs < 1);
  // the cycle starts on the near side with the legs spread: θ* > 0, θ̇* < 0
  CHECK(lc.x(0) > 0);
  CHECK(lc.x(1) < 0);
}


TEST_CASE("find_limit_cycle: simplest-walker step angle scales like γ^(1/3)", "[gait]") {
  // published asymptotics θ* ∝ γ^(1/3) (theory §5.3): an 8-fold slope doubles the step angle as γ → 0;
  // tested far below γ = 0.009 (at 1e-5 and 8e-5), with 1 % for the higher-order terms
  // (small slopes need θ̇ slightly above θ in magnitude to get over the top: factor 1.04)
  const LimitCycle a = cycle(1e-5, 0.2 * std::cbrt(1e-5 / 0.009), 1.04);
  const LimitCycle b = cycle(8e-5, 0.2 * std::cbrt(8e-5 / 0.009), 1.04);
  REQUIRE(a.converged);
  REQUIRE(b.converged);
  CHECK_THAT(b.x(0) / a.x(0), WithinRel(2.0, 0.01));
  // both are the stable (long-period) gait of the family
  CHECK(a.stable);
  CHECK(b.stable);
}
