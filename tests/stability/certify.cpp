// certify() and the Catch2 matchers of poise/testing.hpp (lib/poise/stability/certify.hpp). Expected regions
// are the theory's closed forms (statics.md): §4.2 rolling on one frictional contact, stable iff
// y_G − y_C < d cos β (disc r = 1 on a floor: J_g = (0, 1)); §4.6/T16 frictional stairs, first-order stable
// strip 0 < x_G < 1 inside the equilibrium strip [−1/2, 3/2]; §4.4 degenerate case 1/T13, parallel vertical
// normals, stable iff x_G < 1 for every height. Every counterexample is re-checked here: inside the box and
// not `stable` by stability_at.
#include <catch2/catch.hpp>

#include <random>

#include "poise/core/check.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/testing.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::stability::CgBox;
using poise::stability::Certificate;
using poise::stability::Stability;
using poise::stability::certify;
using poise::stability::stability_at;

namespace {

Scene disc_on_floor() {  // T1/T7 geometry with friction: ρ_m = 1 on a flat floor, J_g = (0, 1)
  Scene s = unit_weight_scene();
  s.name = "disc";
  add(s, point_contact(0, 0, 0, 1, q("1/2"), Curve::arc(1), Curve::line()));
  return s;
}

Scene stairs_mu2() {  // T16
  Scene s = unit_weight_scene();
  s.name = "stairs";
  add(s, point_contact(0, 0, 0, 1, 2));
  add(s, point_contact(1, 1, 0, 1, 2));
  return s;
}

Scene parallel_normals() {  // T13: C1 = (0,0) ρ_m = 1 in ρ_f = 4; C2 = (2,0) ρ_m = 1 on ρ_f = −2, frictionless
  Scene s = unit_weight_scene();
  s.name = "T13";
  add(s, point_contact(0, 0, 0, 1, 0, Curve::arc(1), Curve::arc(4)));
  add(s, point_contact(2, 0, 0, 1, 0, Curve::arc(1), Curve::arc(-2)));
  return s;
}

CgBox box(const char* x0, const char* y0, const char* x1, const char* y1) { return poise::cg_box(x0, y0, x1, y1); }

// the counterexample lies in the box and is not stable
void check_counterexample(const Scene& s, const CgBox& b, const Certificate& c) {
  REQUIRE_FALSE(c.certified);
  REQUIRE(c.counterexample);
  const Point2& G = c.counterexample->p_WG;
  CHECK(b.contains(G));
  CHECK(stability_at(s, G).stability != Stability::Stable);
  CHECK(c.counterexample->stability != Stability::Stable);
}

}  // namespace

TEST_CASE("certify: rolling disc, the segment of the stable half-line below J_g", "[stability][certify]") {
  const Scene s = disc_on_floor();
  CHECK(certify(s, box("0", "-3", "0", "0.99")).certified);
  CHECK(certify(s, box("0", "1/2", "0", "1/2")).certified);  // a point box
  // up to J_g itself: J_g is critical (second order vanishes), the counterexample is exactly (0, 1)
  const CgBox to_jg = box("0", "0", "0", "1");
  Certificate c = certify(s, to_jg);
  check_counterexample(s, to_jg, c);
  CHECK(c.counterexample->p_WG == Point2(0, 1));
  CHECK(c.counterexample->stability == Stability::Critical);
  // beyond J_g: unstable
  const CgBox above = box("0", "1.5", "0", "2");
  c = certify(s, above);
  check_counterexample(s, above, c);
  CHECK(c.counterexample->stability == Stability::Unstable);
}

TEST_CASE("certify: a box of positive area around a 1-D stability region is never certified", "[stability][certify]") {
  const Scene s = disc_on_floor();
  const CgBox b = box("-0.001", "0.2", "0.001", "0.3");
  Certificate c = certify(s, b);
  check_counterexample(s, b, c);
  CHECK(c.counterexample->stability == Stability::None);  // off the equilibrium line x = 0
  // a horizontal segment crossing the line: also not certified
  const CgBox seg = box("-1", "0.5", "1", "0.5");
  check_counterexample(s, seg, certify(s, seg));
}

TEST_CASE("certify: frictional stairs (T16), boxes inside and across the first-order strip (0, 1)", "[stability][certify]") {
  const Scene s = stairs_mu2();
  CHECK(certify(s, box("0.01", "-2", "0.99", "5")).certified);
  for (const CgBox& b : {box("-0.4", "0", "0.5", "2"),   // tips about c1
                         box("0", "0.5", "0.5", "2"),     // touches x = 0: the pivot line
                         box("0.5", "0", "1.2", "2"),     // tips about c2
                         box("1.4", "0", "1.8", "2")}) {  // leaves the equilibrium strip [−1/2, 3/2]
    check_counterexample(s, b, certify(s, b));
  }
}

TEST_CASE("certify: parallel vertical normals (T13), stable iff x_G < 1 at every height", "[stability][certify]") {
  const Scene s = parallel_normals();
  CHECK(certify(s, box("0.1", "-10", "0.9", "10")).certified);
  const CgBox b = box("0.5", "0", "1", "1");
  Certificate c = certify(s, b);
  check_counterexample(s, b, c);
  CHECK(c.counterexample->p_WG.x() == FT(1));  // where the box leaves the region
}

TEST_CASE("certify: over a list of scenes, all must hold", "[stability][certify]") {
  const std::vector<Scene> ok{stairs_mu2(), parallel_normals()};
  CHECK(certify(ok, box("0.1", "0", "0.9", "1")).certified);
  const std::vector<Scene> bad{stairs_mu2(), parallel_normals(), disc_on_floor()};
  const CgBox b = box("0.1", "0", "0.9", "1");
  Certificate c = certify(bad, b);
  REQUIRE_FALSE(c.certified);
  CHECK(c.scene_index == 2);
  check_counterexample(bad[2], b, c);
  CHECK_THROWS_AS(certify(std::vector<Scene>{}, b), poise::InvalidArgument);
  CHECK_THROWS_AS(certify(ok[0], box("1", "0", "0", "1")), poise::InvalidArgument);
}

TEST_CASE("testing.hpp: matchers pass and fail with the reason in the message", "[stability][certify]") {
  const Scene disc = disc_on_floor();
  REQUIRE_THAT(disc, poise::IsStableAt(poise::cg("0", "0.5")));
  REQUIRE_THAT(disc, !poise::IsStableAt(poise::cg("0", "1.5")));
  REQUIRE_THAT(disc, poise::HasVerdictAt(poise::cg("0", "1"), Stability::Critical));
  REQUIRE_THAT(disc, poise::IsStableOver(box("0", "0", "0", "0.9")));
  REQUIRE_THAT(std::vector<Scene>({stairs_mu2(), parallel_normals()}), poise::AreStableOver(box("0.1", "0", "0.9", "1")));

  // a failing matcher describes poise's verdict and the lowering motion / counterexample
  auto at = poise::IsStableAt(poise::cg("0", "1.5"));
  CHECK_FALSE(at.match(disc));
  CHECK_THAT(at.describe(), Catch::Contains("is stable with its CG at (0, 3/2)") && Catch::Contains("unstable"));
  CHECK_THAT(at.describe(), Catch::Contains(stability_at(disc, Point2(0, FT(3) / 2)).reason));
  auto over = poise::IsStableOver(box("-1/10", "0", "0", "1/2"));
  CHECK_FALSE(over.match(disc));
  CHECK_THAT(over.describe(), Catch::Contains("not certified") && Catch::Contains("counterexample CG"));
  CHECK_THROWS_AS(poise::cg("x", "1"), std::invalid_argument);
}

TEST_CASE("testing.hpp: one analysis per scene content, shared by the matchers", "[stability][certify]") {
  const Scene disc = disc_on_floor();
  Scene copy = disc;
  const auto a = poise::testing_detail::analysis_of(disc);
  CHECK(poise::testing_detail::analysis_of(copy).get() == a.get());  // same content: the same analysis
  copy.contacts[0].mu = FT(1) / FT(7);
  CHECK(poise::testing_detail::analysis_of(copy).get() != a.get());  // changed content: a new one
  // the matcher's verdicts are the analysis' and agree with stability_at (the independent per-CG route)
  for (const char* y : {"1/2", "1", "3/2"}) {
    const Point2 G = poise::cg("0", y);
    CHECK(a->classify(G) == stability_at(disc, G).stability);
    CHECK(poise::HasVerdictAt(G, stability_at(disc, G).stability).match(disc));
  }
}

TEST_CASE("StabilityClassifier, EquilibriumClassifier: the exact answers, also exactly on the bounds", "[stability][certify]") {
  // the filtered classifiers must give exactly contains() / side_of(); CGs on a grid of 1/8 hit the bounds
  // x = 0, 1/2, 1, 3/2 of these regions exactly (the exact fallback), the others are decided by intervals
  for (const Scene& s : {stairs_mu2(), parallel_normals(), disc_on_floor()}) {
    const poise::stability::StabilityRegion R = poise::stability::stability_region(s);
    const poise::stability::StabilityClassifier sc(R);
    const poise::stability::EquilibriumClassifier ec(R.equilibrium);
    long inside = 0;
    for (int i = -16; i <= 24; ++i) {
      for (int j = -8; j <= 16; ++j) {
        const Point2 G(FT(i) / FT(8), FT(j) / FT(8));
        CHECK(sc.contains(G) == poise::stability::contains(R, G));
        CHECK(ec.side_of(G) == R.equilibrium.side_of(G));
        inside += sc.contains(G);
      }
    }
    CHECK(inside > 0);
  }
}

TEST_CASE("certify: random scenes and boxes, certificates never refuted by sampling", "[tools][certify][random]") {
  // an independent refutation route: a certified box must have every sampled CG (a 5 × 5 grid with the
  // corners) stable by stability_at; a refused box must come with a verified counterexample inside it
  std::mt19937 rng(271828);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  long certified = 0, refused = 0;
  for (int sc = 0; sc < 150; ++sc) {
    Scene s = unit_weight_scene();
    const int k = uni(1, 3);
    for (int i = 0; i < k; ++i) {
      const bool frictional = uni(0, 3) > 0;
      const Curve body = uni(0, 2) == 0 ? Curve::arc(FT(uni(1, 4)) / FT(2)) : Curve::corner();
      static const int normals[][2] = {{0, 1}, {3, 4}, {-3, 4}, {5, 12}, {-5, 12}, {7, 24}, {-7, 24}};
      const auto& n = normals[uni(0, 6)];  // rational length (arc contacts need it)
      add(s, point_contact(FT(uni(-4, 4)) / FT(4), FT(uni(-2, 2)) / FT(4), FT(n[0]), FT(n[1]),
                           frictional ? FT(uni(2, 10)) / FT(10) : FT(0), body, Curve::line()));
    }
    const poise::stability::StabilityRegion R = poise::stability::stability_region(s);
    // boxes: random, and a box inside the first band when there is one
    std::vector<CgBox> boxes;
    for (int b = 0; b < 2; ++b) {
      const FT x0 = FT(uni(-8, 8)) / FT(8), y0 = FT(uni(-8, 8)) / FT(8);
      boxes.push_back({x0, y0, x0 + FT(uni(0, 4)) / FT(8), y0 + FT(uni(0, 4)) / FT(8)});
    }
    for (const auto& p : R.pieces) {
      if (p.kind == poise::stability::StabilityPiece::Kind::Band && p.x_lo && p.x_hi) {
        const FT w = *p.x_hi - *p.x_lo;
        boxes.push_back({*p.x_lo + w / 4, FT(-1), *p.x_hi - w / 4, FT(1)});
        break;
      }
    }
    for (const CgBox& b : boxes) {
      const Certificate c = certify(s, R, b);
      if (c.certified) {
        ++certified;
        for (int i = 0; i <= 4; ++i) {
          for (int j = 0; j <= 4; ++j) {
            const Point2 G(b.x_min + (b.x_max - b.x_min) * FT(i) / FT(4), b.y_min + (b.y_max - b.y_min) * FT(j) / FT(4));
            INFO("scene " << sc << " CG (" << CGAL::to_double(G.x()) << ", " << CGAL::to_double(G.y()) << ")");
            CHECK(stability_at(s, G).stability == Stability::Stable);
          }
        }
      } else {
        ++refused;
        check_counterexample(s, b, c);
      }
    }
  }
  WARN("random certify: " << certified << " boxes certified (each confirmed on 25 sampled CGs), " << refused
                          << " refused with a verified counterexample");
  CHECK(certified >= 20);
  CHECK(refused >= 100);
}

TEST_CASE("certify: a box across an irrational band line is decided on the line's own pieces", "[stability]") {
  // examples/curves/flat_soles_incline_half.json: its strip interior is stable across the inner heel line
  // x = xi = 1/4 − 6/125·√5 (decided by translation; the long-double oracle agrees, tests/tools/oracle_lines.cpp).
  // The same region written unmerged (two bands and the whole line s = W xi between them) makes certify
  // cover the box's chord on that irrational line; the line cut to a half-line y < 1 excludes the algebraic
  // CG (xi, 1), which the exact verdict there (stable, by translation) contradicts: an InternalError, not a
  // refusal (certify checks what it excludes)
  using poise::geom::Root;
  using Kind = poise::stability::StabilityPiece::Kind;
  const Scene s =
      poise::io::read_scene_file(std::string(POISE_SOURCE_DIR) + "/examples/curves/flat_soles_incline_half.json").scene;
  const poise::stability::StabilityRegion merged = poise::stability::stability_region(s);
  REQUIRE(merged.pieces.size() == 3);
  REQUIRE(merged.pieces[1].kind == Kind::Band);
  const Root xi = Root(FT(1) / FT(4)) - poise::geom::sqrt_root(FT(5)) * FT(6) / FT(125), si = xi * s.weight();
  poise::stability::StabilityRegion split = merged;
  poise::stability::StabilityPiece left = merged.pieces[1], right = merged.pieces[1], line;
  left.s_hi_root = si;
  left.x_hi_root = xi;
  right.s_lo_root = si;
  right.x_lo_root = xi;
  line.kind = Kind::Line;
  line.s_root = si;
  line.x_root = xi;
  line.up_W = merged.pieces[1].up_W;
  split.pieces = {merged.pieces[0], left, line, right, merged.pieces[2]};
  const CgBox wide = box("-0.2", "0.9", "0.2", "1.1");
  const Certificate c = certify(s, split, wide);
  INFO(c.explanation);
  CHECK(c.certified);
  CHECK(c.explanation.find("only inside the region's pieces there") != std::string::npos);
  split.pieces[2].kind = Kind::HalfLine;
  split.pieces[2].to_root = poise::geom::RootPoint{xi, Root(1)};
  CHECK_THROWS_AS(certify(s, split, wide), poise::InternalError);
  CHECK_THROWS_WITH(certify(s, split, wide), Catch::Contains("excludes the algebraic CG"));
  CHECK(certify(s, merged, wide).certified);
}
