// The geometric enumeration of motion starts (candidate_starts: faces of the arrangement of normal and tangent
// planes) against the former status enumeration (tests/stability/reference/status_enumeration.cpp: every kept
// set and 3 statuses per kept frictional contact), on random scenes of up to 8 contacts: the same realizable
// starts, pattern for pattern, for a given inertia and for every inertia; and the stated polynomial bound.
#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "poise/stability/dynamic_realizability.hpp"
#include "stability/reference/reference.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
namespace st = poise::stability;

namespace {

std::vector<int> key_of(const st::MotionStart& m) {
  std::vector<int> k;
  for (st::ContactStart c : m.contacts) {
    k.push_back(static_cast<int>(c));
  }
  return k;
}

// random scenes on a coarse grid, so that normal lines meet at contact points, coincide or are parallel
Scene random_scene(std::mt19937_64& rng, std::size_t n) {
  auto uni = [&](long a, long b) { return std::uniform_int_distribution<long>(a, b)(rng); };
  static const int dirs[][2] = {{0, 1}, {3, 4}, {-3, 4}, {4, 3}, {-4, 3}, {1, 0}, {-1, 0}, {0, -1}, {5, 12}};
  static const char* mus[] = {"0", "1/4", "1/2", "1", "2"};
  Scene s = unit_weight_scene();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& d = dirs[uni(0, 8)];
    add(s, point_contact(FT(uni(-4, 4)) / FT(2), FT(uni(-2, 2)) / FT(2), FT(d[0]), FT(d[1]), q(mus[uni(0, 4)])));
  }
  return s;
}

}  // namespace

TEST_CASE("dynamic starts: the geometric enumeration finds the same realizable starts as the status enumeration",
          "[stability][random][dynamic]") {
  std::mt19937_64 rng(4242);
  long compared = 0, realizable = 0;
  for (int sc = 0; sc < 60; ++sc) {
    const std::size_t n = 1 + sc % 8;
    Scene s = random_scene(rng, n);
    std::size_t f = 0;
    for (const auto& c : s.contacts) {
      f += c.is_frictionless() ? 0 : 1;
    }
    // the bound of candidate_starts holds (1 + n max(1, 4(N − 1)), N = n + f planes)
    const std::vector<st::MotionStart> cand = st::candidate_starts(s);
    CHECK(cand.size() <= st::max_candidate_starts(n, f));
    const Point2 G(FT(std::uniform_int_distribution<long>(-6, 6)(rng)) / FT(4),
                   FT(std::uniform_int_distribution<long>(-2, 6)(rng)) / FT(4));
    for (const st::InertiaModel& I : {st::InertiaModel{}, st::InertiaModel{FT(1) / FT(3)}}) {
      std::set<std::vector<int>> a, b;
      for (const auto& d : st::realizable_starts(s, G, I)) {
        a.insert(key_of(d.start));
      }
      for (const auto& d : st::reference::realizable_starts_by_status(s, G, I)) {
        b.insert(key_of(d.start));
      }
      INFO("scene " << sc << " with " << n << " contacts");
      CHECK(a == b);
      // the first one found is the first of the status enumeration (same order)
      if (!a.empty()) {
        CHECK(key_of(st::realizable_starts(s, G, I, true).front().start) ==
              key_of(st::reference::realizable_starts_by_status(s, G, I).front().start));
      }
      ++compared;
      realizable += a.empty() ? 0 : 1;
    }
  }
  CHECK(compared == 120);
  CHECK(realizable > 10);  // the comparison is not vacuous
}

TEST_CASE("dynamic starts: a polygon on a floor has few candidates, within the bound", "[stability][dynamic]") {
  // k corners (i, 0) on the floor y = 0, μ = 1/2. Hand count in z = (a_Ox, a_Oy, α): N_i = (0, 1, i) and every
  // T_i = (1, 0, 0). On the circle N_i·z = 0 the others need α (j − i) ≥ 0: an inner corner leaves only
  // α = 0, a_y = 0, the two horizontal slides (every corner kept, slipping +t or −t); an end corner leaves the
  // half α ≷ 0 with the pivot about it (its tangent plane's cut) and the two slips on either side of that pole.
  // With the free fall: 1 + 2 + 2·3 = 9 candidates for every k ≥ 2, far below the bound 1 + 4k(2k − 1).
  for (std::size_t k : {2u, 5u, 16u}) {
    Scene s = unit_weight_scene();
    for (std::size_t i = 0; i < k; ++i) {
      add(s, point_contact(FT(static_cast<long>(i)), FT(0), FT(0), FT(1), q("1/2")));
    }
    const auto cand = st::candidate_starts(s);
    CHECK(cand.size() == 9);
    CHECK(cand.size() <= st::max_candidate_starts(k, k));
    // the realizable ones at a CG above the middle: none (the polygon stands)
    CHECK(st::realizable_starts(s, Point2(FT(static_cast<long>(k - 1)) / FT(2), FT(1)), st::InertiaModel{}).empty());
    // and beyond the last corner the pivot about it starts
    CHECK_FALSE(
        st::realizable_starts(s, Point2(FT(static_cast<long>(k)), FT(1)), st::InertiaModel{}, true).empty());
  }
}
