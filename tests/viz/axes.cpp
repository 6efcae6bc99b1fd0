// Axes: tick spacing and texts, the data-to-page map and equal aspect.
#include "poise/viz/axes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "poise/core/check.hpp"

using namespace poise::viz;

TEST_CASE("axes: nice_step is the smallest 1, 2, 2.5, 5, 10 x 10^k at least span/target", "[viz]") {
  // by hand: 1/8 = 0.125 -> 0.2; 10/4 = 2.5 -> 2.5; 7/7 = 1 -> 1; 0.3/6 = 0.05 -> 0.05; 3.2/1 -> 5
  CHECK(nice_step(1, 8) == Approx(0.2));
  CHECK(nice_step(10, 4) == Approx(2.5));
  CHECK(nice_step(7, 7) == Approx(1));
  CHECK(nice_step(0.3, 6) == Approx(0.05));
  CHECK(nice_step(3.2, 1) == Approx(5));
  CHECK_THROWS_AS(nice_step(0, 4), poise::InvalidArgument);
  CHECK_THROWS_AS(nice_step(std::numeric_limits<double>::infinity(), 4), poise::InvalidArgument);
}

TEST_CASE("axes: tick labels carry the decimals of the step and no negative zero", "[viz]") {
  CHECK(tick_label(0.25, 0.25) == "0.25");
  CHECK(tick_label(10, 5) == "10");
  CHECK(tick_label(-1e-17, 0.5) == "0.0");
  CHECK(tick_label(-0.4, 0.2) == "-0.4");
}

TEST_CASE("axes: the frame corners are the window corners; equal aspect equalises the scales", "[viz]") {
  const Axes ax = fit_axes({10, 20, 200, 100}, {-1, 1}, {0, 4});
  CHECK(ax.page(-1, 0).x == Approx(10));
  CHECK(ax.page(-1, 0).y == Approx(120));  // y up in data, down on the page
  CHECK(ax.page(1, 4).x == Approx(210));
  CHECK(ax.page(1, 4).y == Approx(20));
  const Axes eq = fit_axes({10, 20, 200, 100}, {-1, 1}, {0, 4}, true);
  CHECK(eq.scale_x() == Approx(eq.scale_y()));
  // the window still holds the data: x widened about 0 (200 pt / 25 pt per unit = 8 units)
  CHECK(eq.x.lo == Approx(-4));
  CHECK(eq.x.hi == Approx(4));
  CHECK(eq.y.lo == Approx(0));
  CHECK(eq.y.hi == Approx(4));
  CHECK_THROWS_AS(fit_axes({0, 0, 10, 10}, {1, 1}, {0, 1}), poise::InvalidArgument);
}

TEST_CASE("axes: data ranges skip non-finite values; padding widens by a fraction", "[viz]") {
  const Range r = data_range({1, std::nan(""), -2, std::numeric_limits<double>::infinity(), 3});
  CHECK(r.lo == -2);
  CHECK(r.hi == 3);
  const Range p = padded(r, 0.1);
  CHECK(p.lo == Approx(-2.5));
  CHECK(p.hi == Approx(3.5));
  CHECK(data_range({}).lo > data_range({}).hi);
}
