// Charts: the data window, clear refusals, deterministic files; stacked panels; stick figures.
#include "poise/viz/chart.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "poise/core/check.hpp"
#include "poise/viz/stick_figure.hpp"

using namespace poise::viz;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
std::string out(const std::string& name) {
  const auto d = std::filesystem::path(POISE_BINARY_DIR) / "tests" / "viz" / "out";
  std::filesystem::create_directories(d);
  return (d / name).string();
}
Chart sine() {
  Chart c;
  c.title = "sine";
  Series s{"sin", {}, {}};
  for (int i = 0; i <= 20; ++i) {
    s.x.push_back(0.1 * i);
    s.y.push_back(std::sin(0.1 * i));
  }
  c.series.push_back(s);
  return c;
}
}  // namespace

TEST_CASE("chart: the window is the data padded by 5 %, fixed ranges win, zero line is kept", "[viz]") {
  Chart c = sine();
  Range x, y;
  chart_ranges(c, x, y);
  // data: x in [0, 2], y in [0, sin(1.6)] (the maximum sample, 1.6 is the sample nearest pi/2)
  CHECK(x.lo == Approx(-0.1));
  CHECK(x.hi == Approx(2.1));
  CHECK(y.lo == Approx(-0.05 * std::sin(1.6)));
  c.y_range = Range{-2, 2};
  chart_ranges(c, x, y);
  CHECK(y.lo == -2);
  CHECK(y.hi == 2);
  Chart z;
  z.zero_line = true;
  z.series.push_back({"", {0, 1}, {5, 6}});
  chart_ranges(z, x, y);
  CHECK(y.lo < 0);
}

TEST_CASE("chart: no data or ragged series are refused; files are deterministic", "[viz]") {
  CHECK_THROWS_AS(write_chart(out("empty.svg"), Chart{}), poise::InvalidArgument);
  Chart r;
  r.series.push_back({"r", {0, 1}, {0}});
  CHECK_THROWS_WITH(write_chart(out("ragged.svg"), r), Catch::Contains("'r'"));
  write_chart(out("a.svg"), sine());
  write_chart(out("b.svg"), sine());
  CHECK(slurp(out("a.svg")) == slurp(out("b.svg")));
  write_panels(out("p.svg"), "two panels", {sine(), sine()});
  CHECK(slurp(out("p.svg")).find("<svg") != std::string::npos);
  write_chart(out("a.png"), sine());
  CHECK(slurp(out("a.png")).compare(1, 3, "PNG") == 0);
}

TEST_CASE("stick figure: bad joint indices and sizes are refused", "[viz]") {
  Page page(100, 100);
  const Axes ax = fit_axes({0, 0, 100, 100}, {0, 1}, {0, 1});
  StickFigure s;
  s.x = {0, 1};
  s.y = {0, 1};
  s.chains = {{{0, 1}, {palette(0), 1}}};
  s.dots = {1};
  CHECK_NOTHROW(draw_stick_figure(page, ax, s));
  s.chains = {{{0, 2}, {palette(0), 1}}};
  CHECK_THROWS_AS(draw_stick_figure(page, ax, s), poise::InvalidArgument);
  s.y = {0};
  CHECK_THROWS_AS(draw_stick_figure(page, ax, s), poise::InvalidArgument);
}
