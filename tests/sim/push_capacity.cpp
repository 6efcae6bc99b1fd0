// push_capacity on its worker pool: the entries do not depend on the number of workers (each entry is its
// own deterministic bisection; the serial run is the reference), and an interrupt stops every worker and
// reaches the caller. Small on purpose: two directions, one controller (posture_hold: it stands without a
// push, so every entry runs simulations), no halving after the bracket.
#include <catch2/catch.hpp>

#include "poise/core/interrupt.hpp"
#include "poise/sim/push_capacity.hpp"
#include "poise/sim/push_spec.hpp"

namespace {
poise::sim::PushScenario scenario() {
  return poise::sim::read_push_spec_file(std::string(POISE_SOURCE_DIR) + "/examples/push/double_level_forward.json")
      .scenario;
}
}  // namespace

TEST_CASE("push_capacity: two workers give the entries of one", "[sim][capacity]") {
  const poise::sim::PushScenario sc = scenario();
  const std::vector<poise::ctrl::ControllerKind> kinds{poise::ctrl::ControllerKind::posture_hold};
  const poise::sim::PushCapacity one = poise::sim::push_capacity(sc, kinds, 2, 1, 0);
  const poise::sim::PushCapacity two = poise::sim::push_capacity(sc, kinds, 2, 2, 0);
  REQUIRE(one.entries.size() == 2);
  REQUIRE(two.entries.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(two.entries[i].phi == one.entries[i].phi);
    CHECK(two.entries[i].impulse == one.entries[i].impulse);
    CHECK(two.entries[i].impulse_fail == one.entries[i].impulse_fail);
    CHECK(two.entries[i].runs == one.entries[i].runs);
    CHECK(one.entries[i].runs >= 1);  // the bracket's first simulation at least
  }
}

TEST_CASE("push_capacity: an interrupt stops the workers and is rethrown to the caller", "[sim][capacity]") {
  const poise::sim::PushScenario sc = scenario();
  poise::clear_interrupt();
  int reports = 0;
  // Ctrl-C while the workers run: requested from the first entry's report (on a worker thread)
  CHECK_THROWS_AS(poise::sim::push_capacity(sc, {poise::ctrl::ControllerKind::posture_hold}, 4, 2, 0,
                                            [&](int, int) {
                                              ++reports;
                                              poise::request_interrupt();
                                            }),
                  poise::Interrupted);
  CHECK(reports >= 1);
  CHECK(reports <= 2);  // one entry per worker at most (the one running when it came); the rest skipped
  poise::clear_interrupt();
}
