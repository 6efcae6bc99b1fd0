// Forward dynamics: O(n) recursion vs GIM + Cholesky vs inverse dynamics (round trips on random states).
#include <catch2/catch.hpp>

#include "dyn/random_model.hpp"
#include "poise/dyn/forward_dynamics.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"

using namespace poise::dyn;
using poise::dyn::testing::rel_diff;

TEST_CASE("forward_dynamics: inverse/forward round trips on random trees of 1-30 links", "[dyn]") {
  std::mt19937 rng(31);
  for (int n = 1; n <= 30; ++n) {
    const Model model = poise::dyn::testing::random_tree(n, 500u + static_cast<unsigned>(n), n % 4 == 0);
    INFO(model.name);
    Data data = make_data(model);
    const auto s = poise::dyn::testing::random_state(model.nv(), rng);
    Matrix6Xd wext = Matrix6Xd::Random(6, model.nv());
    const Eigen::VectorXd tau = inverse_dynamics(model, data, s.q, s.qd, s.qdd, &wext);
    const Eigen::VectorXd a1 = forward_dynamics(model, data, s.q, s.qd, tau, &wext);
    CHECK(rel_diff(a1, s.qdd) < 1e-9);
    const Eigen::VectorXd a2 = forward_dynamics_cholesky(model, data, s.q, s.qd, tau, &wext);
    CHECK(rel_diff(a2, s.qdd) < 1e-9);
    // and back: ID(FD(tau)) = tau
    CHECK(rel_diff(inverse_dynamics(model, data, s.q, s.qd, a1, &wext), tau) < 1e-9);
  }
}

TEST_CASE("forward_dynamics: nine-link biped (floating base) round trip", "[dyn]") {
  const Model model = read_dh_json(std::string(POISE_SOURCE_DIR) + "/examples/models/biped9.json");
  REQUIRE(model.nv() == 14);
  Data data = make_data(model);
  std::mt19937 rng(32);
  for (int k = 0; k < 5; ++k) {
    const auto s = poise::dyn::testing::random_state(model.nv(), rng);
    const Eigen::VectorXd tau = inverse_dynamics(model, data, s.q, s.qd, s.qdd);
    CHECK(rel_diff(forward_dynamics(model, data, s.q, s.qd, tau), s.qdd) < 1e-9);
  }
}
