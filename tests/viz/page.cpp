// The page: deterministic bytes (also for the n-th page of a process), SVG and PNG, clear errors.
#include "poise/viz/page.hpp"

#include <catch2/catch.hpp>

#include <string>

#include "poise/core/check.hpp"

using namespace poise::viz;

namespace {
std::string draw(Format f) {
  Page page(200, 100.5, f);
  page.rectangle({10, 10, 50, 30});
  page.fill(palette(1));
  page.circle({100, 50}, 20);
  page.stroke({palette(0), 2, 1, dashed()});
  page.text({100, 90}, "poise", Font{12, true}, kBlack, 0.5, 0.5);
  return page.finish();
}
}  // namespace

TEST_CASE("page: the same drawing gives the same SVG bytes in one process", "[viz]") {
  // Cairo numbers surfaces per process; without renumbering the second page would differ
  const std::string a = draw(Format::Svg), b = draw(Format::Svg);
  CHECK(a.rfind("<?xml", 0) == 0);
  CHECK(a == b);
  // the fill colour as Cairo writes it: palette(1) = (0.84, 0.37, 0) in percent
  CHECK(a.find("rgb(84%,37%,0%)") != std::string::npos);
}

TEST_CASE("page: PNG output has the PNG signature and the page size rounded up", "[viz]") {
  const std::string png = draw(Format::Png);
  REQUIRE(png.size() > 24);
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  // IHDR: width and height as big-endian 32-bit integers at bytes 16..23 (PNG specification §11.2.2)
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  CHECK(be32(16) == 200u);
  CHECK(be32(20) == 101u);
  CHECK(draw(Format::Png) == png);
}

TEST_CASE("page: surface ids are renumbered in order of appearance, text is left alone", "[viz]") {
  const std::string in = "<g id=\"surface7\"><use xlink:href=\"#surface12\"/><use xlink:href=\"#surface7\"/>"
                         "<text>surface9</text></g>";
  CHECK(renumber_svg_ids(in) == "<g id=\"surface1\"><use xlink:href=\"#surface2\"/><use xlink:href=\"#surface1\"/>"
                                "<text>surface9</text></g>");
}

TEST_CASE("page: bad sizes, drawing after finish and unwritable files are refused", "[viz]") {
  CHECK_THROWS_AS(Page(0, 10), poise::InvalidArgument);
  CHECK_THROWS_AS(Page(10, 30000), poise::InvalidArgument);
  Page p(10, 10);
  p.finish();
  CHECK_THROWS_AS(p.rectangle({0, 0, 1, 1}), poise::InvalidArgument);
  CHECK_THROWS_AS(p.finish(), poise::InvalidArgument);
  Page q(10, 10);
  CHECK_THROWS_WITH(q.write("/nonexistent-dir/x.svg"), Catch::Contains("/nonexistent-dir/x.svg"));
}
