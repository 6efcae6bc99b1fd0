// Issue 11, limit B: band lines s(G) = s of irrational s (a first-order breakpoint or an equilibrium bound at
// irrational contact points) are decided in the scene translated onto them (translated_scene.hpp). Expected
// pieces come from independent routes named at each check: the closed form of a flat foot (a pivot about a
// corner whose vertical holds the CG: J_g = C, stable iff the CG is below the corner, statics.md §4.6 with
// §4.2), the four-bar's inflection circle (§4.4, four_bar_inflection_circle_root), the rational engine on
// the same stance before an irrational translation, and the rational incline (3, 4)/5. The long-double
// oracle on these lines is in tests/tools/oracle_lines.cpp.
#include <catch2/catch.hpp>

#include <string>

#include "poise/geom/algebraic.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/stability/certify.hpp"
#include "poise/stability/classifiers.hpp"
#include "poise/stability/inflection_circle.hpp"
#include "poise/stability/stability_region.hpp"
#include "poise/stability/translated_scene.hpp"

#include "scene_builders.hpp"

namespace st = poise::stability;
using namespace poise::test;
using poise::geom::Root;
using poise::geom::RootPoint;
using poise::geom::sqrt_root;
using Kind = st::StabilityPiece::Kind;
using st::Stability;
using st::StabilityPiece;

namespace {

const Root sqrt5 = sqrt_root(FT(5));

// a body corner at the exact point p on straight ground of normal n (p_WC near p: drawing only)
Contact corner_at(const RootPoint& p, const FT& nx, const FT& ny, const FT& mu) {
  Contact c;
  c.body = Curve::corner();
  c.ground = Curve::line();
  c.n_W = Vector2(nx, ny);
  c.mu = mu;
  c.p_root = p;
  c.p_WC = Point2(FT(poise::geom::to_double(p.x)), FT(poise::geom::to_double(p.y)));
  return c;
}

// a flat sole of length 1 on the incline of direction (2, 1) (normal (−1, 2)) from the heel H to the toe
// T = H + (2, 1)/√5
Scene sole(const RootPoint& H, const FT& mu) {
  return two(corner_at(H, -1, 2, mu), corner_at({H.x + sqrt5 * FT(2) / FT(5), H.y + sqrt5 / FT(5)}, -1, 2, mu));
}

bool same(const std::optional<RootPoint>& a, const std::optional<RootPoint>& b) {
  return a.has_value() == b.has_value() && (!a || (a->x == b->x && a->y == b->y));
}

const StabilityPiece* line_piece_at(const st::StabilityRegion& r, const Root& s) {
  for (const StabilityPiece& p : r.pieces) {
    if (p.kind != Kind::Band && st::piece_s(p) == s) return &p;
  }
  return nullptr;
}

bool noted(const st::StabilityRegion& r, const std::string& what) {
  for (const std::string& n : r.notes) {
    if (n.find(what) != std::string::npos) return true;
  }
  return false;
}

// the half-line under a corner C on its vertical: x = C_x, y < C_y, C excluded (closed form above)
void check_half_line_below(const StabilityPiece* p, const RootPoint& C) {
  REQUIRE(p);
  CHECK(p->kind == Kind::HalfLine);
  REQUIRE(p->s_root);
  REQUIRE(p->x_root);
  CHECK(*p->x_root == C.x);
  CHECK_FALSE(p->x.has_value());
  CHECK_FALSE(st::piece_from(*p).has_value());
  CHECK(same(st::piece_to(*p), C));
  CHECK_FALSE(p->to_W.has_value());  // an irrational end
  CHECK_FALSE(p->to_closed);
}

}  // namespace

TEST_CASE("irrational lines: the sole's toe, an irrational strip bound, is decided", "[stability]") {
  // the sole with heel (0, 0) and toe T = (2√5/5, √5/5), μ = 1 > tan = 1/2: the strip 0 ≤ x ≤ 2√5/5. On each
  // end line the pivot about that end has a zero first order and J_g = C: the half-line below the corner
  // (closed form). The same sole on the rational incline (3, 4)/5 (heel (0, 0), toe (3/5, 4/5)) has the
  // band and these two half-lines (the rational engine).
  const Scene s = sole({Root(0), Root(0)}, 1);
  const st::StabilityRegion r = st::stability_region(s);
  const st::StabilityRegion rational = st::stability_region(two(point_contact(0, 0, -4, 3, 2), point_contact(q("3/5"), q("4/5"), -4, 3, 2)));
  REQUIRE(rational.pieces.size() == 3);
  CHECK(r.complete);
  CHECK_FALSE(noted(r, "holds no rational CG"));
  REQUIRE(r.pieces.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) CHECK(r.pieces[i].kind == rational.pieces[i].kind);
  const RootPoint T{sqrt5 * FT(2) / FT(5), sqrt5 / FT(5)};
  check_half_line_below(line_piece_at(r, T.x), T);  // s = W x = x (W = 1)
  // the verdict map on the toe's line: stable below T, the corner itself and above not stable
  const st::VerdictMap::Line* toe = nullptr;
  for (const auto& l : r.verdicts.lines) {
    if (l.s_root && *l.s_root == T.x) toe = &l;
  }
  REQUIRE(toe);
  REQUIRE(toe->roots_root.size() == 1);
  REQUIRE(toe->elements.size() == 3);
  CHECK(toe->elements[0] == std::optional<Stability>(Stability::Stable));
  REQUIRE(toe->elements[2]);
  CHECK(*toe->elements[2] != Stability::Stable);
  // the exact verdict at algebraic CGs of that line (stability_at_root): the closed form's sides of T
  CHECK(st::stability_at_root(s, {T.x, T.y - Root(1)}).stability == Stability::Stable);
  CHECK(st::stability_at_root(s, {T.x, T.y + Root(1)}).stability != Stability::Stable);
  // rational CGs are never on the irrational line: contains, the classifier and the map agree with stability_at
  const st::StabilityClassifier cls(r);
  const Root eps(FT(1) / FT(1000));
  for (const FT& x : {poise::geom::rational_between(T.x - eps, T.x), poise::geom::rational_between(T.x, T.x + eps)}) {
    for (const FT& y : {FT(-1), FT(0), FT(1)}) {
      const Point2 G(x, y);
      const Stability v = st::stability_at(s, G).stability;
      CHECK(st::contains(r, G) == (v == Stability::Stable));
      CHECK(cls.contains(G) == (v == Stability::Stable));
      CHECK(st::map_verdict(r, G) == std::optional<Stability>(v));
    }
  }
}

TEST_CASE("irrational lines: an irrational lower strip bound (the heel) is decided", "[stability]") {
  // the sole moved by −(2, 1)/√5: heel H = (−2√5/5, −√5/5), toe (0, 0); the strip −2√5/5 ≤ x ≤ 0 has the
  // irrational lower bound s_lo = −2√5/5: its line holds the half-line below the heel (closed form)
  const RootPoint H{-sqrt5 * FT(2) / FT(5), -sqrt5 / FT(5)};
  const Scene s = sole(H, 1);
  const st::StabilityRegion r = st::stability_region(s);
  REQUIRE(r.equilibrium.lo());
  CHECK(*r.equilibrium.lo() == H.x);
  CHECK_FALSE(r.equilibrium.s_lo.has_value());
  CHECK(r.complete);
  REQUIRE(r.pieces.size() == 3);
  check_half_line_below(line_piece_at(r, H.x), H);
  CHECK(r.pieces[0].s_root);  // ordered in s: the heel's line first
}

TEST_CASE("irrational lines: a stance translated by an irrational vector keeps its region", "[stability]") {
  // route: the rational engine on a rational stance S, against the algebraic engine on S translated by −P
  // (P = (√2/7, √3/5)): every line of the translate is irrational (s − L × P) and decided by translation;
  // its pieces must be those of S moved by −P, exactly
  Scene feet = unit_weight_scene();  // two flat feet on a floor, one with an arc heel
  add(feet, point_contact(0, 0, 0, 1, q("1/2")));
  add(feet, point_contact(1, 0, 0, 1, q("1/2")));
  add(feet, point_contact(3, 0, 0, 1, q("1/2"), Curve::arc(q("1/2"))));
  add(feet, point_contact(4, 0, 0, 1, q("1/2")));
  Scene stairs = unit_weight_scene();  // a corner on a step edge and a foot on an incline (3, 4)/5
  add(stairs, point_contact(0, 0, 0, 1, 2));
  add(stairs, point_contact(1, 1, -4, 3, 2));
  add(stairs, point_contact(q("8/5"), q("9/5"), -4, 3, 2));
  Scene pushed_feet = feet, pushed_stairs = stairs;  // forces at fixed points: irrational in the translate
  add_force(pushed_feet, q("1/10"), q("-1/5"), q("3/2"), 2);
  add_force(pushed_stairs, q("-1/10"), 0, q("1/2"), q("3/2"));
  add_force(pushed_stairs, 0, q("-1/4"), 1, 1);
  const RootPoint P{sqrt_root(FT(2)) / FT(7), sqrt_root(FT(3)) / FT(5)};
  for (const Scene& S : {feet, stairs, pushed_feet, pushed_stairs}) {
    const st::StabilityRegion a = st::stability_region(S);
    const Scene T = st::translated_scene(S, P);
    REQUIRE(T.has_root_points());
    for (const st::AppliedForce& f : T.applied) CHECK(f.has_root_point());
    const st::StabilityRegion b = st::stability_region(T);
    CHECK(a.complete);
    CHECK(b.complete);
    CHECK_FALSE(noted(b, "holds no rational CG"));
    const Root LxP = P.y * a.equilibrium.L_W.x() - P.x * a.equilibrium.L_W.y();  // s(G) = L × G
    REQUIRE(a.pieces.size() == b.pieces.size());
    std::size_t irrational_lines = 0;
    for (std::size_t i = 0; i < a.pieces.size(); ++i) {
      const StabilityPiece &p = a.pieces[i], &t = b.pieces[i];
      INFO("piece " << i << ": " << st::describe_kind(p));
      CHECK(p.kind == t.kind);
      auto shifted = [&](const std::optional<Root>& x) { return x ? std::optional<Root>(*x - LxP) : std::nullopt; };
      if (p.kind == Kind::Band) {
        CHECK(shifted(st::band_lo(p)) == st::band_lo(t));
        CHECK(shifted(st::band_hi(p)) == st::band_hi(t));
        continue;
      }
      irrational_lines += t.s_root.has_value();
      CHECK(st::piece_s(p) - LxP == st::piece_s(t));
      auto moved = [&](const std::optional<RootPoint>& q) {
        return q ? std::optional<RootPoint>(RootPoint{q->x - P.x, q->y - P.y}) : std::nullopt;
      };
      CHECK(same(moved(st::piece_from(p)), st::piece_from(t)));
      CHECK(same(moved(st::piece_to(p)), st::piece_to(t)));
      CHECK(p.from_closed == t.from_closed);
      CHECK(p.to_closed == t.to_closed);
    }
    CHECK(irrational_lines >= 1);
    // the map's elements where the translate decided them
    REQUIRE(a.verdicts.lines.size() == b.verdicts.lines.size());
    for (std::size_t i = 0; i < a.verdicts.lines.size(); ++i) {
      const auto &l = a.verdicts.lines[i], &m = b.verdicts.lines[i];
      if (m.elements.size() == 1 && !m.elements[0]) continue;  // a vanishing line (secant test), not translated
      REQUIRE(l.elements.size() == m.elements.size());
      for (std::size_t j = 0; j < l.elements.size(); ++j) {
        // a rational root of S (a corner) is irrational in the translate: no rational CG there, and a
        // second-order value vanishes at it (nullopt), where S's verdict is not stable
        if (m.elements[j]) {
          CHECK(l.elements[j] == m.elements[j]);
        } else {
          CHECK(j % 2 == 1);
          CHECK(l.elements[j] != std::optional<Stability>(Stability::Stable));
        }
      }
    }
    // the verdict at a CG by translation equals stability_at at rational CGs (a rational P' = G)
    for (const Point2& G : {Point2(q("1/2"), 1), Point2(q("7/2"), q("-1/3")), Point2(2, 5)}) {
      const Stability v = st::stability_at(S, G).stability;
      CHECK(st::stability_at_root(S, {Root(G.x()), Root(G.y())}).stability == v);
      // and in the translate, at the irrational CG G − P
      CHECK(st::stability_at_root(T, {Root(G.x()) - P.x, Root(G.y()) - P.y}).stability == v);
    }
  }
}

TEST_CASE("irrational lines: an irrational equilibrium line (a four-bar) is decided", "[stability]") {
  // two frictionless corners on the inclines of normals (−1, 2) and (1, 2) at C1 = (2√5/5, √5/5) and
  // C2 = (3 − 4√5/5, 2√5/5): the normals meet at O with O_x = 3/2 − √5/4 (by hand: C1 − λ(1, −2) = C2 +
  // μ(1, 2)), so the equilibrium region is that vertical line. The four-bar decides it: by §4.4 stable iff
  // y_G < y(J_g) (four_bar_inflection_circle_root, a closed form apart from stability_at's LP)
  const Scene s = two(corner_at({sqrt5 * FT(2) / FT(5), sqrt5 / FT(5)}, -1, 2, 0),
                      corner_at({Root(3) - sqrt5 * FT(4) / FT(5), sqrt5 * FT(2) / FT(5)}, 1, 2, 0));
  const st::StabilityRegion r = st::stability_region(s);
  REQUIRE(r.equilibrium.kind == st::EquilibriumRegion::Kind::Line);
  const Root Ox = Root(FT(3) / FT(2)) - sqrt5 / FT(4);
  REQUIRE(r.equilibrium.lo());
  CHECK(*r.equilibrium.lo() == Ox);  // W = 1: s = x
  const st::InflectionCircleRoot ic = st::four_bar_inflection_circle_root(s.contacts[0], s.contacts[1]);
  CHECK(ic.pole_W.x == Ox);
  const RootPoint J = ic.J_g();
  CHECK(J.x == Ox);
  REQUIRE(r.pieces.size() == 1);
  const StabilityPiece& p = r.pieces[0];
  CHECK(p.kind == Kind::HalfLine);
  CHECK(*p.s_root == Ox);
  CHECK_FALSE(st::piece_from(p).has_value());
  CHECK(same(st::piece_to(p), J));
  CHECK_FALSE(p.to_closed);  // critical at J_g
  CHECK_FALSE(noted(r, "holds no rational CG"));
}

TEST_CASE("irrational lines: a push at a fixed point moves the toe's line and its critical height",
          "[stability]") {
  // the sole of the first case (heel H = (0, 0), toe T = (2√5/5, √5/5), μ = 1, W = 1) pushed by f = (1/10, 0)
  // at the fixed body point P = (0, 1/2). By hand: L = (0, −1), s(G) = L × G = x; R = −(L + f) = (−1/10, 1)
  // (inside both cones: μ = 1 > its angle to the normal); m_F = P × f = −1/20. All the load at H or at T
  // gives the moments H × R = 0 and T × R = 21√5/50, so the strip is −1/20 ≤ x ≤ −1/20 + 21√5/50 (the bound
  // moved by m_F/W). On the toe's line the pivot about T has a zero first order, and its second order is
  // V'' = −W (G_y − T_y) + f·(P − T) (the body point X turns about T: X'' = −(X − T)), so the line is
  // stable iff G_y < T_y + f·(P − T)/W = √5/5 − √5/25 = 4√5/25 (T_y without the push). On the heel's line
  // x = −1/20, likewise stable iff G_y < H_y + f·(P − H)/W = 0. Deciding the toe's line translates the scene
  // onto an irrational point of it: the push's point then is irrational (AppliedForce::p_root).
  Scene s = sole({Root(0), Root(0)}, 1);
  add_force(s, q("1/10"), 0, 0, q("1/2"));
  const st::EquilibriumRegion& R0 = st::equilibrium_region(s);
  REQUIRE(R0.kind == st::EquilibriumRegion::Kind::Strip);
  const Root x_toe = Root(q("-1/20")) + sqrt5 * q("21/50");
  CHECK(*R0.lo() == Root(q("-1/20")));
  CHECK(*R0.hi() == x_toe);
  const st::Scene t = st::translated_scene(s, R0.point_on_bound_root(x_toe));
  REQUIRE(t.applied[0].has_root_point());  // the translate's push point is irrational
  const st::StabilityRegion r = st::stability_region(s);
  CHECK(r.complete);
  CHECK_FALSE(noted(r, "holds no rational CG"));
  REQUIRE(r.pieces.size() == 3);
  const RootPoint X{x_toe, sqrt5 * q("4/25")};  // the toe line's critical point (closed form above)
  check_half_line_below(line_piece_at(r, x_toe), X);
  const StabilityPiece* heel = line_piece_at(r, Root(q("-1/20")));
  REQUIRE(heel);
  CHECK(heel->kind == Kind::HalfLine);
  CHECK(same(st::piece_to(*heel), RootPoint{Root(q("-1/20")), Root(0)}));
  CHECK_FALSE(heel->to_closed);
  CHECK(r.pieces[1].kind == Kind::Band);
  // the exact verdicts on the toe's line: stable below X; between X and T_y (stable without the push) not
  const Root Ty = sqrt5 / FT(5);
  CHECK(st::stability_at_root(s, {x_toe, X.y - Root(q("1/100"))}).stability == Stability::Stable);
  CHECK(st::stability_at_root(s, {x_toe, (X.y + Ty) / FT(2)}).stability != Stability::Stable);
  CHECK(st::stability_at_root(s, {x_toe, X.y}).stability != Stability::Stable);
  // the verdict map on it: stable, then the root X, then not stable
  const st::VerdictMap::Line* toe = nullptr;
  for (const auto& l : r.verdicts.lines) {
    if (l.s_root && *l.s_root == x_toe) toe = &l;
  }
  REQUIRE(toe);
  REQUIRE(toe->elements.size() == 3);
  CHECK(toe->elements[0] == std::optional<Stability>(Stability::Stable));
  REQUIRE(toe->elements[2]);
  CHECK(*toe->elements[2] != Stability::Stable);
}

TEST_CASE("irrational lines: the flat soles on the incline, and the wide box certified", "[stability]") {
  // examples/curves/flat_soles_incline_half.json: feet of length 0.24 at x = ±1/4 on the incline of slope
  // 1/2: heel and toe at x = ±1/4 ± 6/125·√5. The inner pair x = ±(1/4 − 6/125·√5) are first-order
  // breakpoints inside the strip; they were left out (certify exit 1 on the box −0.2 ≤ x ≤ 0.2,
  // 0.9 ≤ y ≤ 1.1). Decided now: the long-double oracle (tests/tools/oracle_lines.cpp) calls the box's chord
  // on both lines stable at y = 0.9, 1, 1.1, and the bands either side are stable at rational CGs, so the box
  // is certified (exit status 0 of `poise certify`).
  const Scene s =
      poise::io::read_scene_file(std::string(POISE_SOURCE_DIR) + "/examples/curves/flat_soles_incline_half.json").scene;
  const st::StabilityRegion r = st::stability_region(s);
  CHECK(r.complete);
  CHECK_FALSE(noted(r, "holds no rational CG"));
  const Root xi = Root(FT(1) / FT(4)) - sqrt5 * FT(6) / FT(125);
  std::size_t inner = 0;
  for (const auto& l : r.verdicts.lines) {
    if (l.s_root && (*l.s_root == xi * s.weight() || *l.s_root == -xi * s.weight())) {
      ++inner;
      for (const auto& e : l.elements) CHECK(e.has_value());  // decided
    }
  }
  CHECK(inner == 2);
  const st::Certificate wide = st::certify(s, r, st::CgBox{q("-0.2"), q("0.9"), q("0.2"), q("1.1")});
  INFO(wide.explanation);
  CHECK(wide.certified);
  const st::Certificate narrow = st::certify(s, r, st::CgBox{q("-0.1"), q("0.9"), q("0.1"), q("1.1")});
  CHECK(narrow.certified);
}

TEST_CASE("irrational lines: a strip end held by one saturated corner is critical below it", "[stability]") {
  // c1 on the ground of normal (1, 1) (μ = 1: its cone edges (2, 0) and (0, 2)), a sole c2-c3 on the incline
  // (2, 1)/√5 (μ = 1: edges (1, 3), (−3, 1)). About C1 every edge of c2 and c3 has a positive moment (the
  // smallest, c2's (−3, 1): Δx + 3Δy = 3/2 − √2/4 − √5/2 ≈ 0.028 > 0), so on the strip end x = C1_x only c1
  // carries the load, vertically: on its cone edge (0, 2), so at most critical (scene-format.md). The pivot
  // about c1 then raises a CG below C1 (critical) and lowers one above it (unstable) (closed form above).
  // This is the case where the long-double oracle's saturation test is below its LP's resolution
  // (tests/tools/oracle_lines.cpp: its band on strip ends).
  const Root r2 = sqrt_root(FT(2));
  Scene s = unit_weight_scene();
  add(s, corner_at({Root(FT(-7) / FT(4)) - r2 / FT(8), r2 / FT(8)}, 1, 1, 1));
  add(s, corner_at({Root(FT(1) / FT(2)) - sqrt5 / FT(5), Root(FT(-1) / FT(4)) - sqrt5 / FT(10)}, -1, 2, 1));
  add(s, corner_at({Root(FT(1) / FT(2)), Root(FT(-1) / FT(4))}, -1, 2, 1));
  CHECK(Root(FT(3) / FT(2)) - r2 / FT(4) - sqrt5 / FT(2) > Root(0));
  const RootPoint C1 = *s.contacts[0].p_root;
  const st::StabilityRegion r = st::stability_region(s);
  REQUIRE(r.equilibrium.lo());
  CHECK(*r.equilibrium.lo() == C1.x);
  const st::VerdictMap::Line& l = r.verdicts.lines.front();
  REQUIRE(l.s_root);
  CHECK(*l.s_root == C1.x);
  REQUIRE(l.elements.size() == 3);
  CHECK(l.elements[0] == std::optional<Stability>(Stability::Critical));
  CHECK(l.elements[2] == std::optional<Stability>(Stability::Unstable));
  CHECK(st::stability_at_root(s, {C1.x, C1.y - Root(FT(1) / FT(10))}).equilibrium.friction_saturated);
  CHECK(line_piece_at(r, C1.x) == nullptr);  // nothing stable on it
}
