// The dynamic criterion on algebraic scenes. (1) Irrational curvature terms (σ in Q(√5), rational contact
// points): the dynamic stability region and the dynamic box region against the exact point verdict
// stability_at(Criterion::Dynamic) at rational CGs in every band, either side of every algebraic bound, and in
// every certified box. (2) Irrational contact points (Contact::p_root): a flat sole on the incline of
// direction (2, 1), whose toe lies in Q(√5), against closed forms derived in the comments; every witness
// re-checked exactly in the field (Newton–Euler, force directions, contact accelerations); the field path
// forced on rational scenes against the rational path; the field simplex against the rational one. The
// independent oracle on random algebraic scenes is tests/tools/dynamic_oracle.cpp.
#include <catch2/catch.hpp>

#include <random>

#include "poise/core/check.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/stability/dynamic_region.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/field_simplex.hpp"
#include "poise/stability/stability_region.hpp"
#include "poise/stability/translated_scene.hpp"
#include "dynamic_algebraic_witness.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::geom::Root;
using poise::geom::RootPoint;
using poise::geom::rational_between;
namespace st = poise::stability;
using CS = st::ContactStart;
using st::Stability;

namespace {

const Root r5 = poise::geom::sqrt_root(FT(5));
const Root eps = Root(FT(1) / FT(1000));

// rationals within 1/1000 on either side of x, and x itself when rational
std::vector<FT> around(const Root& x) {
  const std::optional<FT> r = poise::geom::rational_value(x);
  return r ? std::vector<FT>{rational_between(x - eps, x), *r, rational_between(x, x + eps)}
           : std::vector<FT>{rational_between(x - eps, x), rational_between(x, x + eps)};
}

// --- (1) irrational σ ---

// a disc of radius 1 (body arc) resting at the origin on a slope of normal (1, 2) (|n| = √5), μ = 1
Scene disc_on_slope() { return one(point_contact(0, 0, 1, 2, 1, Curve::arc(1), Curve::line())); }

// the disc on the slope and a second disc of radius 1/2 on flat ground at x = 2
Scene two_discs() {
  return two(point_contact(0, 0, 1, 2, 1, Curve::arc(1), Curve::line()),
             point_contact(2, 0, 0, 1, 1, Curve::arc(q("1/2")), Curve::line()));
}

Stability dyn(const Scene& s, const st::EquilibriumRegion& R, const Point2& G) {
  return st::stability_at(s, R, G, st::Criterion::Dynamic).stability;
}

// --- (2) irrational contact points ---

// a contact at an exact point; p_WC deliberately far off (never used for a certified number: a result that
// read it would differ from the closed forms below)
Contact root_contact(const RootPoint& p, const FT& nx, const FT& ny, const FT& mu) {
  Contact c = point_contact(100, -100, nx, ny, mu);
  c.p_root = p;
  return c;
}

// A flat sole of length L on the incline of direction d = (2, 1), |d| = √5: heel H = (0, 0), toe
// T = L d/√5 = (2L√5/5, L√5/5), normal n = (−1, 2) into the body, friction μ at both corners.
Scene incline_sole(const FT& L, const FT& mu) {
  const RootPoint H{Root(0), Root(0)}, T{r5 * (FT(2) * L / FT(5)), r5 * (L / FT(5))};
  return two(root_contact(H, -1, 2, mu), root_contact(T, -1, 2, mu));
}

// the same scene with every contact point given as an exact (rational) p_root: forces the field path
Scene forced_field(Scene s) {
  for (Contact& c : s.contacts) {
    c.p_root = c.point_root();
  }
  return s;
}

std::vector<std::vector<int>> keys(const std::vector<st::MotionStart>& v) {
  std::vector<std::vector<int>> out;
  for (const auto& m : v) {
    std::vector<int> k;
    for (CS c : m.contacts) k.push_back(static_cast<int>(c));
    out.push_back(k);
  }
  return out;
}

// a unit-weight scene of n_lo..n_hi point contacts at random rational points, normals and μ
Scene random_contacts(std::mt19937_64& rng, int n_lo, int n_hi) {
  std::uniform_int_distribution<int> crd(-8, 8), nsel(0, 5), musel(0, 3), ncon(n_lo, n_hi);
  const int nx[6] = {0, 1, -1, 3, -3, 1}, ny[6] = {1, 2, 2, 4, 4, 0};
  const FT mus[4] = {FT(0), q("1/4"), q("1/2"), FT(1)};
  Scene s = unit_weight_scene();
  const int n = ncon(rng);
  for (int i = 0; i < n; ++i) {
    const int j = nsel(rng);
    add(s, point_contact(FT(crd(rng)) / 4, FT(crd(rng)) / 8, nx[j], ny[j], mus[musel(rng)]));
  }
  return s;
}

// every start of cs realizable on s at G iff on f (the same scene on the field path), f's witnesses valid
void compare_starts(const Scene& s, const Scene& f, const Point2& G, const st::InertiaModel& inertia,
                    const std::vector<st::MotionStart>& cs, int& realizable, int& compared) {
  for (const auto& m : cs) {
    const auto a = st::realize_start(s, G, inertia, m), b = st::realize_start(f, G, inertia, m);
    CHECK(a.has_value() == b.has_value());
    if (b) {
      require_valid_witness(f, G, *b);
      ++realizable;
    }
    ++compared;
  }
}

}  // namespace

TEST_CASE("field simplex: the same status and optimum as the rational simplex on random LPs", "[stability][dynamic]") {
  // second algorithm: exact_simplex (fraction-free integer tableau) on the same rational LPs
  std::mt19937_64 rng(4242);
  std::uniform_int_distribution<int> coef(-4, 4), nvar(1, 5), nrow(1, 6), rel(0, 2);
  int optimal = 0, infeasible = 0, unbounded = 0;
  for (int k = 0; k < 400; ++k) {
    const std::size_t n = static_cast<std::size_t>(nvar(rng)), m = static_cast<std::size_t>(nrow(rng));
    std::vector<st::SimplexRow> rows;
    std::vector<st::FieldRow<FT>> frows;
    for (std::size_t i = 0; i < m; ++i) {
      st::SimplexRow r;
      st::FieldRow<FT> f;
      for (std::size_t j = 0; j < n; ++j) {
        const int a = coef(rng);
        r.a.push_back(a);
        f.a.push_back(FT(a));
      }
      r.rel = f.rel = static_cast<st::SimplexRow::Rel>(rel(rng));
      const int b = coef(rng);
      r.b = b;
      f.b = FT(b);
      rows.push_back(r);
      frows.push_back(f);
    }
    std::vector<FT::ET> c;
    std::vector<FT> fc;
    for (std::size_t j = 0; j < n; ++j) {
      const int a = coef(rng);
      c.push_back(a);
      fc.push_back(FT(a));
    }
    const st::SimplexSolution e = st::simplex_maximize(n, rows, c);
    const st::FieldSolution<FT> f = st::field_simplex_maximize(n, frows, fc);
    REQUIRE(static_cast<int>(e.status) == static_cast<int>(f.status));
    if (e.status == st::SimplexSolution::Status::Optimal) {
      CHECK(FT(e.value) == f.value);
      for (std::size_t i = 0; i < m; ++i) {  // the field solution is feasible
        FT lhs(0);
        for (std::size_t j = 0; j < n; ++j) lhs += frows[i].a[j] * f.x[j];
        const auto R = frows[i].rel;
        CHECK((R == st::SimplexRow::Rel::Eq ? lhs == frows[i].b
               : R == st::SimplexRow::Rel::Ge ? lhs >= frows[i].b
                                              : lhs <= frows[i].b));
      }
      for (const FT& x : f.x) CHECK(x >= FT(0));
    }
    optimal += e.status == st::SimplexSolution::Status::Optimal;
    infeasible += e.status == st::SimplexSolution::Status::Infeasible;
    unbounded += e.status == st::SimplexSolution::Status::Unbounded;
  }
  CHECK(optimal > 40);
  CHECK(infeasible > 40);
  CHECK(unbounded > 20);
}

TEST_CASE("dynamic region in Q(sqrt 5): the disc on a slope, the half-line below 2 sqrt(5)/5", "[stability][dynamic]") {
  // By hand: at G = (0, h) gravity passes through the contact, so its moment about the rolling pole is zero
  // and no start from rest is realizable (a_G = 0, α = 0 is rest itself; no slip: tan θ = 1/2 < μ = 1). The
  // dynamic verdict is then the second-order test of rolling, held by the one contact: V̈/W = 2/√5 − h, stable
  // iff h < 2√5/5 (the positive root of y² = 4/5), the end open. Off x = 0 there is no equilibrium.
  const Scene s = disc_on_slope();
  const st::StabilityRegion r = st::stability_region(s, st::Criterion::Dynamic);
  for (const std::string& n : r.notes) {
    CHECK(n.find("not computed") == std::string::npos);
  }
  REQUIRE(r.pieces.size() == 1);
  const st::StabilityPiece& p = r.pieces[0];
  CHECK(p.kind == st::StabilityPiece::Kind::HalfLine);
  CHECK_FALSE(st::piece_from(p));
  REQUIRE(p.to_root);
  CHECK(p.to_root->x == Root(0));
  CHECK(p.to_root->y * p.to_root->y == Root(FT(4) / FT(5)));
  CHECK(CGAL::is_positive(p.to_root->y));
  CHECK_FALSE(p.to_closed);
  const Root end = r5 * FT(2) / FT(5);
  for (const FT& h : {FT(-3), FT(0), FT(1) / FT(2), rational_between(end - eps, end),
                      rational_between(end - Root(FT(1) / FT(1000000000)), end), rational_between(end, end + eps),
                      FT(1), FT(5)}) {
    const Point2 G(0, h);
    const bool below = Root(h) < end;
    CHECK(st::contains(r, G) == below);
    CHECK((dyn(s, r.equilibrium, G) == Stability::Stable) == below);
  }
  CHECK_FALSE(st::contains(r, Point2(q("1/100"), 0)));
  CHECK(dyn(s, r.equilibrium, Point2(q("1/100"), 0)) == Stability::None);
}

TEST_CASE("dynamic region in Q(sqrt 5): two discs, band verdicts against stability_at", "[stability][dynamic]") {
  const Scene s = two_discs();
  const st::StabilityRegion r = st::stability_region(s, st::Criterion::Dynamic);
  const st::EquilibriumRegion& R = r.equilibrium;
  REQUIRE(r.verdicts.algebraic);
  for (const std::string& n : r.notes) {
    CHECK(n.find("not computed") == std::string::npos);
  }
  const auto& lines = r.verdicts.lines;
  REQUIRE(r.verdicts.bands.size() == lines.size() + 1);
  const Vector2 up = -R.L_W;
  std::vector<Root> s_of;
  for (const auto& l : lines) s_of.push_back(l.s_root ? *l.s_root : Root(l.s));
  // CGs in every band: rationals within 1/1000 of both of its ends (rational_between) and in the middle,
  // at heights the region does not sample
  std::size_t checked = 0;
  for (std::size_t i = 0; i <= lines.size(); ++i) {
    if (!r.verdicts.bands[i]) continue;  // reported as varying
    std::vector<FT> across;
    if (i > 0) across.push_back(rational_between(s_of[i - 1], s_of[i - 1] + eps));
    if (i < lines.size()) across.push_back(rational_between(s_of[i] - eps, s_of[i]));
    if (i > 0 && i < lines.size()) across.push_back(rational_between(s_of[i - 1], s_of[i]));
    if (i == 0) across.push_back(rational_between(s_of[0] - Root(3), s_of[0] - Root(2)));
    if (i == lines.size()) across.push_back(rational_between(s_of[i - 1] + Root(2), s_of[i - 1] + Root(3)));
    for (const FT& sv : across) {
      for (const FT& tau : {q("-13/4"), q("-1/8"), q("5/8"), q("9/4"), q("11")}) {
        const Point2 G = R.point_on_bound(sv) + tau * up;
        INFO("band " << i << ", G = (" << G << ")");
        CHECK(to_string(dyn(s, R, G)) == to_string(*r.verdicts.bands[i]));
        CHECK(st::contains(r, G) == (*r.verdicts.bands[i] == Stability::Stable));
        ++checked;
      }
    }
  }
  CHECK(checked >= 20);
  // on the lines: a rational line's elements at its roots' neighbours
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& l = lines[i];
    if (!poise::geom::rational_value(s_of[i])) continue;
    const Point2 P = R.point_on_bound(l.s);
    for (const Root& root : l.roots_root) {
      for (const FT& t : around(root)) {
        const Point2 G = P + t * up;
        const Stability v = dyn(s, R, G);
        CHECK(st::contains(r, G) == (v == Stability::Stable));
      }
    }
  }
  CHECK_FALSE(r.pieces.empty());
}

TEST_CASE("dynamic box region in Q(sqrt 5): certified boxes against stability_at", "[stability][dynamic]") {
  const Scene s = two_discs();
  const st::StabilityRegion region = st::stability_region(s, st::Criterion::Dynamic);
  const st::CgRect window{FT(-1), FT(-1), FT(3), FT(3)};
  const st::DynamicRegion r = st::dynamic_region(s, region, window, 3);
  REQUIRE_FALSE(r.stable.empty());
  REQUIRE_FALSE(r.not_stable.empty());
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<long> u(0, 89);
  const st::EquilibriumRegion& R = region.equilibrium;
  auto pts = [&](const st::CgRect& b) {
    std::vector<Point2> out{Point2(b.x_lo, b.y_lo), Point2(b.x_hi, b.y_hi), Point2(b.x_lo, b.y_hi),
                            Point2(b.x_hi, b.y_lo), Point2((b.x_lo + b.x_hi) / 2, (b.y_lo + b.y_hi) / 2)};
    for (int k = 0; k < 3; ++k) {
      out.emplace_back(b.x_lo + (b.x_hi - b.x_lo) * FT(u(rng)) / FT(89), b.y_lo + (b.y_hi - b.y_lo) * FT(u(rng)) / FT(89));
    }
    return out;
  };
  for (const auto& b : r.stable) {
    for (const Point2& G : pts(b.box)) {
      INFO("stable box, G = (" << G << ")");
      CHECK(dyn(s, R, G) == Stability::Stable);
    }
  }
  for (const auto& b : r.not_stable) {
    for (const Point2& G : pts(b.box)) {
      INFO("not-stable box (" << b.reason << "), G = (" << G << ")");
      CHECK(dyn(s, R, G) != Stability::Stable);
    }
  }
  // a band line at an irrational s: no box meeting it is certified inside a band (it is split down to the
  // undecided band). The line x = √5/3 ≈ 0.745 (s = L × G = x_G here) is added to the map by hand; the bands
  // on both sides keep their verdicts, so the certified boxes must stay valid as well
  REQUIRE(R.L_W == Vector2(0, -1));
  st::StabilityRegion cut = region;
  const Root x_line = r5 / FT(3);
  st::VerdictMap::Line l;
  l.s_root = x_line;
  l.elements.push_back(std::nullopt);
  auto& ls = cut.verdicts.lines;
  std::size_t at = 0;
  while (at < ls.size() && (ls[at].s_root ? *ls[at].s_root : Root(ls[at].s)) < x_line) ++at;
  ls.insert(ls.begin() + static_cast<std::ptrdiff_t>(at), l);
  cut.verdicts.bands.insert(cut.verdicts.bands.begin() + static_cast<std::ptrdiff_t>(at), cut.verdicts.bands[at]);
  const st::DynamicRegion rc = st::dynamic_region(s, cut, window, 3);
  auto meets = [&](const st::CgRect& b) { return Root(b.x_lo) <= x_line && x_line <= Root(b.x_hi); };
  std::size_t undecided_on_line = 0;
  for (const auto& b : rc.stable) CHECK_FALSE(meets(b.box));
  for (const auto& b : rc.not_stable) {
    if (b.reason.rfind("band verdict", 0) == 0) CHECK_FALSE(meets(b.box));
  }
  for (const auto& b : rc.undecided) undecided_on_line += meets(b);
  CHECK(undecided_on_line >= 2);
  CHECK(rc.stable.size() + rc.not_stable.size() > 0);
}

TEST_CASE("dynamic realizability on Q(sqrt 5) points: a flat sole on the incline (2, 1), closed forms",
          "[stability][dynamic]") {
  // By hand (unknown inertia, μ = 1 > tan θ = 1/2). Tipping about the toe T (T sticks, H lifts) from rest:
  // moments about T give I_T α = (G − T) × (0, −W) = −W (G_x − T_x) with I_T = I_G + m|G − T|² > 0, and the
  // heel's normal acceleration is a_H·n = α k×(H − T)·n = −√5 L α, positive iff α < 0 iff G_x > T_x. The
  // toe's force m a_G + (0, W) tends to (0, W) as I_G → ∞, strictly inside the cone (angle θ to n, tan θ =
  // 1/2 < μ), so some inertia realizes it: realizable iff G_x > T_x = 2L√5/5 (irrational). Likewise tipping
  // about the heel: iff G_x < H_x = 0.
  const FT L(1);
  const Scene s = incline_sole(L, FT(1));
  const Root Tx = r5 * FT(2) / FT(5);
  const st::MotionStart toe{{CS::Separates, CS::Sticks}}, heel{{CS::Sticks, CS::Separates}};
  const st::InertiaModel any{};
  for (const Root& gap : {Root(FT(1) / FT(1000)), Root(q("1/1000000000000")), Root(FT(1) / FT(2))}) {
    for (const FT& y : {q("1/2"), q("2"), q("-1")}) {
      const Point2 right(rational_between(Tx, Tx + gap), y), left(rational_between(Tx - gap, Tx), y);
      INFO("G_x - T_x within " << poise::geom::to_decimal_string(gap) << ", G_y = " << y);
      const std::optional<st::DynamicStart> a = st::realize_start(s, right, any, toe);
      REQUIRE(a);
      require_valid_witness(s, right, *a);
      CHECK(a->name == "pivoting about c2, lifting c1");
      CHECK_FALSE(st::realize_start(s, left, any, toe));
      // the heel: H_x = 0
      CHECK_FALSE(st::realize_start(s, right, any, heel));
      const Point2 behind(-rational_between(Root(0), gap), y);
      const std::optional<st::DynamicStart> b = st::realize_start(s, behind, any, heel);
      REQUIRE(b);
      require_valid_witness(s, behind, *b);
      // the FT witness fields are not filled on such scenes (exact ones instead)
      CHECK(a->I_G == FT(0));
      CHECK(a->inertia() == *a->I_G_root);
    }
  }
  // every realizable start at a CG beyond the toe is a valid exact witness, and the toe pivot is among them
  const Point2 G(rational_between(Tx, Tx + eps), q("1/3"));
  const auto starts = st::realizable_starts(s, G, any);
  bool has_toe = false;
  for (const auto& d : starts) {
    require_valid_witness(s, G, d);
    has_toe = has_toe || d.start.contacts == toe.contacts;
  }
  CHECK(has_toe);
  // the candidate starts do not depend on the points' field: the same patterns as the rational incline of
  // direction (4, 3) (|d| = 5), which has the same structure (two corners on one line, one normal)
  const Scene rational = two(point_contact(0, 0, -3, 4, 1), point_contact(4, 3, -3, 4, 1));
  CHECK(keys(st::candidate_starts(s)) == keys(st::candidate_starts(rational)));
  CHECK(st::candidate_starts(s).size() <= st::max_candidate_starts(2, 2));
}

TEST_CASE("dynamic realizability on Q(sqrt 5) points: box certificates either side of the toe", "[stability][dynamic]") {
  // the closed form above: the toe pivot is realizable exactly for G_x > T_x = 2√5/5 ≈ 0.8944
  const Scene s = incline_sole(FT(1), FT(1));
  const st::MotionStart toe{{CS::Separates, CS::Sticks}};
  const st::InertiaModel any{};
  // sound: never the wrong certificate, on boxes left of, across and right of the toe's vertical
  auto box = [](const char* x0, const char* x1) { return st::CgRect{q(x0), q("1/2"), q(x1), q("3/4")}; };
  int nowhere = 0, everywhere = 0;
  for (const st::CgRect& b : {box("1/2", "7/10")}) {
    CHECK(st::start_on_box(s, b, any, toe, true) != st::BoxStarts::RealizableEverywhere);
    nowhere += st::start_on_box(s, b, any, toe, false) == st::BoxStarts::Nowhere;
  }
  const st::CgRect across = box("8/10", "1");
  CHECK(st::start_on_box(s, across, any, toe, false) != st::BoxStarts::Nowhere);
  for (const st::CgRect& b : {box("1", "6/5")}) {
    CHECK(st::start_on_box(s, b, any, toe, false) != st::BoxStarts::Nowhere);
    everywhere += st::start_on_box(s, b, any, toe, true) == st::BoxStarts::RealizableEverywhere;
  }
  // and found (sound, not complete: not necessarily on every box)
  CHECK(nowhere >= 1);
  CHECK(everywhere >= 1);
}

TEST_CASE("dynamic realizability: the field path forced on rational scenes equals the rational path",
          "[stability][dynamic]") {
  // second route: the same scene with p_root set to its own rational points runs every LP over geom::Root
  // (field_simplex) instead of the fraction-free rational simplex; realizability per pattern, the candidate
  // list and the box certificates are properties of the LPs, so they must agree exactly
  std::mt19937_64 rng(777);
  std::uniform_int_distribution<int> crd(-8, 8);
  int realizable = 0, compared = 0, boxes = 0;
  for (int k = 0; k < 7; ++k) {
    Scene s = random_contacts(rng, 2, 3);
    if (k % 2 == 0) s.inertia = q("3/7");
    const Scene f = forced_field(s);
    REQUIRE(f.has_root_points());
    const auto cs = st::candidate_starts(s);
    REQUIRE(keys(cs) == keys(st::candidate_starts(f)));
    const st::InertiaModel inertia = st::inertia_of(s);
    const Point2 G(FT(crd(rng)) / 5, FT(crd(rng) + 9) / 5);
    compare_starts(s, f, G, inertia, cs, realizable, compared);
    const st::CgRect box{G.x(), G.y(), G.x() + q("1/4"), G.y() + q("1/4")};
    for (std::size_t m = 0; m < cs.size() && m < 2; ++m) {
      for (bool t : {false, true}) {
        CHECK(st::start_on_box(s, box, inertia, cs[m], t) == st::start_on_box(f, box, inertia, cs[m], t));
        ++boxes;
      }
    }
    CHECK(st::realizable_starts(s, G, inertia).size() == st::realizable_starts(f, G, inertia).size());
  }
  CHECK(realizable > 3);
  CHECK(compared > 35);
  CHECK(boxes >= 28);
}

TEST_CASE("dynamic realizability: forces at irrational fixed points (translated scenes)", "[stability][dynamic]") {
  // random rational scenes with one or two forces at fixed rational points. Route 1 (rational scene, fraction-
  // free simplex): the same scene with each force point slid along its line of action by an irrational
  // λ f (p_root = P + λ f, λ = √2/3) has the same wrench (P + λ f − G) × f = (P − G) × f, so the same starts
  // from rest exactly, though its τ is summed in the field. Route 2: the scene translated by −(√2/7, √3/5)
  // (irrational contact and force points) at the CG G − (√2/7, √3/5) is the scene at G: stability_at_root with
  // the dynamic criterion equals the rational stability_at. Every algebraic witness is re-checked exactly
  // (require_valid_witness: Newton–Euler with the forces at their exact points).
  std::mt19937_64 rng(1107);
  std::uniform_int_distribution<int> crd(-8, 8), fsel(-3, 3);
  const Root lambda = poise::geom::sqrt_root(FT(2)) / FT(3);
  const RootPoint P{poise::geom::sqrt_root(FT(2)) / FT(7), poise::geom::sqrt_root(FT(3)) / FT(5)};
  int realizable = 0, compared = 0, verdicts = 0;
  for (int k = 0; k < 10; ++k) {
    Scene s = random_contacts(rng, 1, 3);
    for (int i = 0; i < 1 + k % 2; ++i) {
      add_force(s, FT(fsel(rng)) / 10, FT(fsel(rng)) / 10, FT(crd(rng)) / 4, FT(crd(rng) + 8) / 4);
    }
    if (k % 2 == 0) s.inertia = q("3/7");
    Scene slid = s;
    for (st::AppliedForce& a : slid.applied) {
      a.p_root = RootPoint{Root(a.p_WP.x()) + lambda * a.f_W.x(), Root(a.p_WP.y()) + lambda * a.f_W.y()};
    }
    REQUIRE(slid.has_root_points());
    const st::InertiaModel inertia = st::inertia_of(s);
    const auto cs = st::candidate_starts(s);
    REQUIRE(keys(cs) == keys(st::candidate_starts(slid)));
    for (int g = 0; g < 2; ++g) {
      const Point2 G(FT(crd(rng)) / 5, FT(crd(rng) + 9) / 5);
      compare_starts(s, slid, G, inertia, cs, realizable, compared);
      const st::StabilityVerdict v = st::stability_at(s, st::equilibrium_region(s), G, st::Criterion::Dynamic);
      const Scene t = st::translated_scene(s, P);
      REQUIRE(t.has_root_points());
      const st::StabilityVerdict u = st::stability_at_root(t, RootPoint{Root(G.x()) - P.x, Root(G.y()) - P.y},
                                                           st::Criterion::Dynamic);
      CHECK(u.stability == v.stability);
      // t at the rational G (s at G + P): irrational force points at a CG off the origin, against s
      // translated onto G + P (translation invariance; both on the algebraic path)
      CHECK(st::stability_at(t, st::equilibrium_region(t), G, st::Criterion::Dynamic).stability ==
            st::stability_at_root(s, RootPoint{Root(G.x()) + P.x, Root(G.y()) + P.y}, st::Criterion::Dynamic)
                .stability);
      for (const st::DynamicStart& d : st::realizable_starts(t, G, inertia)) {
        require_valid_witness(t, G, d);
      }
      ++verdicts;
    }
  }
  CHECK(realizable > 3);
  CHECK(compared > 40);
  CHECK(verdicts == 20);
}
