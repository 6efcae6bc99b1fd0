// Gains search: the multithreaded grid equals cell-by-cell serial walks.
#include "poise/gait/gains_search.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "gait/thesis_start.hpp"

using namespace poise::gait;
using poise::test::thesis_start;


TEST_CASE("gains_search: threads give the same cells as serial walks", "[gait]") {
  Walker w;
  w.model = ModelType::Kneed;
  GainsGrid grid;
  grid.kp = {4, 7, 3};
  grid.kd = {0, 0.6, 2};
  grid.hip_rates = {1.0542, 1.2};
  const GainsResult r = gains_search(w, thesis_start(), grid, 4, StepOptions{}, 2, {});
  REQUIRE(r.cells.size() == 12);
  int feasible = 0;
  for (const GainsCell& c : r.cells) {
    Walker v = w;
    v.gains = {c.kp, c.kd};
    WalkState s = thesis_start();
    s.theta_dot(0) = c.hip_rate;
    const WalkResult serial = walk(v, s, 4, StepOptions{});
    CHECK(c.walked == !serial.fell);
    CHECK(c.steps_walked == static_cast<int>(serial.steps.size()));
    CHECK(c.power_repo == serial.power_repo);
    feasible += c.walked ? 1 : 0;
  }
  CHECK(r.feasible == feasible);
  // the thesis' level gains (kp = 6, kd = 0) are inside the grid's kp range and walk (theory §5.2)
  CHECK(r.feasible > 0);
  CHECK_THROWS(gains_search(w, thesis_start(), GainsGrid{{1, 2, 0}, {0, 1, 1}, {}}, 4, StepOptions{}, 1, {}));
}
