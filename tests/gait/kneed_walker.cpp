// Tests of the kneed walker of thesis ch. 4 against theory dynamics.md §5.1–5.2 (an independent RK4
// reimplementation that reproduces the authors' published trajectories) and against physics checks that
// use a different route than the code (explicit angular momenta, energy, work integrals).
#include "poise/gait/kneed_walker.hpp"

#include "poise/core/constants.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "poise/gait/walker.hpp"

using namespace poise::gait;
using Catch::Matchers::WithinAbs;

namespace {
using poise::kPi;

VecN v3(double a, double b, double c) {
  VecN v(3);
  v << a, b, c;
  return v;
}

Walker level_walker() {
  Walker w;
  w.model = ModelType::Kneed;
  w.kneed = make_kneed_model(table41_normal());
  w.gains = HipGains{6, 0};
  return w;
}

WalkState thesis_start() { return WalkState{v3(kPi - 0.14, 0.14, 0.14), v3(1.0542, 0, 0)}; }

// one rigid body for explicit momentum sums: mass, inertia, centre, centre velocity, spin (W)
struct Body {
  double m, I;
  Eigen::Vector2d p, v;
  double w;
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double momentum(const std::vector<Body>& bodies, const Eigen::Vector2d& about) {
  double h = 0;
  for (const auto& b : bodies) {
    h += b.I * b.w + b.m * cross(b.p - about, b.v);
  }
  return h;
}

Eigen::Vector2d u(double phi) { return {std::sin(phi), -std::cos(phi)}; }
Eigen::Vector2d du(double phi) { return {std::cos(phi), std::sin(phi)}; }
}  // namespace


TEST_CASE("mass_matrix: kneed phase 1 equals the closed form of theory §5.1", "[gait]") {
  // independent route: the M_ij of §5.1 transcribed term by term
  const KneedModel m = make_kneed_model(table41_normal());
  const KneedParams p = m.params;
  for (const VecN& th : {v3(3.0, 0.2, -0.3), v3(2.7, -0.5, 0.4), v3(3.4, 0.1, 0.9)}) {
    const MatN M = mass_matrix(m.phase1, th);
    const double M11 = p.I1 + p.m1 * p.a1 * p.a1 + (p.m2 + p.m3) * p.l1 * p.l1;
    const double M12 = (p.m2 * p.a2 + p.m3 * p.l2) * p.l1 * std::cos(th(1) - th(0));
    const double M13 = p.m3 * p.a3 * p.l1 * std::cos(th(2) - th(0));
    const double M22 = p.I2 + p.m2 * p.a2 * p.a2 + p.m3 * p.l2 * p.l2;
    const double M23 = p.m3 * p.a3 * p.l2 * std::cos(th(2) - th(1));
    const double M33 = p.I3 + p.m3 * p.a3 * p.a3;
    CHECK_THAT(M(0, 0), WithinAbs(M11, 1e-14));
    CHECK_THAT(M(0, 1), WithinAbs(M12, 1e-14));
    CHECK_THAT(M(1, 0), WithinAbs(M12, 1e-14));
    CHECK_THAT(M(0, 2), WithinAbs(M13, 1e-14));
    CHECK_THAT(M(1, 1), WithinAbs(M22, 1e-14));
    CHECK_THAT(M(1, 2), WithinAbs(M23, 1e-14));
    CHECK_THAT(M(2, 2), WithinAbs(M33, 1e-14));
    // gravity column K of §5.1
    const VecN h = bias_forces(m.phase1, th, VecN::Zero(3));
    CHECK_THAT(h(0), WithinAbs((p.m1 * p.a1 + (p.m2 + p.m3) * p.l1) * p.g * std::sin(th(0)), 1e-13));
    CHECK_THAT(h(1), WithinAbs((p.m2 * p.a2 + p.m3 * p.l2) * p.g * std::sin(th(1)), 1e-13));
    CHECK_THAT(h(2), WithinAbs(p.m3 * p.a3 * p.g * std::sin(th(2)), 1e-13));
  }
}


TEST_CASE("kneed_step: level ground kp=6 kd=0 reproduces the steps of theory §5.2", "[gait]") {
  // reference: theory §5.2 table (independent RK4 + bisection; digits stable under h-halving; matches the
  // authors' .mat step times to <= 5e-4 s); step lengths of steps 7 and 8 are not given there
  const double knee[] = {0.330262, 0.414158, 0.394571, 0.401923, 0.404211};
  const double time[] = {0.452757, 0.721854, 0.666163, 0.661734, 0.665625, 0.654322, 0.661131, 0.652856, 0.657686};
  const double length[] = {0.276725, 0.213887, 0.191887, 0.181593, 0.170700, 0.167994, NAN, NAN, 0.158444};
  const WalkResult r = walk(level_walker(), thesis_start(), 9, StepOptions{});
  REQUIRE_FALSE(r.fell);
  REQUIRE(r.steps.size() == 9);
  for (int k = 0; k < 9; ++k) {
    INFO("step " << k + 1);
    CHECK_THAT(r.steps[k].time, WithinAbs(time[k], 1e-3));
    if (!std::isnan(length[k])) {
      CHECK_THAT(r.steps[k].length, WithinAbs(length[k], 1e-3));
    }
    if (k < 5) {
      CHECK_THAT(r.steps[k].knee_strike, WithinAbs(knee[k], 1e-3));
    }
  }
  // the accurate integrator agrees with the 6-digit table far below the acceptance tolerance
  CHECK_THAT(r.steps[0].time, WithinAbs(0.452757, 2e-6));
  CHECK_THAT(r.steps[8].time, WithinAbs(0.657686, 2e-6));
}


TEST_CASE("knee_strike_impact: step-1 pre/post values of theory §5.2", "[gait]") {
  const KneedModel m = make_kneed_model(table41_normal());
  // reference: theory §5.2 "Step-1 impacts" (6 digits)
  const VecN th = v3(3.191628, -0.182275, -0.182275);
  const VecN pre = v3(0.891457, 0.843727, -2.800558);
  const VecN post = knee_strike_impact(m, th, pre);
  CHECK_THAT(post(0), WithinAbs(0.712962, 2e-6));
  CHECK_THAT(post(1), WithinAbs(-0.555992, 2e-6));
  CHECK_THAT(post(2), WithinAbs(-0.555992, 2e-6));

  // the simulated step 1 reaches the same pre-impact state
  StepOutcome o = kneed_step(m, HipGains{6, 0}, Ground{}, Eigen::Vector2d::Zero(), thesis_start().theta,
                             thesis_start().theta_dot, StepOptions{}, 0, 0);
  for (int i = 0; i < 3; ++i) {
    CHECK_THAT(o.record.knee_theta(i), WithinAbs(th(i), 2e-6));
    CHECK_THAT(o.record.knee_rate_minus(i), WithinAbs(pre(i), 2e-6));
  }

  // independent route: explicit angular momenta (whole body about the stance foot, swing leg about the
  // hip) are unchanged by the internal knee impulse
  const KneedParams p = m.params;
  auto bodies = [&](const VecN& w) {
    const Eigen::Vector2d H = p.l1 * u(th(0)), vH = p.l1 * du(th(0)) * w(0);
    const Eigen::Vector2d K = H + p.l2 * u(th(1)), vK = vH + p.l2 * du(th(1)) * w(1);
    return std::vector<Body>{{p.m1, p.I1, p.a1 * u(th(0)), p.a1 * du(th(0)) * w(0), w(0)},
                             {p.m2, p.I2, H + p.a2 * u(th(1)), vH + p.a2 * du(th(1)) * w(1), w(1)},
                             {p.m3, p.I3, K + p.a3 * u(th(2)), vK + p.a3 * du(th(2)) * w(2), w(2)}};
  };
  const auto b0 = bodies(pre), b1 = bodies(post);
  CHECK_THAT(momentum(b1, Eigen::Vector2d::Zero()), WithinAbs(momentum(b0, Eigen::Vector2d::Zero()), 1e-12));
  const Eigen::Vector2d H = p.l1 * u(th(0));
  CHECK_THAT(momentum({b1[1], b1[2]}, H), WithinAbs(momentum({b0[1], b0[2]}, H), 1e-12));
}


TEST_CASE("heel_strike_impact: theory §5.1 example and momentum balance", "[gait]") {
  const KneedModel m = make_kneed_model(table41_normal());
  const KneedParams p = m.params;
  // reference: theory §5.1 (derived there twice: floating base and the Sangwan 2004 formula, agree 1e-6)
  const Eigen::Vector2d th(3.315420, -0.173827), w(1.357758, 0.741476);
  const auto [tp, wp] = heel_strike_impact(m, th, w);
  const double ref_t[] = {2.967766, 0.173827, 0.173827}, ref_w[] = {1.212226, 0.798538, 1.541849};
  for (int i = 0; i < 3; ++i) {
    CHECK_THAT(tp(i), WithinAbs(ref_t[i], 2e-6));
    CHECK_THAT(wp(i), WithinAbs(ref_w[i], 2e-6));
  }

  // independent route: explicit momenta with the impulse only at the landing foot F — whole body about F,
  // new swing leg (thigh + shank) about the hip, new shank about the knee
  const double Ls = p.l2 + p.l3;
  const Eigen::Vector2d H = p.l1 * u(th(0)), vH = p.l1 * du(th(0)) * w(0);
  const Eigen::Vector2d F = H + Ls * u(th(1));
  const Eigen::Vector2d K = H - p.l2 * u(th(0));
  // before: old swing leg rigid (becomes the stance leg), old stance leg rigid (split into thigh/shank)
  const std::vector<Body> pre{
      {p.locked_m, p.locked_I, H + p.locked_b * u(th(1)), vH + p.locked_b * du(th(1)) * w(1), w(1)},
      {p.m2, p.I2, H - p.a2 * u(th(0)), vH - p.a2 * du(th(0)) * w(0), w(0)},
      {p.m3, p.I3, H - (p.l2 + p.a3) * u(th(0)), vH - (p.l2 + p.a3) * du(th(0)) * w(0), w(0)}};
  // after: pinned at F, knee free
  const Eigen::Vector2d H2 = F + p.l1 * u(tp(0)), vH2 = p.l1 * du(tp(0)) * wp(0);
  const Eigen::Vector2d K2 = H2 + p.l2 * u(tp(1)), vK2 = vH2 + p.l2 * du(tp(1)) * wp(1);
  const std::vector<Body> post{{p.m1, p.I1, F + p.a1 * u(tp(0)), p.a1 * du(tp(0)) * wp(0), wp(0)},
                               {p.m2, p.I2, H2 + p.a2 * u(tp(1)), vH2 + p.a2 * du(tp(1)) * wp(1), wp(1)},
                               {p.m3, p.I3, K2 + p.a3 * u(tp(2)), vK2 + p.a3 * du(tp(2)) * wp(2), wp(2)}};
  CHECK_THAT((H2 - H).norm(), WithinAbs(0, 1e-12));
  CHECK_THAT((K2 - K).norm(), WithinAbs(0, 1e-12));
  CHECK_THAT(momentum(post, F), WithinAbs(momentum(pre, F), 1e-12));
  CHECK_THAT(momentum({post[1], post[2]}, H), WithinAbs(momentum({pre[1], pre[2]}, H), 1e-12));
  CHECK_THAT(momentum({post[2]}, K), WithinAbs(momentum({pre[2]}, K), 1e-12));
}


TEST_CASE("kneed_step: phase-2 energy is conserved to the integrator's tolerance", "[gait]") {
  const KneedModel m = make_kneed_model(table41_normal());
  auto drift = [&](double tol) {
    StepOptions opt;
    opt.record = true;
    opt.sample_dt = 0.002;
    opt.ode.abs_tol = opt.ode.rel_tol = tol;
    const StepOutcome o = kneed_step(m, HipGains{6, 0}, Ground{}, Eigen::Vector2d::Zero(), thesis_start().theta,
                                     thesis_start().theta_dot, opt, 0, 0);
    REQUIRE(o.fall == FallReason::None);
    // phase-2 energy from the knee-strike post state (model energy, independent of the integrator)
    VecN th(2), w(2);
    th << o.record.knee_theta(0), o.record.knee_theta(1);
    w << o.record.knee_rate_plus(0), o.record.knee_rate_plus(1);
    const double E0 = phase2_energy(m, th, w);
    double worst = 0;
    int n = 0;
    for (const Sample& s : o.samples) {
      if (s.phase == 2) {
        th << s.theta(0), s.theta(1);
        w << s.theta_dot(0), s.theta_dot(1);
        worst = std::max(worst, std::abs(phase2_energy(m, th, w) - E0));
        ++n;
      }
    }
    REQUIRE(n > 20);
    return worst;
  };
  const double tight = drift(1e-11), loose = drift(1e-5);
  // energy ~ 30 J; local error 1e-11 per step over ~60 steps: drift well below 1e-7 J
  CHECK(tight < 1e-7);
  // and it is the integrator's error: it grows with the tolerance
  CHECK(loose > 10 * tight);
}


TEST_CASE("kneed_step: phase-1 work-energy balance (hip work minus knee damping)", "[gait]") {
  // independent route: the energy change from the states vs the integrated powers along the trajectory
  const KneedModel m = make_kneed_model(table41_normal());
  for (const HipGains g : {HipGains{6, 0}, HipGains{5, 0.28}, HipGains{0, 0}}) {
    const StepOutcome o = kneed_step(m, g, Ground{}, Eigen::Vector2d::Zero(), thesis_start().theta,
                                     thesis_start().theta_dot, StepOptions{}, 0, 0);
    REQUIRE(!std::isnan(o.record.knee_strike));
    const double dE = phase1_energy(m, o.record.knee_theta, o.record.knee_rate_minus) -
                      phase1_energy(m, thesis_start().theta, thesis_start().theta_dot);
    CHECK_THAT(dE, WithinAbs(o.record.work_hip - o.record.work_damping, 1e-7));
    if (g.kp == 0 && g.kd == 0) {
      CHECK(o.record.work_hip == 0);
    }
  }
}


TEST_CASE("walk: kneed walker on the other grounds of the thesis", "[gait]") {
  // the authors' runs (theory §5.1: gains of the thesis code, 10 half cycles on 2° and 4°, 6 on the circle)
  struct Case {
    Ground ground;
    HipGains gains;
    int steps;
  };
  Ground inc2, inc4, hill, valley, thesis, up;
  inc2.type = inc4.type = up.type = GroundType::Incline;
  inc2.slope = 2 * kPi / 180;
  inc4.slope = 4 * kPi / 180;
  up.slope = 2 * kPi / 180;
  up.descending = false;
  hill.type = valley.type = thesis.type = GroundType::Circle;
  hill.radius = valley.radius = thesis.radius = 8;
  valley.side = CircleSide::Valley;
  thesis.thesis_circle_event = true;
  for (const Case& c : {Case{inc2, {5, 0.28}, 10}, Case{inc4, {5.8, 0.36}, 10}, Case{hill, {5.5, 0.55}, 6},
                        Case{thesis, {5.5, 0.55}, 6}}) {
    INFO(describe(c.ground));
    Walker w = level_walker();
    w.ground = c.ground;
    w.gains = c.gains;
    const WalkResult r = walk(w, thesis_start(), c.steps, StepOptions{});
    CHECK_FALSE(r.fell);
    REQUIRE(r.steps.size() == static_cast<std::size_t>(c.steps));
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
      const Eigen::Vector2d& q = r.steps[k].p_WS_next;
      if (!c.ground.thesis_circle_event) {
        // every contact lies on the true surface (exact contact test, event located to 1e-10 s)
        CHECK_THAT(ground_height_world(c.ground, q), WithinAbs(0, 1e-8));
      } else {
        // the thesis' expression holds instead; after step 1 it misses the true hill (§5.1 caution)
        CHECK_THAT(ground_height(c.ground, r.contacts[k], q - r.contacts[k]), WithinAbs(0, 1e-8));
        if (k >= 1) {
          CHECK(std::abs(ground_height_world(c.ground, q)) > 1e-4);
        }
      }
      CHECK(r.steps[k].time > 0.2);
      CHECK(r.steps[k].length > 0.1);
    }
  }
  // the valley and an ascending slope run without error (they need other gains: see figures/README.md)
  for (const Ground& g : {valley, up}) {
    Walker w = level_walker();
    w.ground = g;
    w.gains = {5.5, 0.55};
    const WalkResult r = walk(w, thesis_start(), 6, StepOptions{});
    CHECK(r.steps.size() + (r.fell ? 1 : 0) >= 1);
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
      CHECK_THAT(ground_height_world(g, r.steps[k].p_WS_next), WithinAbs(0, 1e-8));
    }
  }
}
