// The contract of irrational contact normals (Contact::n_root, issue 11): the exact normal, its tangent and
// its rational squared length. Independent route: the values by hand in the comments.
#include <catch2/catch.hpp>

#include "poise/core/check.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/stability/scene.hpp"

#include "scene_builders.hpp"

using namespace poise::test;
using poise::geom::Root;
using poise::geom::sqrt_root;
namespace st = poise::stability;

TEST_CASE("root normals: the exact normal, tangent and squared length of a unit normal in Q(sqrt 2)",
          "[stability]") {
  // n = (1/√2)(1, 1) = (√2/2, √2/2): n·n = 1/2 + 1/2 = 1 exactly; t = (n_y, −n_x) = (√2/2, −√2/2)
  const Root h = sqrt_root(FT(2)) / FT(2);
  st::Contact c = point_contact(FT(0), FT(0), FT(1), FT(1), FT(0));
  CHECK_FALSE(c.has_root_normal());
  CHECK(c.normal_squared_length() == FT(2));  // (1, 1)·(1, 1)
  c.n_root = poise::geom::RootPoint{h, h};
  CHECK(c.has_root_normal());
  CHECK(c.normal_root().x == h);
  CHECK(c.tangent_root().x == h);
  CHECK(c.tangent_root().y == -h);
  CHECK(c.normal_squared_length() == FT(1));
  st::Scene s;
  s.contacts = {c};
  CHECK(s.has_root_normals());
  CHECK_FALSE(s.has_root_points());
  // an algebraic normal of irrational squared length breaks the contract: (1 + √2, 1)·(1 + √2, 1) = 4 + 2√2
  c.n_root = poise::geom::RootPoint{Root(1) + sqrt_root(FT(2)), Root(1)};
  CHECK_THROWS_AS(c.normal_squared_length(), poise::InvalidArgument);
}
