#include "poise/stability/stability_at.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>
#include <type_traits>

#include "poise/core/check.hpp"
#include "poise/core/interrupt.hpp"
#include "poise/stability/dynamic_realizability.hpp"
#include "poise/stability/mode_enumeration.hpp"
#include "poise/stability/second_order.hpp"
#include "poise/stability/twist_model.hpp"
#include "poise/stability/lazy_number.hpp"

// The verdict assembly of the core routine (statics.md §4.5 generalised to the admissible motions of
// scene-format.md): every direction ξ of every persisting set (mode_enumeration.hpp) is classified by its
// first order V̇ = g·ξ (twist_model.hpp) and, where that vanishes, by its second order (second_order.hpp):
// the other contacts must not penetrate, r_j·ξ ≥ 0, and where r_j·ξ = 0, r_j·ζ ≥ ω² C·n + |n| a_req; the
// second-order value along ξ is min_ζ V̈ over these conditions, an exact LP in ζ ∈ ℝ³.

namespace poise::stability {

namespace {

using geom::cross;
using namespace detail;
using geom::Root;
// RT: the number type of the twist rows (FT, or Root on a scene with irrational contact points)
template <class RT>
using CtxT = TwistModelT<RT>;

template <class RT>
std::string ids_of(const CtxT<RT>& c, const std::vector<std::size_t>& idx) {
  std::string out;
  for (std::size_t i : idx) {
    out += (out.empty() ? "" : ", ") + c.scene.contacts[i].id;
  }
  return out;
}

std::string point_text(const Vec2T<FT>& p) {
  return "(" + geom::to_rational_string(p[0]) + ", " + geom::to_rational_string(p[1]) + ")";
}
std::string point_text(const Vec2T<Root>& p) {
  return "(" + geom::to_exact_string(p[0]) + ", " + geom::to_exact_string(p[1]) + ")";
}

template <class RT>
std::string mode_name(const CtxT<RT>& c, const Mask& S, const Vec3T<RT>& xi, const std::vector<std::size_t>& lifting) {
  std::vector<std::size_t> rolling, sliding;
  for (std::size_t i : S.ids) {
    (c.scene.contacts[i].is_frictionless() ? sliding : rolling).push_back(i);
  }
  std::string name;
  if (rolling.size() == 1) {
    const Contact& k = c.scene.contacts[rolling[0]];
    bool corner = k.body.is_corner() || k.ground.is_corner();
    name = (corner ? "pivot about " : "roll on ") + k.id;
    if (!sliding.empty()) {
      name += " sliding on " + ids_of(c, sliding);
    }
  } else if (!rolling.empty()) {
    name = "move keeping " + ids_of(c, rolling) + (sliding.empty() ? "" : ", " + ids_of(c, sliding));
  } else if (sliding.size() == 1) {
    const Contact& k = c.scene.contacts[sliding[0]];
    name = detail::is_zero(xi[2]) ? "slide on " + k.id : "rock on " + k.id + " about " + point_text(pole_xy(xi));
  } else if (sliding.size() == 2 && !detail::is_zero(xi[2])) {
    name = "four-bar " + c.scene.contacts[sliding[0]].id + "-" + c.scene.contacts[sliding[1]].id + " about " +
           point_text(pole_xy(xi));
  } else {
    name = (detail::is_zero(xi[2]) ? "slide on " : "move keeping ") + ids_of(c, sliding);
  }
  if (!lifting.empty()) {
    name += " lifting " + ids_of(c, lifting);
  }
  return name;
}


// --- evaluation of one direction ξ of mode S ---

// The ray ξ's side of the test: its components' enclosures (taken once per ray) and exact zeros.
struct RayBox {
  std::array<CGAL::Interval_nt<false>, 3> i;
  std::array<bool, 3> zero;
};
RayBox ray_box(const Vec3T<Root>& xi) {
  RayBox b;
  for (std::size_t k = 0; k < 3; ++k) {
    b.zero[k] = CGAL::is_zero(xi[k]);  // exact (canonical form)
    b.i[k] = b.zero[k] ? CGAL::Interval_nt<false>(0) : CGAL::Interval_nt<false>(geom::to_interval(xi[k]));
  }
  return b;
}
struct NoBox {};
NoBox ray_box(const Vec3&) { return {}; }

// the boxes of rows on the field (the twist rows do not depend on the CG: once per verdict); none on the
// rational path, whose sign_dot3 filters on the lazy numbers' own intervals
std::vector<NoBox> row_boxes(const std::vector<Vec3>&) { return {}; }
std::vector<RayBox> row_boxes(const std::vector<Vec3T<Root>>& rows) {
  std::vector<RayBox> out;
  out.reserve(rows.size());
  for (const Vec3T<Root>& r : rows) out.push_back(ray_box(r));
  return out;
}

// sign(a·b) for the ray tests: the rational rows keep twist_model's filter; on the field, the product of
// the components' double enclosures decides most rays without forming a value (a field product allocates
// its exact coefficients), the exact dot product only the rest (tight contacts: exact zeros)
CGAL::Sign ray_sign(const Vec3& a, NoBox, const Vec3& b, NoBox) { return sign_dot3(a, b); }
// the enclosures were taken in the default rounding mode (GMP, MPFR inside): only their products here
CGAL::Sign ray_sign(const Vec3T<Root>& a, const RayBox& ea, const Vec3T<Root>& b, const RayBox& eb) {
  using I = CGAL::Interval_nt<false>;
  bool any = false;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    I d(0);
    for (std::size_t k = 0; k < 3; ++k) {
      if (!ea.zero[k] && !eb.zero[k]) {
        d += ea.i[k] * eb.i[k];
        any = true;
      }
    }
    if (!any) return CGAL::ZERO;  // a zero factor in every product
    if (d.inf() > 0) return CGAL::POSITIVE;
    if (d.sup() < 0) return CGAL::NEGATIVE;
  }
  return sign_dot3(a, b);
}
template <class RT, class Box>
CGAL::Sign ray_sign(const Vec3T<RT>& a, const Vec3T<RT>& b, const Box& eb) {
  return ray_sign(a, ray_box(a), b, eb);
}
template <class RT>
CGAL::Sign ray_sign(const Vec3T<RT>& a, const Vec3T<RT>& b) {
  return ray_sign(a, ray_box(a), b, ray_box(b));
}

enum class RayKind { Inadmissible, RisesFirst, LowersFirst, RisesSecond, LowersSecond, FlatSecond, Undecided };

// NT: FT, or geom::Root on a scene with irrational curvature terms (second_order.hpp)
template <class NT>
struct RayResult {
  RayKind kind = RayKind::Inadmissible;
  NT value = NT(0);  // V̈ (second order) [N m/s²-ish]
  std::vector<std::size_t> lifting;
  std::vector<std::size_t> tight;  // the other contacts kept at first order (r_j·ξ = 0)
  std::string undecided_why;
};

// rn_box: row_boxes(c.rn)
template <class NT, class RT, class Box>
RayResult<NT> eval_ray_kinematic(const CtxT<RT>& c, const Mask& S, const Vec3T<RT>& xi, const std::vector<Box>& rn_box) {
  RayResult<NT> r;
  std::vector<std::size_t> tight;
  const Box box = ray_box(xi);
  for (std::size_t j = 0; j < c.n; ++j) {
    if (in(S, j)) {
      continue;
    }
    CGAL::Sign s;
    if constexpr (std::is_same_v<RT, Root>) {
      s = ray_sign(c.rn[j], rn_box[j], xi, box);
    } else {
      s = sign_dot3(c.rn[j], xi);
    }
    if (s == CGAL::NEGATIVE) {
      return r;  // penetrates at first order
    }
    if (s == CGAL::ZERO) {
      tight.push_back(j);
    } else {
      r.lifting.push_back(j);
    }
  }
  r.tight = tight;
  for (std::size_t i = 0; i < c.n; ++i) {
    if ((in(S, i) || std::find(tight.begin(), tight.end(), i) != tight.end()) &&
        c.curv[i] == ContactCurvature::Conforming) {
      CGAL::Sign e = ray_sign(c.g, xi, box);
      if (e == CGAL::POSITIVE) {
        r.kind = RayKind::RisesFirst;
        return r;
      }
      r.kind = RayKind::Undecided;
      r.undecided_why = "conforming contact " + c.scene.contacts[i].id +
                        " (equal curvatures): second order is inconclusive";
      return r;
    }
  }
  CGAL::Sign e = ray_sign(c.g, xi, box);
  if (e == CGAL::POSITIVE) {
    r.kind = RayKind::RisesFirst;
    return r;
  }
  LinSysT<NT, RT> sys = second_order_system<NT>(c, S, xi, tight);
  // a frictional contact that slips on its tangent at first order (v_C·t ≠ 0) may not persist: it must
  // separate at second order (strictly); one ζ per such contact with a strict gap suffices (their mean is
  // strict for all, by convexity)
  auto strictly_admissible_in = [&](const LinSysT<NT, RT>& sy) {
    for (std::size_t k = 0; k < tight.size(); ++k) {
      std::size_t j = tight[k];
      if (c.scene.contacts[j].is_frictionless() || ray_sign(c.rt[j], xi, box) == CGAL::ZERO) {
        continue;
      }
      LpResultT<NT> best = lp_min(sy, scale3(FT(-1), c.rn[j]));
      if (best.status == LpStatus::Infeasible) {
        return false;
      }
      if (best.status == LpStatus::Optimal && !(-best.value > sy.h[k])) {
        return false;
      }
    }
    return true;
  };
  auto strictly_admissible = [&]() { return strictly_admissible_in(sys); };
  if (e == CGAL::NEGATIVE) {
    r.kind = feasible(sys) && strictly_admissible() ? RayKind::LowersFirst : RayKind::Inadmissible;
    return r;
  }
  LpResultT<NT> lp = lp_min(sys, c.g);
  if (lp.status == LpStatus::Infeasible || !strictly_admissible()) {
    return r;
  }
  if (lp.status == LpStatus::Unbounded) {
    r.kind = RayKind::LowersSecond;
    return r;
  }
  r.value = lp.value + NT(xi[2] * xi[2] * c.c0);
  if (detail::is_zero(r.value)) {
    // V̈ = 0 only counts if it is attained with the slipping contacts strictly separating; otherwise every
    // admissible continuation has V̈ > 0
    LinSysT<NT, RT> opt = sys;
    opt.E.push_back(c.g);
    opt.e.push_back(lp.value);
    if (!strictly_admissible_in(opt)) {
      r.kind = RayKind::RisesSecond;
      return r;
    }
  }
  switch (CGAL::sign(r.value)) {
    case CGAL::POSITIVE: r.kind = RayKind::RisesSecond; break;
    case CGAL::NEGATIVE: r.kind = RayKind::LowersSecond; break;
    default: r.kind = RayKind::FlatSecond; break;
  }
  return r;
}

// whether the contacts kept along ξ (S and the tight ones that may persist) hold the body alone: an exact
// equilibrium of the sub-scene at the CG
template <class RT>
bool held_by_kept(const CtxT<RT>& c, const Mask& S, const Vec3T<RT>& xi, const std::vector<std::size_t>& tight) {
  Scene sub = c.scene;
  sub.contacts.clear();
  for (std::size_t i = 0; i < c.n; ++i) {
    bool kept = in(S, i);
    if (!kept && std::find(tight.begin(), tight.end(), i) != tight.end()) {
      kept = c.scene.contacts[i].is_frictionless() || ray_sign(c.rt[i], xi) == CGAL::ZERO;
    }
    if (kept) {
      sub.contacts.push_back(c.scene.contacts[i]);
    }
  }
  return equilibrium_at(sub, equilibrium_region(sub), c.G).equilibrium;
}

// Dynamic criterion: a direction lowering the CG at first order cannot start from rest (the caller has
// found no realizable start), and a first-order neutral direction along which a contact separates that
// every equilibrium needs loaded is not a motion either (at rest its force cannot vanish without an O(1)
// acceleration, which would be a realizable start): such directions are dropped before the second order
template <class NT, class RT, class Box>
RayResult<NT> eval_ray(const CtxT<RT>& c, const Mask& S, const Vec3T<RT>& xi, const std::vector<Box>& rn_box) {
  RayResult<NT> r = eval_ray_kinematic<NT>(c, S, xi, rn_box);
  if (!c.dynamic) {
    return r;
  }
  if (r.kind == RayKind::LowersFirst) {
    r.kind = RayKind::Inadmissible;
  } else if ((r.kind == RayKind::LowersSecond || r.kind == RayKind::FlatSecond || r.kind == RayKind::Undecided) &&
             !held_by_kept(c, S, xi, r.tight)) {
    r.kind = RayKind::Inadmissible;
  }
  return r;
}

// --- the verdict ---

struct Found {
  RayKind kind;
  std::string text;
  std::size_t mode;
};

int rank_of_kind(RayKind k) {
  switch (k) {
    case RayKind::LowersFirst: return 0;
    case RayKind::LowersSecond: return 1;
    case RayKind::Undecided: return 2;
    case RayKind::FlatSecond: return 3;
    default: return 9;
  }
}

template <class RT>
double generalized_min_eig_2x2(double a, double b, double cc, const Vec3T<RT>& u3, const Vec3T<RT>& w3) {
  // eigenvalues of M relative to the Gram matrix of the basis (u, w): det(M − λ Gm) = 0
  auto d = [](const Vec3T<RT>& x, const Vec3T<RT>& y) {
    return geom::to_double(x[0] * y[0] + x[1] * y[1] + x[2] * y[2]);
  };
  double g11 = d(u3, u3), g12 = d(u3, w3), g22 = d(w3, w3);
  double A = g11 * g22 - g12 * g12;
  double Bq = -(a * g22 + cc * g11 - 2 * b * g12);
  double C = a * cc - b * b;
  double disc = std::sqrt(std::max(0.0, Bq * Bq - 4 * A * C));
  return (-Bq - disc) / (2 * A);
}


// --- exact values in FT or geom::Root: the rational fields of the verdict, and their algebraic mirrors ---

template <class NT>
using P2 = std::array<NT, 2>;

void put(std::optional<Point2>& q, std::optional<geom::RootPoint>&, const P2<FT>& p) { q = Point2(p[0], p[1]); }
void put(std::optional<Point2>& q, std::optional<geom::RootPoint>& r, const P2<Root>& p) {
  r = geom::RootPoint{p[0], p[1]};
  std::optional<FT> x = geom::rational_value(p[0]), y = geom::rational_value(p[1]);
  if (x && y) {
    q = Point2(*x, *y);
  }
}
void put(std::optional<FT>& q, std::optional<Root>&, const FT& v) { q = v; }
void put(std::optional<FT>& q, std::optional<Root>& r, const Root& v) {
  r = v;
  if (std::optional<FT> x = geom::rational_value(v)) {
    q = *x;
  }
}
void put_sample(StabilityVerdict::SecondOrderSample& smp, const FT& v) { smp.value = v; }
void put_sample(StabilityVerdict::SecondOrderSample& smp, const Root& v) {
  smp.value_root = v;
  smp.value = geom::rational_value(v).value_or(FT(0));
}
void put_sample(StabilityVerdict::SecondOrderSample& smp, const std::array<FT, 3>& f) { smp.form = f; }
void put_sample(StabilityVerdict::SecondOrderSample& smp, const std::array<Root, 3>& f) {
  smp.form_root = f;
  for (std::size_t k = 0; k < 3; ++k) {
    smp.form[k] = geom::rational_value(f[k]).value_or(FT(0));
  }
}

std::optional<FT> rational_of(const FT& x) { return x; }
std::optional<FT> rational_of(const Root& x) { return geom::rational_value(x); }

// a rational a with A a² + 2B a + C < 0, given A > 0 and B² − AC > 0 (the form is negative on an open
// interval around −B/A): −B/A itself when rational, else bisection on rational brackets of it
FT negative_point(const FT& A, const FT& B, const FT&) { return -B / A; }
FT negative_point(const Root& A, const Root& B, const Root& C) {
  const Root t0 = -B / A;
  if (std::optional<FT> r = geom::rational_value(t0)) {
    return *r;
  }
  auto f = [&](const FT& t) { return A * (t * t) + B * (FT(2) * t) + C; };
  FT lo = geom::rational_between(t0 - Root(1), t0), hi = geom::rational_between(t0, t0 + Root(1));
  for (;;) {
    const FT mid = (lo + hi) / FT(2);
    if (CGAL::is_negative(f(mid))) {
      return mid;
    }
    (Root(mid) < t0 ? lo : hi) = mid;
  }
}

// the centre of curvature of the body at contact k (the critical member's pole), σ_m = 0 for a corner
P2<FT> body_centre(const CtxT<FT>&, const Contact& k, FT*) {
  FT sigma = k.body.is_arc() ? arc_sigma(k, k.body) : FT(0);
  Point2 A = k.p_WC + sigma * k.n_W;
  return {A.x(), A.y()};
}
P2<Root> body_centre(const CtxT<FT>& c, const Contact& k, Root*) {
  Root sigma = k.body.is_arc() ? geom::in_field(arc_sigma_root(k, k.body), c.field) : Root(0);
  return {sigma * k.n_W.x() + k.p_WC.x(), sigma * k.n_W.y() + k.p_WC.y()};
}
P2<Root> body_centre(const CtxT<Root>& c, const Contact& k, Root*) {  // the exact contact point and normal
  Root sigma = k.body.is_arc() ? geom::in_field(arc_sigma_root(k, k.body), c.field) : Root(0);
  const geom::RootPoint C = k.point_root(), n = k.normal_root();
  return {sigma * n.x + C.x, sigma * n.y + C.y};
}

// the key's pole (rational in the rational engine; in the field otherwise, rational coordinates in pole_W)
void put_pole(ModeKey& key, const Vec3& xi) { key.pole_W = pole_of(xi); }
void put_pole(ModeKey& key, const Vec3T<Root>& xi) {
  const P2<Root> O = pole_xy(xi);
  if (std::optional<FT> x = geom::rational_value(O[0]), y = geom::rational_value(O[1]); x && y) {
    key.pole_W = Point2(*x, *y);
  } else {
    key.pole_root = geom::RootPoint{O[0], O[1]};
  }
}


}  // namespace


bool operator==(const ModeKey& a, const ModeKey& b) {
  if (a.family != b.family || a.persisting != b.persisting || a.lifting != b.lifting || a.grazing != b.grazing ||
      a.pole_W.has_value() != b.pole_W.has_value()) {
    return false;
  }
  if (a.pole_root.has_value() != b.pole_root.has_value()) {
    return false;
  }
  return (!a.pole_W || *a.pole_W == *b.pole_W) &&
         (!a.pole_root || (a.pole_root->x == b.pole_root->x && a.pole_root->y == b.pole_root->y));
}

bool operator<(const ModeKey& a, const ModeKey& b) {
  auto head = [](const ModeKey& k) { return std::tie(k.family, k.persisting, k.lifting, k.grazing); };
  if (head(a) != head(b)) {
    return head(a) < head(b);
  }
  if (a.pole_W.has_value() != b.pole_W.has_value()) {
    return !a.pole_W.has_value();
  }
  if (a.pole_W) {
    return CGAL::compare_xy(*a.pole_W, *b.pole_W) == CGAL::SMALLER;
  }
  if (a.pole_root.has_value() != b.pole_root.has_value()) {
    return !a.pole_root.has_value();
  }
  if (!a.pole_root) {
    return false;
  }
  const CGAL::Comparison_result cx = geom::compare(a.pole_root->x, b.pole_root->x);
  return cx == CGAL::SMALLER || (cx == CGAL::EQUAL && geom::compare(a.pole_root->y, b.pole_root->y) == CGAL::SMALLER);
}

bool operator<(const StabilityVerdict::SampleKey& a, const StabilityVerdict::SampleKey& b) {
  return std::tie(a.persisting, a.direction, a.piece) < std::tie(b.persisting, b.direction, b.piece);
}

bool operator==(const StabilityVerdict::SampleKey& a, const StabilityVerdict::SampleKey& b) {
  return a.persisting == b.persisting && a.direction == b.direction && a.piece == b.piece;
}


std::string to_string(Stability s) {
  switch (s) {
    case Stability::Stable: return "stable";
    case Stability::Unstable: return "unstable";
    case Stability::Critical: return "critical";
    case Stability::None: return "none";
  }
  return "?";
}


StabilityVerdict stability_at(const Scene& scene, const Point2& p_WG) {
  return stability_at(scene, equilibrium_region(scene), p_WG);
}


StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG) {
  return stability_at(scene, region, p_WG, Criterion::Kinematic);
}


StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG,
                              Criterion criterion) {
  return stability_at(scene, region, p_WG, criterion, equilibrium_at(scene, region, p_WG));
}


StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG,
                              Criterion criterion, const EquilibriumVerdict& equilibrium) {
  VerdictContext ctx(scene);
  return stability_at(ctx, region, p_WG, criterion, equilibrium);
}


struct VerdictContext::Impl {
  // the rational engine, or (irrational contact points or normals) the algebraic one, allocated apart: a large Impl
  // makes every verdict's allocation a large one (malloc consolidation, +40% on two contacts)
  std::optional<detail::TwistModel> model;
  std::vector<detail::PersistingSet> sets;
  std::unique_ptr<detail::TwistModelRoot> model_root;
  std::vector<detail::PersistingSetT<geom::Root>> sets_root;
  explicit Impl(const Scene& s) {
    if (s.has_root_points() || s.has_root_normals()) {
      model_root = std::make_unique<detail::TwistModelRoot>(twist_model<geom::Root>(s, Point2(0, 0)));
      sets_root = persisting_sets(*model_root);
    } else {
      model.emplace(twist_model(s, Point2(0, 0)));
      sets = persisting_sets(*model);
    }
  }
};

VerdictContext::VerdictContext(const Scene& scene) : impl_(std::make_unique<Impl>(scene)) {}
VerdictContext::~VerdictContext() = default;
VerdictContext::VerdictContext(VerdictContext&&) noexcept = default;
VerdictContext& VerdictContext::operator=(VerdictContext&&) noexcept = default;


namespace {

template <class NT, class RT>
StabilityVerdict verdict(CtxT<RT>& cm, const std::vector<PersistingSetT<RT>>& sets, const EquilibriumRegion& region,
                         const Point2& p_WG, Criterion criterion, const EquilibriumVerdict& equilibrium) {
  using Vec3 = Vec3T<RT>;
  using Vec2 = Vec2T<RT>;
  using Piece = PieceT<RT>;
  using Ctx = CtxT<RT>;
  StabilityVerdict out;
  out.p_WG = p_WG;
  out.criterion = criterion;
  out.equilibrium = equilibrium;
  const bool dynamic = criterion == Criterion::Dynamic;
  set_cg(cm, p_WG);
  cm.dynamic = dynamic;
  const Ctx& c = cm;
  const auto rn_box = row_boxes(c.rn);
  const Scene& scene = c.scene;
  if (dynamic) {
    out.inertia_basis = scene.inertia ? "the scene's inertia I_G = " + geom::to_rational_string(*scene.inertia) +
                                            " kg m^2"
                                      : "every positive mass and rotational inertia";
  }
  if (!out.equilibrium.equilibrium) {
    out.stability = Stability::None;
    out.reason = out.equilibrium.reason;
    return out;
  }
  if (dynamic) {
    // a start from rest that admissible forces realize lowers the potential at first order
    std::vector<DynamicStart> starts = realizable_starts(scene, p_WG, inertia_of(scene), true);
    if (!starts.empty()) {
      out.stability = Stability::Unstable;
      out.reason = starts.front().name + " starts from rest (dynamically realizable for " +
                   (scene.inertia ? "the given inertia"
                                  : "I_G = " + geom::to_exact_string(starts.front().inertia()) + " kg m^2") +
                   ")";
      return out;
    }
  }
  if (c.quotient) {
    out.neutral.push_back(c.neutral_text);
  }

  // margins (statics.md §6.1): distance to the strip ends
  if (region.kind == EquilibriumRegion::Kind::Strip || region.kind == EquilibriumRegion::Kind::HalfPlane) {
    FT s = region.s_of(p_WG), L2 = region.L_W.squared_length();
    if (!region.s_lo_root && !region.s_hi_root) {
      for (const std::optional<FT>& b : {region.s_lo, region.s_hi}) {
        if (b) {
          FT d2 = (s - *b) * (s - *b) / L2;
          if (!out.strip_margin_squared || d2 < *out.strip_margin_squared) {
            out.strip_margin_squared = d2;
          }
        }
      }
    } else {
      // an irrational bound: the margin in the field (and rational when it is)
      std::optional<Root> m2;
      for (const std::optional<Root>& b : {region.lo(), region.hi()}) {
        if (b) {
          const Root d2 = (Root(s) - *b) * (Root(s) - *b) / L2;
          if (!m2 || d2 < *m2) {
            m2 = d2;
          }
        }
      }
      if (m2) {
        put(out.strip_margin_squared, out.strip_margin_squared_root, *m2);
      }
    }
  }

  std::vector<Found> found;
  std::optional<double> min_eig;
  auto consider = [&](RayKind k, const std::string& text, std::size_t mode) {
    if (rank_of_kind(k) < 9) {
      found.push_back({k, text, mode});
    }
  };
  const FT W = c.W;
  FT L2 = region.L_W.squared_length();
  FT Llen;
  const bool L_rational = geom::exact_sqrt(L2, Llen);

  // record a 1-D motion mode with its inflection circle; returns its index in out.modes
  std::optional<NT> slim;  // s_lim − s
  auto consider_slim = [&](const NT& d) {
    if (!slim || d < *slim) {
      slim = d;
    }
  };
  auto record_mode = [&](const Mask& S0, const Vec3& xi, const RayResult<NT>& rr) {
    // the contacts kept at first order along ξ belong to the motion's persisting set
    // (frictionless ones slide, frictional ones only if they roll; a frictional one slipping on its
    // tangent must separate at second order and is named as such)
    Mask S = S0;
    std::vector<std::size_t> slipping;
    for (std::size_t j : rr.tight) {
      if (c.scene.contacts[j].is_frictionless() || ray_sign(c.rt[j], xi) == CGAL::ZERO) {
        S.insert(j);
      } else {
        slipping.push_back(j);
      }
    }
    MotionMode m;
    m.key.persisting = S.ids;
    m.key.lifting = rr.lifting;
    m.key.grazing = slipping;
    if (!detail::is_zero(xi[2])) {
      put_pole(m.key, xi);
    }
    for (std::size_t k = 0; k < out.modes.size(); ++k) {
      if (out.modes[k].key == m.key) {
        return k;
      }
    }
    m.name = mode_name(c, S, xi, rr.lifting);
    if (!slipping.empty()) {
      m.name += " grazing " + ids_of(c, slipping);
    }
    m.persisting = S.ids;
    if (!detail::is_zero(xi[2])) {
      const P2<RT> O = pole_xy(xi);
      put(m.pole_W, m.pole_root, O);
      bool conf = false;
      for (std::size_t i : m.persisting) {
        conf = conf || c.curv[i] == ContactCurvature::Conforming;
      }
      if (!conf) {
        LinSysT<NT, RT> sys = second_order_system<NT>(c, S, xi, {});
        if (rank_of(sys.E) == 2) {
          auto z = solve_particular(sys.E, sys.e);
          if (z) {
            // a_O = a + α k×O − ω² O, J = a_O/ω²
            const RT w2 = xi[2] * xi[2], Ox = O[0], Oy = O[1];
            const NT Jx = ((*z)[0] - (*z)[2] * Oy - NT(w2 * Ox)) / w2;
            const NT Jy = ((*z)[1] + (*z)[2] * Ox - NT(w2 * Oy)) / w2;
            put(m.inflection_pole_W, m.inflection_pole_root, P2<NT>{Jx + Ox, Jy + Oy});
            const P2<NT> centre{Jx / FT(2) + Ox, Jy / FT(2) + Oy};
            const NT r2 = (Jx * Jx + Jy * Jy) / FT(4);
            std::optional<Point2> cr;
            std::optional<FT> r2r;
            std::optional<Root> r2root;
            put(cr, m.inflection_centre_root, centre);
            put(r2r, r2root, r2);
            if (c.field) {
              m.inflection_radius_squared_root = r2root ? *r2root : Root(r2r.value());
            }
            if (cr && r2r) {
              m.inflection_circle_W = geom::Circle2(*cr, *r2r);
            }
            if (detail::is_zero((RT(p_WG.x()) - Ox) * region.L_W.y() - (RT(p_WG.y()) - Oy) * region.L_W.x())) {
              const NT s = (Jx * region.L_W.x() + Jy * region.L_W.y()) / L2;
              put(m.J_g_W, m.J_g_root, P2<NT>{s * region.L_W.x() + Ox, s * region.L_W.y() + Oy});
            }
          }
        }
      }
    }
    out.modes.push_back(m);
    return out.modes.size() - 1;
  };

  using Dir = StabilityVerdict::SampleKey::Direction;
  for (const PersistingSetT<RT>& P : sets) [&] {
    check_interrupt();  // O(k^2) sets on k contacts
    const std::vector<Vec3>& B = P.B;
    if (B.empty()) {
      return;  // immobile in this mode
    }
    const Mask S(c.n, P.ids);
    auto key_of = [&](Dir d, std::size_t piece = 0) { return StabilityVerdict::SampleKey{S.ids, d, piece}; };
    auto handle_ray = [&](const Vec3& xi, const StabilityVerdict::SampleKey& key) {
      RayResult<NT> rr = eval_ray<NT>(c, S, xi, rn_box);
      if (rr.kind == RayKind::Inadmissible) {
        return;
      }
      std::size_t mi = record_mode(S, xi, rr);
      std::string name = out.modes[mi].name;
      switch (rr.kind) {
        case RayKind::LowersFirst: consider(rr.kind, name + " lowers the CG at first order", mi); break;
        case RayKind::LowersSecond: consider(rr.kind, name + " lowers the CG at second order", mi); break;
        case RayKind::FlatSecond:
          consider(rr.kind,
                   name + " leaves the CG unchanged at second order (the CG is on a stability boundary)", mi);
          break;
        case RayKind::Undecided: consider(rr.kind, name + ": " + rr.undecided_why, mi); break;
        default: break;
      }
      if (rr.kind == RayKind::RisesSecond || rr.kind == RayKind::LowersSecond || rr.kind == RayKind::FlatSecond) {
        StabilityVerdict::SecondOrderSample smp;
        smp.key = key;
        smp.dim = 1;
        put_sample(smp, NT(rr.value / W));
        out.second_order.push_back(smp);
        double nn = geom::to_double(dot3(xi, xi));
        double ev = geom::to_double(rr.value / W) / nn;
        if (!min_eig || ev < *min_eig) {
          min_eig = ev;
        }
        // s_lim − s along the load line for a rotation mode whose load line passes through the pole
        if (!detail::is_zero(xi[2]) && L_rational) {
          const MotionMode& m = out.modes[mi];
          if (m.J_g_W && m.pole_W && !m.J_g_root) {  // rational engine
            // V̈ = ω² W' (s_lim − s) · |L| / W' ... measured upwards along −L: (J_g − G)·(−L)/|L|
            consider_slim(NT(((*m.J_g_W - p_WG) * (-region.L_W)) / Llen));
          } else if constexpr (std::is_same_v<NT, Root>) {
            if (m.J_g_root && (m.pole_W || m.pole_root)) {
              const geom::RootPoint& J = *m.J_g_root;
              consider_slim(((J.x - Root(p_WG.x())) * (-region.L_W.x()) + (J.y - Root(p_WG.y())) * (-region.L_W.y())) /
                            Llen);
            }
          }
        }
      }
    };
    if (B.size() == 1) {
      handle_ray(B[0], key_of(Dir::Plus));
      handle_ray(scale3(RT(-1), B[0]), key_of(Dir::Minus));
      return;
    }
    POISE_ASSERT(B.size() == 2);
    std::vector<Vec2> a;
    bool degenerate = false;
    for (std::size_t j = 0; j < c.n; ++j) {
      if (!in(S, j)) {
        Vec2 aj{dot3(c.rn[j], B[0]), dot3(c.rn[j], B[1])};
        degenerate = degenerate || is_zero2(aj);
        a.push_back(aj);
      }
    }
    std::vector<Piece> pieces = cone_pieces(a);
    const Vec2 gB{dot3(c.g, B[0]), dot3(c.g, B[1])};
    if (!is_zero2(gB)) {
      // first order: negative somewhere on a piece iff negative on one of its edges; step off the edge
      // into the piece so that the contacts tight only on that edge separate
      for (const Piece& p : pieces) {
        // interior candidates first, so that the reported motion separates the other contacts strictly
        std::vector<Vec2> cand;
        if (p.sector) {
          RT gu = dot2(gB, p.u), gw = dot2(gB, p.w);
          RT au = CGAL::abs(gu), aw = CGAL::abs(gw);
          if (CGAL::is_negative(gu)) {
            cand.push_back(comb2(FT(1), p.u, au / (FT(2) * (au + aw)), p.w));
          }
          if (CGAL::is_negative(gw)) {
            cand.push_back(comb2(aw / (FT(2) * (au + aw)), p.u, FT(1), p.w));
          }
          cand.push_back(p.w);
        }
        cand.push_back(p.u);
        for (const Vec2& d : cand) {
          if (CGAL::is_negative(dot2(gB, d))) {
            handle_ray(lift(B, d), key_of(Dir::FirstOrder));
          }
        }
      }
      // zero first order only along ±perp(gB)
      const Vec2 z = perp2(gB);
      std::size_t idx = 0;
      for (const Vec2& d : {z, neg2(z)}) {
        bool ok = true;
        for (const Vec2& aj : a) {
          ok = ok && !CGAL::is_negative(dot2(aj, d));
        }
        if (ok) {
          handle_ray(lift(B, d), key_of(idx == 0 ? Dir::ZeroPlus : Dir::ZeroMinus));
        }
        ++idx;
      }
      return;
    }
    // V̇ ≡ 0 on the twist plane: second-order quadratic form from the multipliers
    std::optional<MultiplierFormT<RT>> mf = multipliers(c, S, true);
    if (!mf || degenerate) {
      consider(RayKind::Undecided,
               "degenerate contact arrangement (contacts on one normal line): second order not decided",
               static_cast<std::size_t>(-1));
      return;
    }
    bool conf = false;
    for (std::size_t i : S.ids) {
      conf = conf || c.curv[i] == ContactCurvature::Conforming;
    }
    if (conf) {
      handle_ray(B[0], key_of(Dir::Conforming));
      return;
    }
    std::size_t fam_index = 0;
    {
      // the family itself as a mode (poles on the normal line), for the report
      MotionMode fam;
      const std::vector<std::size_t>& pers = S.ids;
      fam.key.family = ModeKey::Family::TwoParameter;
      fam.key.persisting = pers;
      fam.name = "slide and rock on " + ids_of(c, pers) + " (two-parameter family, poles on the normal)";
      fam.persisting = pers;
      out.modes.push_back(fam);
      fam_index = out.modes.size() - 1;
      // its critical member (statics.md §4.3): the spin about the body curve's centre of curvature A_m,
      // where J·n̂ = w(ρ_m) = 0, so J_g = A_m (the tangential part of J is free in the family)
      const Contact& k = c.scene.contacts[pers[0]];
      if (pers.size() == 1 && (k.body.is_corner() || k.body.is_arc())) {
        const P2<NT> A = body_centre(c, k, static_cast<NT*>(nullptr));
        MotionMode spin;
        spin.key.family = ModeKey::Family::CriticalMember;
        spin.key.persisting = pers;
        put(spin.key.pole_W, spin.pole_root, A);
        spin.name = "spin about the centre of curvature of the body at " + k.id + " (critical member)";
        spin.persisting = pers;
        spin.pole_W = spin.key.pole_W;
        const NT dx = A[0] - NT(p_WG.x()), dy = A[1] - NT(p_WG.y());
        if (detail::is_zero(dx * region.L_W.y() - dy * region.L_W.x())) {
          put(spin.J_g_W, spin.J_g_root, A);
          if (L_rational) {
            consider_slim((dx * (-region.L_W.x()) + dy * (-region.L_W.y())) / Llen);  // ρ_m − h for a vertical normal
          }
        }
        out.modes.push_back(spin);
      }
    }
    std::size_t pidx = 0;
    for (const Piece& p : pieces) {
      const std::size_t piece = pidx++;
      const StabilityVerdict::SampleKey key = key_of(Dir::Sector, piece);
      if (!p.sector) {
        handle_ray(lift(B, p.u), key);
        continue;
      }
      Vec3 U = lift(B, p.u), Wv = lift(B, p.w);
      NT A = form_value<NT>(c, *mf, U), C = form_value<NT>(c, *mf, Wv);
      NT Bc = (form_value<NT>(c, *mf, add3(U, Wv)) - A - C) / FT(2);
      StabilityVerdict::SecondOrderSample smp;
      smp.key = key;
      smp.dim = 2;
      put_sample(smp, std::array<NT, 3>{A / W, Bc / W, C / W});
      out.second_order.push_back(smp);
      double ev = generalized_min_eig_2x2(geom::to_double(A / W), geom::to_double(Bc / W),
                                          geom::to_double(C / W), U, Wv);
      if (!min_eig || ev < *min_eig) {
        min_eig = ev;
      }
      // copositivity of A a² + 2B ab + C b² on a, b ≥ 0; lowering directions are confirmed by eval_ray
      auto lowering = [&](const Vec2& d) {
        RayResult<NT> rr = eval_ray<NT>(c, S, lift(B, d), rn_box);
        if (rr.kind == RayKind::LowersSecond || rr.kind == RayKind::LowersFirst) {
          std::size_t mi = record_mode(S, lift(B, d), rr);
          consider(RayKind::LowersSecond, out.modes[mi].name + " lowers the CG at second order", mi);
        } else if (rr.kind != RayKind::Inadmissible) {
          consider(RayKind::Undecided, "second-order form and direct evaluation disagree (degenerate)",
                   fam_index);
        }
      };
      CGAL::Sign sa = CGAL::sign(A), sc = CGAL::sign(C), sb = CGAL::sign(Bc);
      // (any smaller positive step also lowers: rational_in_bound where the bound is irrational)
      NT aA = CGAL::abs(A), aB = CGAL::abs(Bc), aC = CGAL::abs(C);
      if (sa == CGAL::NEGATIVE) {
        lowering(comb2(FT(1), p.u, geom::rational_in_bound(NT(aA / ((aB * FT(2) + aC + aA) * FT(2)))), p.w));
      } else if (sc == CGAL::NEGATIVE) {
        lowering(comb2(geom::rational_in_bound(NT(aC / ((aB * FT(2) + aC + aA) * FT(2)))), p.u, FT(1), p.w));
      } else if (sa == CGAL::ZERO || sc == CGAL::ZERO) {
        if (sb == CGAL::NEGATIVE) {
          // near the zero edge the form is 2B ab < 0
          Vec2 d = sa == CGAL::ZERO ? comb2(FT(1), p.u, geom::rational_in_bound(NT(aB / (aB + aC + FT(1)))), p.w)
                                    : comb2(geom::rational_in_bound(NT(aB / (aB + aA + FT(1)))), p.u, FT(1), p.w);
          lowering(d);
        } else {
          if (sa == CGAL::ZERO) handle_ray(U, key_of(Dir::SectorEdgeU, piece));
          if (sc == CGAL::ZERO) handle_ray(Wv, key_of(Dir::SectorEdgeW, piece));
        }
      } else if (sb == CGAL::NEGATIVE) {
        NT disc = Bc * Bc - A * C;
        if (CGAL::is_positive(disc)) {
          lowering(comb2(negative_point(A, Bc, C), p.u, FT(1), p.w));
        } else if (detail::is_zero(disc)) {
          if (std::optional<FT> t = rational_of(NT(-Bc / A))) {
            handle_ray(lift(B, comb2(*t, p.u, FT(1), p.w)), key_of(Dir::SectorDoubleRoot, piece));
          } else {
            consider(RayKind::Undecided,
                     "the second-order form of " + ids_of(c, S.ids) + " is semidefinite with an irrational null "
                     "direction: second order not decided along it", fam_index);
          }
        }
      }
    }
  }();

  if (slim) {
    put(out.s_lim_minus_s, out.s_lim_minus_s_root, *slim);
  }
  out.min_eigenvalue = min_eig;
  if (!found.empty()) {
    auto best = std::min_element(found.begin(), found.end(), [](const Found& x, const Found& y) {
      return rank_of_kind(x.kind) < rank_of_kind(y.kind);
    });
    out.reason = best->text;
    out.deciding_mode = best->mode < out.modes.size() ? std::optional<std::size_t>(best->mode) : std::nullopt;
    out.stability = rank_of_kind(best->kind) <= 1 ? Stability::Unstable : Stability::Critical;
    if (out.stability == Stability::Critical && out.equilibrium.friction_saturated) {
      out.reason += "; and the equilibrium needs a contact force on a friction-cone edge";
    }
    return out;
  }
  if (out.equilibrium.friction_saturated) {
    out.stability = Stability::Critical;
    out.reason = "every admissible motion raises the CG, but the equilibrium needs a contact force on a "
                 "friction-cone edge (impending slip)";
    return out;
  }
  out.stability = Stability::Stable;
  out.reason = out.modes.empty() ? "no admissible motion: the body is immobilised at first order"
                                 : "every admissible motion raises the CG";
  if (dynamic) {
    out.reason = "no motion can start from rest (none is dynamically realizable), and every first-order "
                 "neutral motion that the loaded contacts allow raises the CG at second order";
  }
  if (!out.neutral.empty()) {
    out.reason += " (modulo the neutral slide)";
  }
  return out;
}

}  // namespace


StabilityVerdict stability_at(VerdictContext& context, const EquilibriumRegion& region, const Point2& p_WG,
                              Criterion criterion, const EquilibriumVerdict& equilibrium) {
  VerdictContext::Impl& im = *context.impl_;
  if (im.model_root) {
    return verdict<geom::Root>(*im.model_root, im.sets_root, region, p_WG, criterion, equilibrium);
  }
  TwistModel& cm = *im.model;
  return cm.field ? verdict<geom::Root>(cm, im.sets, region, p_WG, criterion, equilibrium)
                 : verdict<FT>(cm, im.sets, region, p_WG, criterion, equilibrium);
}



namespace {

template <class RT>
std::vector<RT> breakpoints(const CtxT<RT>& c) {
  using Vec3 = Vec3T<RT>;
  std::vector<RT> out;
  // g(s) = g(0) + s e_ω for a CG with L × G = s
  const Vec3& g0 = c.g;
  for_each_persisting_set(c, [&](const Mask& S) {
    check_interrupt();  // O(k^2) sets on k contacts
    std::vector<Vec3> B = nullspace(first_order_rows(c, S, true));
    auto root = [&](const RT& a0, const RT& a1) {  // a0 + s a1 = 0
      if (!detail::is_zero(a1)) {
        out.push_back(-a0 / a1);
      }
    };
    if (B.size() == 1) {
      root(dot3(g0, B[0]), B[0][2]);
    } else if (B.size() == 2) {
      RT p0 = dot3(g0, B[0]), p1 = B[0][2], q0 = dot3(g0, B[1]), q1 = B[1][2];
      root(p0, p1);
      root(q0, q1);
      for (std::size_t j = 0; j < c.n; ++j) {
        if (!in(S, j)) {
          RT a1 = dot3(c.rn[j], B[0]), a2 = dot3(c.rn[j], B[1]);
          root(p0 * a2 - q0 * a1, p1 * a2 - q1 * a1);
        }
      }
    }
  });
  return out;
}

}  // namespace

std::vector<FT> first_order_breakpoints(const Scene& scene) {
  POISE_CHECK_ARG(!scene.has_root_points() && !scene.has_root_normals(),
                  "first_order_breakpoints: irrational contact points or normals (Contact::p_root, "
                  "Contact::n_root): use first_order_breakpoints_root");
  return breakpoints(twist_model(scene, Point2(0, 0)));
}

std::vector<geom::Root> first_order_breakpoints_root(const Scene& scene) {
  if (!scene.has_root_points() && !scene.has_root_normals()) {
    const std::vector<FT> r = breakpoints(twist_model(scene, Point2(0, 0)));
    return std::vector<geom::Root>(r.begin(), r.end());
  }
  return breakpoints(twist_model<geom::Root>(scene, Point2(0, 0)));
}

}  // namespace poise::stability
