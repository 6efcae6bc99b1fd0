#include "poise/stability/equilibrium_region.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <memory>

#include <CGAL/Interval_nt.h>

#include "poise/core/check.hpp"
#include "poise/core/limits.hpp"
#include "poise/stability/equilibrium_witness.hpp"
#include "poise/stability/exact_rref.hpp"
#include "poise/stability/exact_simplex.hpp"
#include "poise/stability/field_simplex.hpp"
#include "poise/stability/kinematic_disturbance.hpp"
#include "poise/stability/lazy_number.hpp"
#include "poise/stability/loads.hpp"
#include "poise/stability/lp2.hpp"

namespace poise::stability {

namespace {

using geom::cross;


// --- small exact dense linear algebra on 3-row column sets (for the per-CG witness) ---

template <class NT>
using Col = std::array<NT, 3>;

using detail::rref;

// α > 0 with Σ α_j cols[j] = b, when the columns are independent and b is in their span with all
// coefficients strictly positive (NT: FT, or Root on scenes with irrational contact points)
template <class NT>
bool positive_solution(const std::vector<Col<NT>>& cols, const Col<NT>& b, std::vector<NT>& alpha) {
  const std::size_t k = cols.size();
  std::vector<std::vector<NT>> M(3, std::vector<NT>(k + 1));
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      M[i][j] = cols[j][i];
    }
    M[i][k] = b[i];
  }
  std::vector<std::size_t> piv = rref(M, k + 1);
  if (piv.size() != k || (!piv.empty() && piv.back() == k)) {
    return false;  // dependent columns, or inconsistent
  }
  for (std::size_t i = k; i < 3; ++i) {
    if (!detail::is_zero(M[i][k])) {
      return false;
    }
  }
  alpha.assign(k, NT(0));
  for (std::size_t i = 0; i < k; ++i) {
    if (!CGAL::is_positive(M[i][k])) {
      return false;
    }
    alpha[i] = M[i][k];
  }
  return true;
}

// strictly positive null vector, when the null space of the columns is exactly one-dimensional
template <class NT>
bool positive_null_vector(const std::vector<Col<NT>>& cols, std::vector<NT>& alpha) {
  const std::size_t k = cols.size();
  std::vector<std::vector<NT>> M(3, std::vector<NT>(k));
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      M[i][j] = cols[j][i];
    }
  }
  std::vector<std::size_t> piv = rref(M, k);
  if (piv.size() + 1 != k) {
    return false;
  }
  // the free column f; x_f = 1, x_pivot(i) = −M[i][f]
  std::size_t f = 0;
  for (std::size_t c = 0, p = 0; c < k; ++c) {
    if (p < piv.size() && piv[p] == c) {
      ++p;
    } else {
      f = c;
    }
  }
  alpha.assign(k, NT(0));
  alpha[f] = NT(1);
  for (std::size_t i = 0; i < piv.size(); ++i) {
    alpha[piv[i]] = -M[i][f];
  }
  for (const NT& a : alpha) {
    if (!CGAL::is_positive(a)) {
      return false;
    }
  }
  return true;
}

// visits every subset of {0..n-1} of size 1..kmax (indices ascending)
void for_each_subset(std::size_t n, std::size_t kmax,
                     const std::function<void(const std::vector<std::size_t>&)>& visit) {
  std::vector<std::size_t> idx;
  std::function<void(std::size_t)> rec = [&](std::size_t start) {
    if (!idx.empty()) {
      visit(idx);
    }
    if (idx.size() == kmax) {
      return;
    }
    for (std::size_t i = start; i < n; ++i) {
      idx.push_back(i);
      rec(i + 1);
      idx.pop_back();
    }
  };
  rec(0);
}

// the indices j with allowed[j]
std::vector<std::size_t> allowed_ids(const std::vector<bool>& allowed) {
  std::vector<std::size_t> ids;
  for (std::size_t j = 0; j < allowed.size(); ++j) {
    if (allowed[j]) {
      ids.push_back(j);
    }
  }
  return ids;
}

// a point of maximal support of P = {α ≥ 0 : Σ α_j (e_j, m_j) = b = (R, v)} over the allowed edges: the mean
// of all vertices plus the sum of all extreme rays of the recession cone (a relative-interior point). On an
// algebraic scene the same enumeration runs on Root columns (the oracle of the algebraic Simplex path).
template <class NT>
bool max_support_point(const std::vector<Col<NT>>& edges, const std::vector<bool>& allowed, const Col<NT>& b,
                       std::vector<NT>& alpha) {
  std::vector<std::size_t> ids;
  for (std::size_t j = 0; j < edges.size(); ++j) {
    if (allowed[j]) {
      ids.push_back(j);
    }
  }
  std::vector<NT> sum(edges.size(), NT(0));
  std::size_t nvert = 0;
  if (detail::is_zero(b[0]) && detail::is_zero(b[1]) && detail::is_zero(b[2])) {
    ++nvert;  // α = 0
  }
  std::vector<NT> rays(edges.size(), NT(0));
  std::vector<Col<NT>> cols;
  std::vector<NT> sol;
  for_each_subset(ids.size(), 4, [&](const std::vector<std::size_t>& sub) {
    cols.clear();
    for (std::size_t s : sub) {
      cols.push_back(edges[ids[s]]);
    }
    if (sub.size() <= 3 && positive_solution(cols, b, sol)) {
      ++nvert;
      for (std::size_t i = 0; i < sub.size(); ++i) {
        sum[ids[sub[i]]] += sol[i];
      }
    }
    if (sub.size() >= 2 && positive_null_vector(cols, sol)) {
      for (std::size_t i = 0; i < sub.size(); ++i) {
        rays[ids[sub[i]]] += sol[i];
      }
    }
  });
  if (nvert == 0) {
    return false;
  }
  alpha.assign(edges.size(), NT(0));
  for (std::size_t j = 0; j < edges.size(); ++j) {
    alpha[j] = sum[j] / NT(static_cast<int>(nvert)) + rays[j];
  }
  return true;
}


// maximal-support point by LP: a feasible point, then max Σ α_j over the generators U not yet in the support
// until that maximum is 0 (no point or ray has any of U positive); each round adds at least one generator.
// The mean of the points found plus the sum of the rays found has every possible generator positive.
// N = 3: the rows (e, m) = (R, v) of a rational scene; N = 2: the force rows e = R alone (an algebraic scene's
// moment-free faces, whose generators are rational).
template <std::size_t N>
bool max_support_point_lp(const std::vector<std::array<FT::ET, N>>& edges, const std::vector<bool>& allowed,
                          const std::array<FT::ET, N>& b, std::vector<FT>& alpha) {
  using ET = FT::ET;
  std::vector<std::size_t> ids;
  std::vector<std::array<ET, N>> cols;
  for (std::size_t j = 0; j < edges.size(); ++j) {
    if (allowed[j]) {
      ids.push_back(j);
      cols.push_back(edges[j]);
    }
  }
  const std::size_t k = ids.size();
  std::vector<SimplexRow> rows(N);
  for (std::size_t i = 0; i < N; ++i) {
    rows[i].a.resize(k);
    for (std::size_t j = 0; j < k; ++j) {
      rows[i].a[j] = cols[j][i];
    }
    rows[i].b = b[i];
  }
  ExactSimplex lp(k, rows);
  if (!lp.find_feasible()) {
    return false;
  }
  std::vector<ET> sum = lp.point(), raysum(k, ET(0));
  std::size_t npoints = 1;
  std::vector<bool> in_support(k, false);
  auto mark = [&](const std::vector<ET>& x) {
    for (std::size_t j = 0; j < k; ++j) {
      if (x[j] > 0) {
        in_support[j] = true;
      }
    }
  };
  mark(sum);
  // from the first vertex x, every edge that a degenerate basic variable does not block reaches points with
  // its generator positive (x + θ d for small θ > 0): at a nondegenerate vertex this decides every
  // generator without a pivot; the rounds below handle the blocked ones
  {
    const std::vector<ET> x0 = sum;
    std::size_t nx = 0;
    std::vector<std::pair<std::size_t, ET>> delta;
    for (std::size_t j = 0; j < k; ++j) {
      if (in_support[j] || !lp.edge_step(j, delta)) {
        continue;
      }
      ++nx;
      for (const auto& [i, d] : delta) {
        sum[i] += d;
        if (x0[i] + d > 0) {
          in_support[i] = true;
        }
      }
    }
    for (std::size_t i = 0; i < k && nx > 0; ++i) {
      sum[i] += ET(static_cast<long>(nx)) * x0[i];
    }
    npoints += nx;
  }
  std::vector<ET> ray;
  while (true) {
    std::vector<bool> U(k);
    std::vector<ET> c(k, ET(0));
    bool any = false;
    for (std::size_t j = 0; j < k; ++j) {
      U[j] = !in_support[j];
      c[j] = U[j] ? 1 : 0;
      any = any || U[j];
    }
    if (!any) {
      break;
    }
    if (lp.maximize(c, &ray) == ExactSimplex::Result::Unbounded) {
      mark(ray);
      for (std::size_t i = 0; i < k; ++i) {
        raysum[i] += ray[i];
      }
      continue;
    }
    std::vector<ET> x = lp.point();
    bool grew = false;
    for (std::size_t j = 0; j < k; ++j) {
      grew = grew || (U[j] && x[j] > 0);
    }
    if (!grew) {
      break;  // max Σ_U α = 0: no generator of U is positive in any equilibrium
    }
    mark(x);
    for (std::size_t i = 0; i < k; ++i) {
      sum[i] += x[i];
    }
    ++npoints;
  }
  alpha.assign(edges.size(), FT(0));
  for (std::size_t i = 0; i < k; ++i) {
    alpha[ids[i]] = FT(sum[i] / ET(static_cast<int>(npoints)) + raysum[i]);
  }
  return true;
}

}  // namespace


std::string to_string(EquilibriumRegion::Kind kind) {
  switch (kind) {
    case EquilibriumRegion::Kind::Empty: return "empty";
    case EquilibriumRegion::Kind::Line: return "line";
    case EquilibriumRegion::Kind::Strip: return "strip";
    case EquilibriumRegion::Kind::HalfPlane: return "half-plane";
    case EquilibriumRegion::Kind::Plane: return "plane";
  }
  return "?";
}


FT EquilibriumRegion::s_of(const Point2& p_WG) const { return cross(L_W, p_WG - CGAL::ORIGIN); }


bool EquilibriumRegion::is_vertical() const {
  return detail::is_zero(L_W.x()) && CGAL::is_negative(L_W.y());
}


std::optional<FT> EquilibriumRegion::x_lo() const {
  POISE_CHECK_ARG(is_vertical(), "x bounds exist only for a vertical strip (no CG force with x component)");
  if (!s_lo) {
    return std::nullopt;
  }
  return *s_lo / -L_W.y();
}


std::optional<FT> EquilibriumRegion::x_hi() const {
  POISE_CHECK_ARG(is_vertical(), "x bounds exist only for a vertical strip (no CG force with x component)");
  if (!s_hi) {
    return std::nullopt;
  }
  return *s_hi / -L_W.y();
}


std::optional<geom::Root> EquilibriumRegion::lo() const {
  if (s_lo) {
    return geom::Root(*s_lo);
  }
  return s_lo_root;
}


std::optional<geom::Root> EquilibriumRegion::hi() const {
  if (s_hi) {
    return geom::Root(*s_hi);
  }
  return s_hi_root;
}


std::optional<geom::Root> EquilibriumRegion::x_lo_root() const {
  POISE_CHECK_ARG(is_vertical(), "x bounds exist only for a vertical strip (no CG force with x component)");
  const std::optional<geom::Root> b = lo();
  return b ? std::optional<geom::Root>(*b / -L_W.y()) : std::nullopt;
}


std::optional<geom::Root> EquilibriumRegion::x_hi_root() const {
  POISE_CHECK_ARG(is_vertical(), "x bounds exist only for a vertical strip (no CG force with x component)");
  const std::optional<geom::Root> b = hi();
  return b ? std::optional<geom::Root>(*b / -L_W.y()) : std::nullopt;
}


geom::RootPoint EquilibriumRegion::point_on_bound_root(const geom::Root& s) const {
  POISE_CHECK_ARG(!detail::is_zero(L_W.squared_length()), "the CG load L is zero: no bounding lines");
  const geom::Root k = s / L_W.squared_length();
  return {k * -L_W.y(), k * L_W.x()};
}


Point2 EquilibriumRegion::point_on_bound(const FT& s) const {
  POISE_CHECK_ARG(!detail::is_zero(L_W.squared_length()), "the CG load L is zero: no bounding lines");
  // G0 = s (−L_y, L_x)/|L|² satisfies L × G0 = s
  FT k = s / L_W.squared_length();
  return Point2(-L_W.y() * k, L_W.x() * k);
}


CGAL::Bounded_side EquilibriumRegion::side_of(const Point2& p_WG) const {
  if (kind == Kind::Empty) {
    return CGAL::ON_UNBOUNDED_SIDE;
  }
  if (kind == Kind::Plane) {
    return CGAL::ON_BOUNDED_SIDE;
  }
  FT s = s_of(p_WG);
  // an irrational bound (algebraic scenes) compares exactly in the scene's field
  CGAL::Comparison_result lo = s_lo        ? CGAL::compare(s, *s_lo)
                               : s_lo_root ? geom::compare(geom::Root(s), *s_lo_root)
                                           : CGAL::LARGER;
  CGAL::Comparison_result hi = s_hi        ? CGAL::compare(s, *s_hi)
                               : s_hi_root ? geom::compare(geom::Root(s), *s_hi_root)
                                           : CGAL::SMALLER;
  if (lo == CGAL::SMALLER || hi == CGAL::LARGER) {
    return CGAL::ON_UNBOUNDED_SIDE;
  }
  if (lo == CGAL::EQUAL || hi == CGAL::EQUAL) {
    return CGAL::ON_BOUNDARY;
  }
  return CGAL::ON_BOUNDED_SIDE;
}


namespace {

// e = n + side μ t = (n_x + side μ n_y, n_y − side μ n_x) and m = C × e, as lazy exact numbers
void edge_numbers(const Scene& scene, const ConeEdge& edge, FT& ex, FT& ey, FT& m) {
  const Contact& c = scene.contacts[edge.contact];
  const FT nx = c.n_W.x(), ny = c.n_W.y();
  if (edge.side == 0) {
    ex = nx;
    ey = ny;
  } else if (edge.side > 0) {
    ex = nx + c.mu * ny;
    ey = ny - c.mu * nx;
  } else {
    ex = nx - c.mu * ny;
    ey = ny + c.mu * nx;
  }
  m = c.p_WC.x() * ey - c.p_WC.y() * ex;
}

// the same on GMP rationals from the contact's exact data
std::array<FT::ET, 3> edge_exact(const Scene& scene, const ConeEdge& edge) {
  using ET = FT::ET;
  const Contact& c = scene.contacts[edge.contact];
  const auto& C = CGAL::exact(c.p_WC);
  const auto& n = CGAL::exact(c.n_W);
  const ET mu = CGAL::exact(c.mu) * edge.side;
  const ET ex = n.x() + mu * n.y(), ey = n.y() - mu * n.x();
  return {ex, ey, ET(C.x() * ey - C.y() * ex)};
}

}  // namespace


Vector2 ConeEdge::e_W(const Scene& scene) const {
  POISE_CHECK_ARG(!scene.contacts[contact].n_root,
                  "contact " + scene.contacts[contact].id + ": the normal is irrational, its edges need e_root");
  FT ex, ey, mo;
  edge_numbers(scene, *this, ex, ey, mo);
  return Vector2(ex, ey);
}


FT ConeEdge::m(const Scene& scene) const {
  POISE_CHECK_ARG(!scene.contacts[contact].p_root,
                  "contact " + scene.contacts[contact].id + ": the point is irrational, its moment needs m_root");
  POISE_CHECK_ARG(!scene.contacts[contact].n_root,
                  "contact " + scene.contacts[contact].id + ": the normal is irrational, its moment needs m_root");
  FT ex, ey, mo;
  edge_numbers(scene, *this, ex, ey, mo);
  return mo;
}


geom::RootPoint ConeEdge::e_root(const Scene& scene) const {
  const Contact& c = scene.contacts[contact];
  const geom::RootPoint n = c.normal_root();
  if (side == 0) {
    return n;
  }
  const FT mu = side > 0 ? c.mu : FT(-c.mu);
  return {n.x + n.y * mu, n.y - n.x * mu};
}


geom::Root ConeEdge::m_root(const Scene& scene) const {
  const geom::RootPoint C = scene.contacts[contact].point_root();
  const geom::RootPoint e = e_root(scene);
  return C.x * e.y - C.y * e.x;
}


std::vector<ConeEdge> cone_edges(const Scene& scene) {
  std::vector<ConeEdge> edges;
  edges.reserve(2 * scene.contacts.size());
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    const auto& n = CGAL::approx(c.n_W);
    // an algebraic normal: its exact n·n (rational by the contract of n_root, checked there)
    POISE_CHECK_ARG(c.n_root ? CGAL::is_positive(c.normal_squared_length())
                             : !n.x().do_overlap(0) || !n.y().do_overlap(0) || !detail::is_zero(c.n_W.squared_length()),
                    "contact " + c.id + ": zero normal");
    POISE_CHECK_ARG(!CGAL::is_negative(c.mu), "contact " + c.id + ": negative friction");
    if (c.is_frictionless()) {
      edges.push_back({i, 0});
    } else {
      edges.push_back({i, +1});
      edges.push_back({i, -1});
    }
  }
  return edges;
}


namespace {

// the cone edges as interval enclosures (from the contacts' approximations, no lazy node evaluated) and,
// on demand, exactly on GMP rationals from the contacts' exact data
struct EdgeData {
  using ET = FT::ET;
  using Interval = CGAL::Interval_nt<false>;
  const Scene& scene;
  const std::vector<ConeEdge>& E;
  std::vector<std::array<Interval, 3>> approx;  // e_x, e_y, m
  std::vector<std::optional<std::array<ET, 3>>> exact;

  EdgeData(const Scene& s, const std::vector<ConeEdge>& edges) : scene(s), E(edges) {
    CGAL::Protect_FPU_rounding<true> guard;
    approx.reserve(E.size());
    for (const ConeEdge& e : E) {
      const Contact& c = scene.contacts[e.contact];
      const auto& C = CGAL::approx(c.p_WC);
      const auto& n = CGAL::approx(c.n_W);
      const Interval mu = Interval(CGAL::to_interval(c.mu)) * double(e.side);
      const Interval ex = n.x() + mu * n.y(), ey = n.y() - mu * n.x();
      approx.push_back({ex, ey, C.x() * ey - C.y() * ex});
    }
  }
  const std::array<ET, 3>& at(std::size_t j) {
    if (exact.empty()) {
      exact.resize(E.size());
    }
    if (!exact[j]) {
      exact[j] = edge_exact(scene, E[j]);
    }
    return *exact[j];
  }
};

// R ∈ cone{e_j : j ∈ ids} exactly, with a certificate R = Σ α e over at most two generators, O(|ids|): a
// generator along R, or the generators nearest to R on either side when they span less than π
bool in_cone_exact(const std::array<FT::ET, 2>& R, EdgeData& D, const std::vector<std::size_t>& ids,
                   EdgeCombination& comb) {
  using ET = FT::ET;
  comb.clear();
  if (R[0] == 0 && R[1] == 0) {
    return true;
  }
  auto crs = [](const ET& ax, const ET& ay, const ET& bx, const ET& by) { return ET(ax * by - ay * bx); };
  std::optional<std::size_t> left, right;
  for (std::size_t j : ids) {
    const auto& e = D.at(j);
    const ET side = crs(R[0], R[1], e[0], e[1]);
    if (side == 0) {
      const ET d = R[0] * e[0] + R[1] * e[1];
      if (d > 0) {
        comb.push_back({j, FT(ET(d / ET(e[0] * e[0] + e[1] * e[1])))});
        return true;
      }
    } else if (side > 0) {
      if (!left || crs(e[0], e[1], D.at(*left)[0], D.at(*left)[1]) > 0) {
        left = j;
      }
    } else if (!right || crs(e[0], e[1], D.at(*right)[0], D.at(*right)[1]) < 0) {
      right = j;
    }
  }
  if (!left || !right) {
    return false;
  }
  const auto &l = D.at(*left), &r = D.at(*right);
  const ET d = crs(r[0], r[1], l[0], l[1]);
  if (d <= 0) {
    return false;
  }
  comb.push_back({*right, FT(ET(crs(R[0], R[1], l[0], l[1]) / d))});
  comb.push_back({*left, FT(ET(crs(r[0], r[1], R[0], R[1]) / d))});
  return true;
}

// one strip end: min Σ α_j w_j s.t. Σ α_j e_j = R, α ≥ 0 (w_j = sign m_j), by its dual
// max y·R s.t. y·e_j ≤ w_j, a 2-variable LP. nullopt: unbounded below (−∞); `comb` attains the minimum.
struct End {
  bool feasible = false;
  std::optional<FT> value;
  EdgeCombination comb;
};

// The exact data of two generators and R, held by the lazy numbers of a strip end (no reference to the scene)
struct VertexExact {
  using ET = FT::ET;
  std::array<Point2, 2> C;
  std::array<Vector2, 2> n;
  std::array<FT, 2> mu;
  std::array<int, 2> side;
  Vector2 R;
  // α_a, α_b with R = α_a e_a + α_b e_b, and α_a m_a + α_b m_b
  std::array<ET, 3> solve() const {
    std::array<std::array<ET, 3>, 2> g;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& Ce = CGAL::exact(C[i]);
      const auto& ne = CGAL::exact(n[i]);
      const ET m = CGAL::exact(mu[i]) * side[i];
      const ET ex = ne.x() + m * ne.y(), ey = ne.y() - m * ne.x();
      g[i] = {ex, ey, ET(Ce.x() * ey - Ce.y() * ex)};
    }
    const auto& Re = CGAL::exact(R);
    const ET d = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    const ET aa = ET(Re.x() * g[1][1] - Re.y() * g[1][0]) / d, ab = ET(g[0][0] * Re.y() - g[0][1] * Re.x()) / d;
    return {aa, ab, ET(aa * g[0][2] + ab * g[1][2])};
  }
};

// The strip end from a dual vertex where two generators a, b are tight (the common case): the primal
// R = α_a e_a + α_b e_b with α ≥ 0 is optimal by complementary slackness, so the bound is α_a w_a + α_b w_b.
// The three numbers are lazy exact numbers made from the interval data (one node each); their rationals are
// computed only when a sign is undecided or a query needs them. nullopt when some α < 0 (a degenerate vertex:
// more generators are tight; the exact search handles it).
std::optional<End> end_at_vertex(const EdgeData& D, const Vector2& R_W, const std::array<std::size_t, 2>& def,
                                 int sign) {
  using Interval = CGAL::Interval_nt<false>;
  auto X = std::make_shared<VertexExact>();
  for (std::size_t i = 0; i < 2; ++i) {
    const ConeEdge& e = D.E[def[i]];
    const Contact& c = D.scene.contacts[e.contact];
    X->C[i] = c.p_WC;
    X->n[i] = c.n_W;
    X->mu[i] = c.mu;
    X->side[i] = e.side;
  }
  X->R = R_W;
  FT alpha_a, alpha_b, moment;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const auto &a = D.approx[def[0]], &b = D.approx[def[1]];
    const auto& R = CGAL::approx(R_W);
    const Interval d = a[0] * b[1] - a[1] * b[0];
    const Interval aa = (R.x() * b[1] - R.y() * b[0]) / d, ab = (a[0] * R.y() - a[1] * R.x()) / d;
    const Interval mo = aa * a[2] + ab * b[2];
    alpha_a = detail::lazy_number(aa, [X] { return X->solve()[0]; });
    alpha_b = detail::lazy_number(ab, [X] { return X->solve()[1]; });
    moment = detail::lazy_number(mo, [X] { return X->solve()[2]; });
  }
  if (CGAL::is_negative(alpha_a) || CGAL::is_negative(alpha_b)) {
    return std::nullopt;
  }
  End out;
  out.feasible = true;
  out.value = sign > 0 ? moment : -moment;
  if (!detail::is_zero(alpha_a)) {
    out.comb.push_back({def[0], alpha_a});
  }
  if (!detail::is_zero(alpha_b)) {
    out.comb.push_back({def[1], alpha_b});
  }
  return out;
}

End strip_end(EdgeData& D, const Vector2& R_W, int sign) {
  using ET = FT::ET;
  using Interval = Lp2Source::Interval;
  const std::size_t k = D.E.size();
  Lp2Source src;
  src.approx.reserve(k);
  for (const auto& a : D.approx) {
    src.approx.push_back({-a[0], -a[1], sign > 0 ? Interval(-a[2]) : a[2]});
  }
  src.exact = [&D, sign](std::size_t j) {
    const auto& e = D.at(j);
    return std::array<ET, 3>{ET(-e[0]), ET(-e[1]), sign > 0 ? ET(-e[2]) : e[2]};
  };
  auto c_exact = [&R_W] {
    const auto& R = CGAL::exact(R_W);
    return std::array<ET, 2>{ET(-R.x()), ET(-R.y())};
  };
  // the common case: a vertex found in floating point and certified, two generators tight
  const auto& Ra = CGAL::approx(R_W);
  if (const auto def = lp2_certified_vertex({-Ra.x(), -Ra.y()}, c_exact, src)) {
    if (std::optional<End> e = end_at_vertex(D, R_W, *def, sign)) {
      return std::move(*e);
    }
  }
  // otherwise the certified lexicographic run, then the exact optimum and a primal certificate on rationals
  End out;
  const std::array<ET, 2> c = c_exact();
  const std::array<ET, 2> R{ET(-c[0]), ET(-c[1])};
  const Lp2Vertex vertex = lp2_vertex(c, src);
  if (vertex.finite_vertex(k)) {
    if (std::optional<End> e = end_at_vertex(D, R_W, vertex.def, sign)) {
      return std::move(*e);
    }
  }
  const Lp2Result lp = lp2_finish(c, src, vertex);
  switch (lp.status) {
    case Lp2Result::Status::Unbounded: return out;  // the primal is infeasible: R is not in the cone
    case Lp2Result::Status::Infeasible: {
      // the primal is infeasible or unbounded below
      std::vector<std::size_t> all(k);
      for (std::size_t j = 0; j < k; ++j) {
        all[j] = j;
      }
      out.feasible = in_cone_exact(R, D, all, out.comb);
      out.comb.clear();
      return out;
    }
    case Lp2Result::Status::Optimal: break;
  }
  out.feasible = true;
  out.value = FT(ET(-lp.value_exact));
  // a primal solution from the dual optimum: the generators tight at y* carry it (complementary slackness);
  // the two defining the optimum do unless the vertex is degenerate, then all tight ones are searched
  bool ok = in_cone_exact(R, D, lp.basis, out.comb);
  if (!ok && lp.x_exact) {
    std::vector<std::size_t> tight;
    const ET &y0 = (*lp.x_exact)[0], &y1 = (*lp.x_exact)[1];
    for (std::size_t j = 0; j < k; ++j) {
      const auto& e = D.at(j);
      if (y0 * e[0] + y1 * e[1] == (sign > 0 ? e[2] : ET(-e[2]))) {
        tight.push_back(j);
      }
    }
    ok = in_cone_exact(R, D, tight, out.comb);
  }
  for (std::size_t j = 0; j < k && !ok; ++j) {
    // the optimal dual face reaches infinity: a single generator along R attains the minimum
    const auto& e = D.at(j);
    const ET d = R[0] * e[0] + R[1] * e[1];
    if (R[0] * e[1] - R[1] * e[0] == 0 && d > 0) {
      const ET a = d / ET(e[0] * e[0] + e[1] * e[1]);
      if (a * (sign > 0 ? e[2] : ET(-e[2])) == -lp.value_exact) {
        out.comb = {{j, FT(a)}};
        ok = true;
      }
    }
  }
  POISE_ASSERT(ok);
  out.comb.erase(std::remove_if(out.comb.begin(), out.comb.end(),
                                [](const std::pair<std::size_t, FT>& x) { return detail::is_zero(x.second); }),
                 out.comb.end());
  return out;
}

// --- the algebraic path (Scene::has_root_points) ---
// The edge directions e_j stay rational (normals and μ are), so the force rows Σ α e = R and every basic
// solution α are rational; only the moments m_j = C_j × e_j lie in the scene's field. The strip ends are
// the exact simplex over the two force rows with a Root objective (pricing signs in the field), and the
// per-CG witness reduces to those ends and to rational maximal-support problems on the force rows.

struct AlgebraicEdges {
  std::vector<std::array<FT::ET, 2>> e;  // e_j exactly
  std::vector<geom::Root> m;             // m_j on scene_field(scene)
};

AlgebraicEdges algebraic_edges(const Scene& scene, const std::vector<ConeEdge>& E) {
  using ET = FT::ET;
  const geom::FieldPtr field = scene_field(scene);
  AlgebraicEdges X;
  X.e.reserve(E.size());
  X.m.reserve(E.size());
  for (const ConeEdge& edge : E) {
    const Contact& c = scene.contacts[edge.contact];
    const auto& n = CGAL::exact(c.n_W);
    const ET mu = CGAL::exact(c.mu) * edge.side;
    const ET ex = n.x() + mu * n.y(), ey = n.y() - mu * n.x();
    const geom::RootPoint C = c.point_root();
    X.e.push_back({ex, ey});
    X.m.push_back(geom::in_field(C.x, field) * FT(ey) - geom::in_field(C.y, field) * FT(ex));
  }
  return X;
}

// {α ≥ 0 over the generators ids : Σ α e = R}
ExactSimplex force_lp(const AlgebraicEdges& X, const std::vector<std::size_t>& ids, const Vector2& R_W) {
  const auto& R = CGAL::exact(R_W);
  std::vector<SimplexRow> rows(2);
  for (std::size_t i = 0; i < 2; ++i) {
    rows[i].a.reserve(ids.size());
    for (std::size_t j : ids) {
      rows[i].a.push_back(X.e[j][i]);
    }
    rows[i].b = i == 0 ? R.x() : R.y();
  }
  return ExactSimplex(ids.size(), rows);
}

// max Σ α_j c_j over the force LP's feasible set (found already), from its current basis
struct AlgebraicEnd {
  bool bounded = false;
  geom::Root value;               // the maximum, when bounded
  std::vector<FT::ET> x;          // the optimal vertex (a feasible one when unbounded)
  std::vector<FT::ET> ray;        // when unbounded: Σ ray e = 0, ray ≥ 0, Σ ray c > 0
  std::vector<bool> tight;        // when bounded and asked for: reduced cost 0 (complementary slackness:
                                  // the optimal face is the feasible α ≥ 0 on these generators)
};

AlgebraicEnd algebraic_end(ExactSimplex& lp, const std::vector<geom::Root>& c, bool want_tight) {
  AlgebraicEnd out;
  out.bounded = lp.maximize_root(c, &out.ray) == ExactSimplex::Result::Optimal;
  out.x = lp.point();
  if (!out.bounded) {
    return out;
  }
  for (std::size_t j = 0; j < c.size(); ++j) {
    if (out.x[j] != 0) {
      out.value += c[j] * FT(out.x[j]);
    }
  }
  if (want_tight) {
    out.tight.resize(c.size());
    for (std::size_t j = 0; j < c.size(); ++j) {
      out.tight[j] = out.x[j] != 0 || detail::is_zero(lp.reduced_cost_root(c, j));
    }
  }
  return out;
}

// a finite bound b: in s when rational, else in s_root
void set_bound(const geom::Root& b, std::optional<FT>& s, std::optional<geom::Root>& s_root) {
  if (const std::optional<FT> r = geom::rational_value(b)) {
    s = *r;
  } else {
    s_root = b;
  }
}

// the bounds; false when the force rows have no solution α ≥ 0 (an empty region)
bool algebraic_bounds(const Scene& scene, EquilibriumRegion& region, const LoadResultants& ld) {
  region.algebraic = true;
  const AlgebraicEdges X = algebraic_edges(scene, region.edges);
  const std::size_t k = X.m.size();
  std::vector<std::size_t> ids(k);
  for (std::size_t j = 0; j < k; ++j) {
    ids[j] = j;
  }
  ExactSimplex lp = force_lp(X, ids, ld.R_W);
  if (!lp.find_feasible()) {
    return false;
  }
  // s_lo − m_F = min Σ α m = −max Σ α (−m), s_hi − m_F = max Σ α m
  std::vector<geom::Root> neg(k);
  for (std::size_t j = 0; j < k; ++j) {
    neg[j] = -X.m[j];
  }
  auto store = [&](const AlgebraicEnd& end, const geom::Root& moment, std::optional<FT>& s,
                   std::optional<geom::Root>& s_root, EdgeCombination& at) {
    set_bound(moment + ld.m_F_exact(), s, s_root);  // m_F exact (irrational force points)
    for (std::size_t j = 0; j < k; ++j) {
      if (end.x[j] != 0) {
        at.push_back({j, FT(end.x[j])});
      }
    }
  };
  const AlgebraicEnd lo = algebraic_end(lp, neg, false);
  if (lo.bounded) {
    store(lo, -lo.value, region.s_lo, region.s_lo_root, region.at_lo);
  }
  const AlgebraicEnd hi = algebraic_end(lp, X.m, false);
  if (hi.bounded) {
    store(hi, hi.value, region.s_hi, region.s_hi_root, region.at_hi);
  }
  return true;
}

// --- the field path (Scene::has_root_normals) ---
// The edge directions e_j = n ± μ t of a contact with an algebraic normal are algebraic, so are the force rows
// Σ α e = R, the basic solutions α and the moments: everything lives in scene_field(scene). Each strip end is
// the field simplex over the two force rows with the moments as objective; the per-CG witness reduces, as on
// the algebraic-point path, to those ends and to the force rows' maximal-support point, which in the plane
// follows from the cone's geometry (force_support_point).

struct FieldEdges {
  using Interval = CGAL::Interval_nt<false>;
  std::vector<geom::RootPoint> e;  // e_j on scene_field(scene)
  std::vector<geom::Root> m;       // m_j = C_j × e_j on scene_field(scene)
  std::vector<std::array<Interval, 3>> approx;  // enclosures of e_x, e_y, m (the strip ends' filter)
};

FieldEdges field_edges(const Scene& scene, const std::vector<ConeEdge>& E) {
  const geom::FieldPtr field = scene_field(scene);
  FieldEdges X;
  X.e.reserve(E.size());
  X.m.reserve(E.size());
  for (const ConeEdge& edge : E) {
    const geom::RootPoint e = edge.e_root(scene);
    const geom::RootPoint C = scene.contacts[edge.contact].point_root();
    geom::RootPoint ef{geom::in_field(e.x, field), geom::in_field(e.y, field)};
    geom::Root m = geom::in_field(C.x, field) * ef.y - geom::in_field(C.y, field) * ef.x;
    field_normalize(ef.x);
    field_normalize(ef.y);
    field_normalize(m);
    X.approx.push_back({FieldEdges::Interval(geom::to_interval(ef.x)), FieldEdges::Interval(geom::to_interval(ef.y)),
                        FieldEdges::Interval(geom::to_interval(m))});
    X.e.push_back(std::move(ef));
    X.m.push_back(std::move(m));
  }
  return X;
}

// one strip end over the generators ids: max Σ α_i c_i (c = sign·m) over {α ≥ 0 : Σ α e = R}
struct FieldEnd {
  SimplexSolution::Status status = SimplexSolution::Status::Infeasible;
  geom::Root value;              // the maximum, when Optimal
  std::vector<geom::Root> x;     // an optimal vertex, when Optimal (one entry per id)
  std::vector<bool> tight;       // when Optimal: reduced cost 0 (the optimal face: α ≥ 0 on these balancing R)
  std::vector<geom::Root> ray;   // when Unbounded: Σ ray e = 0, ray ≥ 0, Σ ray c > 0
};

// The common case fast: a basis {p, q} proposed by the simplex in floating point, certified exactly — the
// primal α_p, α_q ≥ 0 (Cramer on R = α_p e_p + α_q e_q) and every reduced cost y·e_j − c_j ≥ 0 for the dual
// y of the basis (y·e_p = c_p, y·e_q = c_q), by intervals, exactly where they cannot decide. Weak duality
// makes it optimal. nullopt when the proposal is not a 2-column basis or fails a check.
std::optional<FieldEnd> certified_end(const FieldEdges& X, const std::vector<std::size_t>& ids, const Vector2& R_W,
                                      int sign) {
  using geom::Root;
  using Interval = FieldEdges::Interval;
  const std::size_t k = ids.size();
  if (k < 2 || X.approx.size() != X.m.size()) {
    return std::nullopt;
  }
  std::vector<FieldRow<double>> rows(2);
  std::vector<double> c(k);
  for (std::size_t i = 0; i < k; ++i) {
    const auto& a = X.approx[ids[i]];
    rows[0].a.push_back(CGAL::to_double(a[0]));
    rows[1].a.push_back(CGAL::to_double(a[1]));
    c[i] = sign * CGAL::to_double(a[2]);
  }
  rows[0].b = CGAL::to_double(R_W.x());
  rows[1].b = CGAL::to_double(R_W.y());
  const FieldSolution<double> d = field_simplex_maximize<double>(k, rows, c, 4 * k + 32);
  if (d.stopped || d.status != SimplexSolution::Status::Optimal || d.basis.size() != 2 || d.basis[0] >= k ||
      d.basis[1] >= k) {
    return std::nullopt;
  }
  const std::size_t p = d.basis[0], q = d.basis[1];
  const geom::RootPoint &ep = X.e[ids[p]], &eq = X.e[ids[q]];
  const Root det = ep.x * eq.y - ep.y * eq.x;
  if (detail::is_zero(det)) {
    return std::nullopt;
  }
  const Root ap = (R_W.x() * eq.y - R_W.y() * eq.x) / det, aq = (ep.x * R_W.y() - ep.y * R_W.x()) / det;
  if (CGAL::is_negative(ap) || CGAL::is_negative(aq)) {
    return std::nullopt;
  }
  const Root cp = X.m[ids[p]] * sign, cq = X.m[ids[q]] * sign;
  Root yx = (cp * eq.y - cq * ep.y) / det, yy = (ep.x * cq - eq.x * cp) / det;
  field_normalize(yx);
  field_normalize(yy);
  FieldEnd out;
  out.tight.assign(k, false);
  std::vector<std::size_t> undecided;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const Interval Yx(geom::to_interval(yx)), Yy(geom::to_interval(yy));
    for (std::size_t i = 0; i < k; ++i) {
      const auto& a = X.approx[ids[i]];
      const Interval z = Yx * a[0] + Yy * a[1] - (sign > 0 ? a[2] : -a[2]);
      if (!(z.inf() > 0)) {
        undecided.push_back(i);
      }
    }
  }
  for (std::size_t i : undecided) {
    const geom::RootPoint& e = X.e[ids[i]];
    const Root z = yx * e.x + yy * e.y - X.m[ids[i]] * sign;
    if (CGAL::is_negative(z)) {
      return std::nullopt;
    }
    out.tight[i] = detail::is_zero(z);
  }
  out.status = SimplexSolution::Status::Optimal;
  out.x.assign(k, Root(0));
  out.x[p] = ap;
  out.x[q] = aq;
  out.value = ap * cp + aq * cq;
  return out;
}

// max Σ α_i sign·m_i over {α ≥ 0 on the generators ids : Σ α e = R}: certified_end, else the field simplex
FieldEnd field_end(const FieldEdges& X, const std::vector<std::size_t>& ids, const Vector2& R_W, int sign) {
  if (std::optional<FieldEnd> fast = certified_end(X, ids, R_W, sign)) {
    return std::move(*fast);
  }
  std::vector<FieldRow<geom::Root>> rows(2);
  std::vector<geom::Root> c;
  c.reserve(ids.size());
  for (std::size_t j : ids) {
    c.push_back(X.m[j] * sign);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    rows[i].a.reserve(ids.size());
    for (std::size_t j : ids) {
      rows[i].a.push_back(i == 0 ? X.e[j].x : X.e[j].y);
    }
    rows[i].b = geom::Root(i == 0 ? R_W.x() : R_W.y());
  }
  FieldSolution<geom::Root> sol = field_simplex_maximize<geom::Root>(ids.size(), rows, c);
  FieldEnd out;
  out.status = sol.status;
  out.value = std::move(sol.value);
  out.x = std::move(sol.x);
  out.ray = std::move(sol.ray);
  for (const geom::Root& z : sol.reduced) {
    out.tight.push_back(detail::is_zero(z));
  }
  return out;
}

// the bounds and their certificates; false when the force rows have no solution α ≥ 0 (an empty region)
bool field_bounds(const Scene& scene, EquilibriumRegion& region, const LoadResultants& ld) {
  using Status = SimplexSolution::Status;
  region.algebraic = true;
  const FieldEdges X = field_edges(scene, region.edges);
  const std::size_t k = X.m.size();
  std::vector<std::size_t> ids(k);
  for (std::size_t j = 0; j < k; ++j) {
    ids[j] = j;
  }
  // s_lo − m_F = min Σ α m = −max Σ α (−m), s_hi − m_F = max Σ α m
  const FieldEnd lo = field_end(X, ids, ld.R_W, -1);
  if (lo.status == Status::Infeasible) {
    return false;
  }
  const FieldEnd hi = field_end(X, ids, ld.R_W, +1);
  auto store = [&](const FieldEnd& end, const geom::Root& moment, std::optional<FT>& s,
                   std::optional<geom::Root>& s_root, EdgeCombinationRoot& at) {
    set_bound(moment + ld.m_F_exact(), s, s_root);  // m_F exact (irrational force points)
    for (std::size_t j = 0; j < k; ++j) {
      if (!detail::is_zero(end.x[j])) {
        at.push_back({j, end.x[j]});
      }
    }
  };
  if (lo.status == Status::Optimal) {
    store(lo, -lo.value, region.s_lo, region.s_lo_root, region.at_lo_root);
  }
  if (hi.status == Status::Optimal) {
    store(hi, hi.value, region.s_hi, region.s_hi_root, region.at_hi_root);
  }
  return true;
}

// the region's kind from its bounds (NT: FT on the rational path, Root on the algebraic one)
template <class NT>
EquilibriumRegion::Kind kind_of(const std::optional<NT>& lo, const std::optional<NT>& hi, bool L_zero) {
  using Kind = EquilibriumRegion::Kind;
  if (L_zero) {
    // s(G) ≡ 0: every CG or none
    bool ok = (!lo || !CGAL::is_positive(*lo)) && (!hi || !CGAL::is_negative(*hi));
    return ok ? Kind::Plane : Kind::Empty;
  }
  if (!lo && !hi) {
    return Kind::Plane;
  }
  if (!lo || !hi) {
    return Kind::HalfPlane;
  }
  return *lo == *hi ? Kind::Line : Kind::Strip;
}

}  // namespace


EquilibriumRegion equilibrium_region(const Scene& scene) {
  POISE_CHECK_ARG(scene.contacts.size() <= limits::max_contacts,
                  "the scene has " + std::to_string(scene.contacts.size()) + " contacts, more than the limit of " +
                      std::to_string(limits::max_contacts));
  EquilibriumRegion region;
  const LoadResultants ld = load_resultants(scene);
  region.L_W = ld.L_W;
  region.R_W = ld.R_W;
  region.m_F = ld.m_F;
  region.m_F_root = ld.m_F_root;
  region.edges = cone_edges(scene);
  const bool L_zero = detail::is_zero(ld.L_W.squared_length());
  if (scene.has_root_normals()) {
    // never the rational stand-ins n_W, p_WC: edges, moments and certificates in the scene's field
    region.kind = field_bounds(scene, region, ld) ? kind_of(region.lo(), region.hi(), L_zero)
                                                  : EquilibriumRegion::Kind::Empty;
    return region;
  }
  if (scene.has_root_points()) {
    // never the rational stand-ins p_WC: the moments in the scene's field
    region.kind = algebraic_bounds(scene, region, ld) ? kind_of(region.lo(), region.hi(), L_zero)
                                                      : EquilibriumRegion::Kind::Empty;
    return region;
  }
  // s_lo − m_F = min Σ α m, s_hi − m_F = max Σ α m = −min Σ α (−m)
  EdgeData D(scene, region.edges);
  End lo = strip_end(D, ld.R_W, +1);
  if (!lo.feasible) {
    region.kind = EquilibriumRegion::Kind::Empty;
    return region;
  }
  End hi = strip_end(D, ld.R_W, -1);
  if (lo.value) {
    region.s_lo = *lo.value + ld.m_F;
    region.at_lo = std::move(lo.comb);
  }
  if (hi.value) {
    region.s_hi = -*hi.value + ld.m_F;
    region.at_hi = std::move(hi.comb);
  }
  region.kind = kind_of(region.s_lo, region.s_hi, L_zero);
  return region;
}


namespace {

// SupportMethod::Interior: α⁰ = λ α_lo + (1 − λ) α_hi balances the load at the moment v (λ ∈ (0, 1) strictly
// inside the strip, so α⁰ > 0 on the union of the two certificates' generators); three of them with
// independent columns B give the null-space direction w = 𝟙 − (B⁻¹ A 𝟙 on B), A w = 0, and α⁰ + ε w > 0 for
// a small rational ε: every generator positive. false when the certificates have no three independent
// generators (their columns span a plane: e.g. frictionless contacts with normals along R).
bool interior_point(const EquilibriumRegion& region, const std::vector<std::array<FT::ET, 3>>& cols, const FT& v,
                    std::vector<FT::ET>& alpha) {
  using ET = FT::ET;
  if (region.kind != EquilibriumRegion::Kind::Strip || !region.s_lo || !region.s_hi) {
    return false;
  }
  const std::size_t m = cols.size();
  const ET v_lo = CGAL::exact(*region.s_lo - region.m_F), v_hi = CGAL::exact(*region.s_hi - region.m_F);
  const ET ve = CGAL::exact(v);
  const ET lambda = (v_hi - ve) / (v_hi - v_lo);
  if (lambda <= 0 || lambda >= 1) {
    return false;
  }
  std::vector<ET> a0(m, ET(0));
  for (const auto& [j, x] : region.at_lo) {
    a0[j] += lambda * CGAL::exact(x);
  }
  for (const auto& [j, x] : region.at_hi) {
    a0[j] += (1 - lambda) * CGAL::exact(x);
  }
  std::vector<std::size_t> supp;
  for (std::size_t j = 0; j < m; ++j) {
    if (a0[j] > 0) {
      supp.push_back(j);
    }
  }
  // three generators of the support with det ≠ 0
  auto det3 = [&](std::size_t p, std::size_t q, std::size_t r) {
    const auto &a = cols[p], &b = cols[q], &c = cols[r];
    return ET(a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) +
              c[0] * (a[1] * b[2] - a[2] * b[1]));
  };
  std::array<std::size_t, 3> B{};
  ET det = 0;
  for (std::size_t i = 0; i < supp.size() && det == 0; ++i) {
    for (std::size_t j = i + 1; j < supp.size() && det == 0; ++j) {
      for (std::size_t l = j + 1; l < supp.size() && det == 0; ++l) {
        det = det3(supp[i], supp[j], supp[l]);
        B = {supp[i], supp[j], supp[l]};
      }
    }
  }
  if (det == 0) {
    return false;
  }
  // A 𝟙 over the generators outside B; w_B = −B⁻¹ (that sum) by Cramer's rule, w = 1 elsewhere
  std::array<ET, 3> rhs{0, 0, 0};
  for (std::size_t j = 0; j < m; ++j) {
    if (j != B[0] && j != B[1] && j != B[2]) {
      for (std::size_t i = 0; i < 3; ++i) {
        rhs[i] -= cols[j][i];
      }
    }
  }
  std::array<ET, 3> wB;
  for (std::size_t c = 0; c < 3; ++c) {
    std::array<std::array<ET, 3>, 3> M{cols[B[0]], cols[B[1]], cols[B[2]]};
    M[c] = rhs;
    const auto &a = M[0], &b = M[1], &d = M[2];
    wB[c] = ET(a[0] * (b[1] * d[2] - b[2] * d[1]) - b[0] * (a[1] * d[2] - a[2] * d[1]) +
               d[0] * (a[1] * b[2] - a[2] * b[1])) /
            det;
  }
  // ε = min(1, half the smallest a0_B / |w_B| over w_B < 0)
  ET eps = 1;
  for (std::size_t c = 0; c < 3; ++c) {
    if (wB[c] < 0) {
      const ET r = a0[B[c]] / (-2 * wB[c]);
      if (r < eps) {
        eps = r;
      }
    }
  }
  alpha = a0;
  for (std::size_t j = 0; j < m; ++j) {
    alpha[j] += eps;
  }
  for (std::size_t c = 0; c < 3; ++c) {
    alpha[B[c]] += eps * (wB[c] - 1);  // w_B instead of 1 on the basis
  }
  return true;
}

}  // namespace


namespace {

// maximal-support witness; then drop contacts that can only carry load on a cone edge, until either no
// loaded contact is saturated (not saturated: false) or the balance becomes infeasible (saturated: true,
// `alpha` the first witness). solve(allowed, alpha) is a maximal-support point over the allowed edges.
template <class NT, class Solve>
bool saturation_search(const std::vector<ConeEdge>& edges, std::size_t n, const Solve& solve,
                       std::vector<NT>& alpha) {
  std::vector<bool> allowed(edges.size(), true);
  std::vector<NT> first;
  bool have_first = false;
  while (true) {
    if (!solve(allowed, alpha)) {
      POISE_ASSERT(have_first);  // the full problem is feasible inside the region
      alpha = first;
      return true;
    }
    if (!have_first) {
      first = alpha;
      have_first = true;
    }
    // per-contact count of positive edges among the frictional ones
    std::vector<int> pos(n, 0);
    for (std::size_t j = 0; j < edges.size(); ++j) {
      const ConeEdge& e = edges[j];
      if (e.side != 0 && CGAL::is_positive(alpha[j])) {
        ++pos[e.contact];
      }
    }
    bool saturated = false;
    for (std::size_t j = 0; j < edges.size(); ++j) {
      const ConeEdge& e = edges[j];
      if (e.side != 0 && pos[e.contact] == 1) {
        saturated = true;
        // a saturated contact must be unloaded in any unsaturated equilibrium: remove both its edges
        allowed[j] = false;
      }
    }
    if (!saturated) {
      return false;
    }
  }
}

// an end of the rational force rows (algebraic points) in the field path's form
FieldEnd field_end_of(const AlgebraicEnd& end) {
  FieldEnd out;
  out.status = end.bounded ? SimplexSolution::Status::Optimal : SimplexSolution::Status::Unbounded;
  out.value = end.value;
  out.tight = end.tight;
  out.x.assign(end.x.size(), geom::Root(0));
  for (std::size_t i = 0; i < end.x.size(); ++i) {
    if (end.x[i] != 0) out.x[i] = FT(end.x[i]);
  }
  out.ray.assign(end.ray.size(), geom::Root(0));
  for (std::size_t i = 0; i < end.ray.size(); ++i) {
    if (end.ray[i] != 0) out.ray[i] = FT(end.ray[i]);
  }
  return out;
}

// a maximal-support point of the force rows on a set of generators, and its moment Σ α m
struct SupportPoint {
  bool ok = false;
  std::vector<geom::Root> alpha;
  geom::Root moment;
};

// The moment step of WitnessCache::Impl::witness_point on either path: lo, hi the ends of the force
// rows over the generators ids (feasible; index i of x, ray, tight is generator ids[i]), m the moments of all
// generators, support(on) the force rows' maximal-support point on the generators `on` (a SupportPoint).
template <class Support>
bool support_at_moment(const std::vector<geom::Root>& m, const std::vector<std::size_t>& ids, const FieldEnd& lo,
                       const FieldEnd& hi, const geom::Root& v, const Support& support, const std::vector<bool>& allowed,
                       std::vector<geom::Root>& alpha) {
  using geom::Root;
  using Status = SimplexSolution::Status;
  const std::size_t ne = m.size(), k = ids.size();
  const CGAL::Comparison_result clo = lo.status == Status::Optimal ? geom::compare(v, -lo.value) : CGAL::LARGER;
  const CGAL::Comparison_result chi = hi.status == Status::Optimal ? geom::compare(v, hi.value) : CGAL::SMALLER;
  if (clo == CGAL::SMALLER || chi == CGAL::LARGER) {
    return false;
  }
  if (clo == CGAL::EQUAL || chi == CGAL::EQUAL) {
    // the end's optimal face: the balances on the generators of zero reduced cost (constant moment v)
    const FieldEnd& end = clo == CGAL::EQUAL ? lo : hi;
    std::vector<bool> face(ne, false);
    for (std::size_t i = 0; i < k; ++i) {
      face[ids[i]] = end.tight[i];
    }
    const SupportPoint& sp = support(face);
    POISE_ASSERT(sp.ok);  // the end's optimal vertex is such a balance
    alpha = sp.alpha;
    return true;
  }
  const SupportPoint& sp = support(allowed);
  POISE_ASSERT(sp.ok);
  alpha = sp.alpha;
  const Root& v0 = sp.moment;
  const CGAL::Comparison_result c0 = geom::compare(v0, v);
  if (c0 == CGAL::EQUAL) {
    return true;
  }
  const FieldEnd& end = c0 == CGAL::SMALLER ? hi : lo;  // the end beyond v
  if (end.status == Status::Optimal) {
    // α = t α⁰ + (1 − t) x_end at the moment v: t = (v_end − v)/(v_end − v0) ∈ (0, 1)
    const Root v_end = c0 == CGAL::SMALLER ? hi.value : -lo.value;
    const Root t = (v_end - v) / (v_end - v0);
    for (std::size_t j = 0; j < ne; ++j) {
      alpha[j] *= t;
    }
    for (std::size_t i = 0; i < k; ++i) {
      if (!detail::is_zero(end.x[i])) {
        alpha[ids[i]] += (Root(1) - t) * end.x[i];
      }
    }
  } else {
    // α = α⁰ + τ β with the ray β (Σ β e = 0, its moment of the sign of v − v0): τ > 0
    Root mb;
    for (std::size_t i = 0; i < k; ++i) {
      if (!detail::is_zero(end.ray[i])) {
        mb += m[ids[i]] * end.ray[i];
      }
    }
    const Root tau = (v - v0) / mb;
    for (std::size_t i = 0; i < k; ++i) {
      if (!detail::is_zero(end.ray[i])) {
        alpha[ids[i]] += tau * end.ray[i];
      }
    }
  }
  return true;
}

// The two ends of the force rows over the generators ids (feasible = false: no balance α ≥ 0 on them).
struct ForceEnds {
  bool feasible = false;
  FieldEnd lo, hi;
};

// A maximal-support point of {α ≥ 0 on the allowed edges : Σ α e = R, Σ α m = v} on an algebraic scene, from
// the force LP alone: its moment range [v_lo, v_hi] (Root ends). v outside: none. v at an end: the
// equilibria are that end's optimal face, the balances of the forces on its tight generators (the moment is
// constant there), a rational problem. v strictly inside: a generator that carries load in some balance α'
// of the forces does so at the moment v too (mix α' with a balance whose moment lies beyond v), so the
// support is the force rows' maximal one; its point α⁰ is moved to the moment v along the segment to the end
// beyond v (or along a ray of the force rows when that end is infinite): α is then irrational in general.
// These are the ends (CG-independent); support_at_moment is the step at v.
ForceEnds algebraic_ends(const AlgebraicEdges& X, const std::vector<std::size_t>& ids, const Vector2& R_W) {
  using geom::Root;
  const std::size_t k = ids.size();
  ExactSimplex lp = force_lp(X, ids, R_W);
  ForceEnds out;
  if (!lp.find_feasible()) {
    return out;
  }
  std::vector<Root> m(k), neg(k);
  for (std::size_t i = 0; i < k; ++i) {
    m[i] = X.m[ids[i]];
    neg[i] = -m[i];
  }
  // in this order: the second end starts from the first one's basis
  out.lo = field_end_of(algebraic_end(lp, neg, true));
  out.hi = field_end_of(algebraic_end(lp, m, true));
  out.feasible = true;
  return out;
}

// the rational force rows' maximal-support point (rational α) on a set of generators
bool algebraic_support(const AlgebraicEdges& X, const std::vector<bool>& on, const Vector2& R_W,
                       std::vector<geom::Root>& out) {
  const auto& Re = CGAL::exact(R_W);
  const std::array<FT::ET, 2> b{Re.x(), Re.y()};
  std::vector<FT> a;
  if (!max_support_point_lp<2>(X.e, on, b, a)) {
    return false;
  }
  out.assign(X.m.size(), geom::Root(0));
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] = a[j];
  }
  return true;
}

// A maximal-support point of {α ≥ 0 on the allowed edges : Σ α e = R} with algebraic e (2 rows): the
// generators that carry load in some balance are those in the smallest face F of K = cone(e) containing R.
// With P = R^⊥ (R ≠ 0): if every generator lies on one side of the line of R (P·e ≥ 0, or ≤ 0), then P
// exposes F = K ∩ line(R): the generators along ±R (balances need one along +R); otherwise generators lie
// strictly on both sides, so R, when in K, is interior and every generator can carry load. The point is then
// ε 𝟙 + β with Σ β e = R − ε E (E = Σ e) on two generators of a basis in which R's coefficients are positive
// where E's are, ε small. R = 0 (a cone of balances): rounds of the field simplex. O(k) for R ≠ 0.
bool force_support_point(const std::vector<geom::RootPoint>& e, const std::vector<bool>& allowed,
                         const geom::RootPoint& R, std::vector<geom::Root>& alpha) {
  using geom::Root;
  const std::size_t ne = e.size();
  auto cr = [](const geom::RootPoint& a, const geom::RootPoint& b) { return a.x * b.y - a.y * b.x; };
  auto dot = [](const geom::RootPoint& a, const geom::RootPoint& b) { return a.x * b.x + a.y * b.y; };
  alpha.assign(ne, Root(0));
  const std::vector<std::size_t> ids = allowed_ids(allowed);
  if (detail::is_zero(R.x) && detail::is_zero(R.y)) {
    // α = 0 balances; add the optimum of max Σ_U α (Σ_U α ≤ 1) over the generators U not yet loaded until
    // it is 0: the sum of balances is one, and every generator that can carry load does
    const std::size_t k = ids.size();
    std::vector<bool> loaded(k, false);
    while (true) {
      std::vector<FieldRow<Root>> rows(3);
      std::vector<Root> c(k, Root(0));
      bool any = false;
      for (std::size_t i = 0; i < k; ++i) {
        rows[0].a.push_back(e[ids[i]].x);
        rows[1].a.push_back(e[ids[i]].y);
        rows[2].a.push_back(Root(loaded[i] ? 0 : 1));
        c[i] = rows[2].a.back();
        any = any || !loaded[i];
      }
      if (!any) {
        break;
      }
      rows[2].rel = SimplexRow::Rel::Le;
      rows[2].b = Root(1);
      const FieldSolution<Root> sol = field_simplex_maximize<Root>(k, rows, c);
      POISE_ASSERT(sol.status == SimplexSolution::Status::Optimal);
      if (detail::is_zero(sol.value)) {
        break;
      }
      for (std::size_t i = 0; i < k; ++i) {
        if (CGAL::is_positive(sol.x[i])) {
          loaded[i] = true;
          alpha[ids[i]] += sol.x[i];
        }
      }
    }
    return true;
  }
  std::optional<std::size_t> left, right, along;  // nearest to R on either side; a generator along +R
  for (std::size_t j : ids) {
    const CGAL::Sign s = CGAL::sign(cr(R, e[j]));
    if (s == CGAL::ZERO) {
      if (!along && CGAL::is_positive(dot(R, e[j]))) {
        along = j;
      }
    } else if (s == CGAL::POSITIVE) {
      if (!left || CGAL::is_positive(cr(e[j], e[*left]))) {
        left = j;
      }
    } else if (!right || CGAL::is_negative(cr(e[j], e[*right]))) {
      right = j;
    }
  }
  if (!left || !right) {
    // F = K ∩ line(R): the generators along ±R, e_j = c_j R; α_j = ε off `along`, α_along = (1 − ε S)/c_along
    if (!along) {
      return false;
    }
    const Root RR = dot(R, R);
    Root S;
    std::vector<std::size_t> line;
    for (std::size_t j : ids) {
      if (detail::is_zero(cr(R, e[j])) && j != *along) {
        line.push_back(j);
        S += dot(R, e[j]) / RR;
      }
    }
    const Root eps = CGAL::is_positive(S) ? Root(1) / (S * 2) : Root(1);
    for (std::size_t j : line) {
      alpha[j] = eps;
    }
    alpha[*along] = (Root(1) - eps * S) / (dot(R, e[*along]) / RR);
    return true;
  }
  geom::RootPoint E{Root(0), Root(0)};
  for (std::size_t j : ids) {
    E.x += e[j].x;
    E.y += e[j].y;
  }
  // a basis (a, b) with R = x e_a + y e_b, x > 0, y ≥ 0, and E's coefficient on b ≤ 0 where y = 0
  std::size_t a = *right, b = *left;
  if (!CGAL::is_positive(cr(e[a], e[b]))) {
    // the nearest generators span π or more: R is in K only along a generator (else it lies outside); then
    // the side of E decides the partner (E's coefficient on it ≤ 0)
    if (!along) {
      return false;
    }
    a = *along;
    b = CGAL::is_positive(cr(R, E)) ? *right : *left;
  }
  const Root d = cr(e[a], e[b]);
  const Root x = cr(R, e[b]) / d, y = cr(e[a], R) / d;
  const Root u = cr(E, e[b]) / d, w = cr(e[a], E) / d;
  Root eps(1);
  if (CGAL::is_positive(u) && x < eps * u * 2) {
    eps = x / (u * 2);
  }
  if (CGAL::is_positive(w) && y < eps * w * 2) {
    eps = y / (w * 2);
  }
  for (std::size_t j : ids) {
    alpha[j] = eps;
  }
  alpha[a] += x - eps * u;
  alpha[b] += y - eps * w;
  return true;
}

// algebraic_ends with algebraic force rows (irrational contact normals): the moment range by the field
// simplex; the faces and the interior by force_support_point
ForceEnds field_ends(const FieldEdges& X, const std::vector<std::size_t>& ids, const Vector2& R_W) {
  ForceEnds out;
  out.lo = field_end(X, ids, R_W, -1);
  if (out.lo.status == SimplexSolution::Status::Infeasible) {
    return out;
  }
  out.hi = field_end(X, ids, R_W, +1);
  out.feasible = true;
  return out;
}

}  // namespace

// The CG-independent parts of the algebraic witness: the edges once, the ends and the force rows'
// maximal-support points per set of generators (deterministic functions of that set, so reusing them
// leaves the witness unchanged).
struct WitnessCache::Impl {
  bool filled = false;
  bool root_normals = false;
  std::size_t n_edges = 0;
  Vector2 R_W;
  AlgebraicEdges A;  // rational force rows (irrational points only)
  FieldEdges X;      // the edges as Root columns either way
  geom::RootPoint R{geom::Root(0), geom::Root(0)};
  std::map<std::vector<bool>, ForceEnds> ends;  // by allowed set
  std::map<std::vector<bool>, SupportPoint> supports;  // by generator set

  void fill(const Scene& scene, const EquilibriumRegion& region) {
    if (filled) {
      POISE_CHECK_ARG(region.edges.size() == n_edges && region.R_W == R_W,
                      "equilibrium_at: the witness cache belongs to another region (" + std::to_string(n_edges) +
                          " edges, found " + std::to_string(region.edges.size()) + ")");
      return;
    }
    root_normals = scene.has_root_normals();
    if (root_normals) {
      X = field_edges(scene, region.edges);
    } else {
      A = algebraic_edges(scene, region.edges);
      X.m = A.m;
      for (const auto& e : A.e) {
        X.e.push_back({geom::Root(FT(e[0])), geom::Root(FT(e[1]))});
      }
    }
    n_edges = region.edges.size();
    R_W = region.R_W;
    R = {geom::Root(R_W.x()), geom::Root(R_W.y())};
    filled = true;
  }

  const ForceEnds& ends_of(const std::vector<bool>& allowed) {
    auto it = ends.find(allowed);
    if (it == ends.end()) {
      const std::vector<std::size_t> ids = allowed_ids(allowed);
      it = ends.emplace(allowed, root_normals ? field_ends(X, ids, R_W) : algebraic_ends(A, ids, R_W)).first;
    }
    return it->second;
  }

  const SupportPoint& support(const std::vector<bool>& on) {
    auto it = supports.find(on);
    if (it == supports.end()) {
      SupportPoint p;
      p.ok = root_normals ? force_support_point(X.e, on, R, p.alpha) : algebraic_support(A, on, R_W, p.alpha);
      if (p.ok) {
        for (std::size_t j = 0; j < p.alpha.size(); ++j) {
          if (!detail::is_zero(p.alpha[j])) {
            p.moment += X.m[j] * p.alpha[j];
          }
        }
      }
      it = supports.emplace(on, std::move(p)).first;
    }
    return it->second;
  }

  // a maximal-support point of {α ≥ 0 on the allowed edges : Σ α e = R, Σ α m = v} (algebraic_ends)
  bool witness_point(const std::vector<bool>& allowed, const geom::Root& v, std::vector<geom::Root>& alpha) {
    const ForceEnds& e = ends_of(allowed);
    if (!e.feasible) {
      return false;
    }
    auto sup = [this](const std::vector<bool>& on) -> const SupportPoint& { return support(on); };
    return support_at_moment(X.m, allowed_ids(allowed), e.lo, e.hi, v, sup, allowed, alpha);
  }
};

WitnessCache::WitnessCache() : impl_(std::make_unique<Impl>()) {}
WitnessCache::~WitnessCache() = default;

namespace {

// equilibrium_at's witness on an algebraic scene (Interior is Simplex there); fills the *_root fields.
// Simplex: field_ends on irrational normals, algebraic_ends (rational force rows) else, through the cache.
void algebraic_witness(const Scene& scene, const EquilibriumRegion& region, const geom::Root& v, SupportMethod method,
                       WitnessCache::Impl& cache, EquilibriumVerdict& out) {
  using geom::Root;
  const std::size_t n = scene.contacts.size();
  cache.fill(scene, region);
  const FieldEdges& X = cache.X;
  std::vector<Root> alpha;
  if (method == SupportMethod::Enumeration) {
    std::vector<Col<Root>> cols;
    cols.reserve(X.m.size());
    for (std::size_t j = 0; j < X.m.size(); ++j) {
      cols.push_back({X.e[j].x, X.e[j].y, X.m[j]});
    }
    const Col<Root> b{Root(region.R_W.x()), Root(region.R_W.y()), v};
    out.friction_saturated = saturation_search<Root>(
        region.edges, n,
        [&](const std::vector<bool>& allowed, std::vector<Root>& a) {
          return max_support_point(cols, allowed, b, a);
        },
        alpha);
  } else {
    out.friction_saturated = saturation_search<Root>(
        region.edges, n,
        [&](const std::vector<bool>& allowed, std::vector<Root>& a) {
          return cache.witness_point(allowed, v, a);
        },
        alpha);
  }
  for (std::size_t j = 0; j < region.edges.size(); ++j) {
    const ConeEdge& e = region.edges[j];
    const Root& a = alpha[j];
    if (detail::is_zero(a)) {
      continue;
    }
    const std::size_t i = e.contact;
    out.f_root[i].x += a * X.e[j].x;
    out.f_root[i].y += a * X.e[j].y;
    out.normal_part_root[i] += a;
    if (e.side != 0) {
      out.tangent_part_root[i] += e.side > 0 ? a : -a;
    }
    out.active[i] = true;
  }
  const FT W2 = scene.weight() * scene.weight();
  for (std::size_t i = 0; i < n; ++i) {
    const Contact& c = scene.contacts[i];
    out.tangent_part_root[i] *= c.mu;
    // (f·n̂)² = (a |n|²)² / |n|² = a² |n|², with the exact n·n (rational also for an algebraic normal)
    out.nu_squared_root[i] = out.normal_part_root[i] * out.normal_part_root[i] * (c.normal_squared_length() / W2);
  }
}

}  // namespace


EquilibriumVerdict equilibrium_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG,
                                  SupportMethod method) {
  WitnessCache cache;  // this call's: the saturation search still shares ends between its rounds
  return equilibrium_at(scene, region, p_WG, method, cache);
}

EquilibriumVerdict equilibrium_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG,
                                  SupportMethod method, WitnessCache& cache) {
  EquilibriumVerdict out;
  const std::size_t n = scene.contacts.size();
  if (region.algebraic) {
    if (cache.impl().filled) {
      cache.impl().fill(scene, region);  // only checks: another region's cache refused wherever the CG lies
    }
    out.f_root.assign(n, geom::RootPoint{geom::Root(0), geom::Root(0)});
    out.normal_part_root.assign(n, geom::Root(0));
    out.tangent_part_root.assign(n, geom::Root(0));
    out.nu_squared_root.assign(n, geom::Root(0));
  } else {
    out.f_W.assign(n, Vector2(0, 0));
    out.normal_part.assign(n, FT(0));
    out.tangent_part.assign(n, FT(0));
    out.nu_squared.assign(n, FT(0));
  }
  out.active.assign(n, false);
  CGAL::Bounded_side side = region.side_of(p_WG);
  if (side == CGAL::ON_UNBOUNDED_SIDE) {
    if (region.kind == EquilibriumRegion::Kind::Empty) {
      out.reason = "no CG position is in equilibrium: the friction cones cannot balance the load";
    } else {
      out.reason = "the CG lies outside the equilibrium " + to_string(region.kind);
    }
    return out;
  }
  out.equilibrium = true;
  out.on_boundary = side == CGAL::ON_BOUNDARY || region.kind == EquilibriumRegion::Kind::Line;
  auto finish = [&out] {
    out.reason = out.friction_saturated ? "in equilibrium only with a contact force on a friction-cone edge"
                                        : "in equilibrium";
    if (out.on_boundary) {
      out.reason += " (on the boundary of the equilibrium region)";
    }
    return out;
  };
  if (region.algebraic) {  // v = s(G) − m_F exactly (m_F irrational at irrational force points)
    algebraic_witness(scene, region, region.s_of(p_WG) - region.m_F_exact(), method, cache.impl(), out);
    return finish();
  }
  const FT v = region.s_of(p_WG) - region.m_F;  // rational scene: m_F_root unset

  using ET = FT::ET;
  std::vector<std::array<ET, 3>> cols;
  cols.reserve(region.edges.size());
  for (const ConeEdge& e : region.edges) {
    cols.push_back(edge_exact(scene, e));
  }
  std::vector<FT> alpha;
  std::vector<ET> alpha_exact;
  const bool full_support = method == SupportMethod::Interior && side == CGAL::ON_BOUNDED_SIDE &&
                            interior_point(region, cols, v, alpha_exact);
  if (!full_support) {
    const std::array<ET, 3> b{CGAL::exact(region.R_W.x()), CGAL::exact(region.R_W.y()), CGAL::exact(v)};
    std::vector<Col<FT>> cols_ft;  // the enumeration's columns
    if (method == SupportMethod::Enumeration) {
      for (const auto& c : cols) {
        cols_ft.push_back({FT(c[0]), FT(c[1]), FT(c[2])});
      }
    }
    const Col<FT> b_ft{region.R_W.x(), region.R_W.y(), v};
    out.friction_saturated = saturation_search<FT>(
        region.edges, n,
        [&](const std::vector<bool>& allowed, std::vector<FT>& a) {
          return method == SupportMethod::Enumeration ? max_support_point(cols_ft, allowed, b_ft, a)
                                                      : max_support_point_lp<3>(cols, allowed, b, a);
        },
        alpha);
    alpha_exact.reserve(alpha.size());
    for (const FT& a : alpha) {
      alpha_exact.push_back(CGAL::exact(a));
    }
  }

  // contact forces from the edge coefficients, summed per contact on rationals (one lazy number per output)
  std::vector<std::array<ET, 4>> sums(n, {ET(0), ET(0), ET(0), ET(0)});  // f_x, f_y, normal, tangent part
  for (std::size_t j = 0; j < region.edges.size(); ++j) {
    const ConeEdge& e = region.edges[j];
    const ET& a = alpha_exact[j];
    if (a == 0) {
      continue;
    }
    auto& S = sums[e.contact];
    S[0] += a * cols[j][0];
    S[1] += a * cols[j][1];
    S[2] += a;
    if (e.side != 0) {
      S[3] += e.side > 0 ? a : ET(-a);
    }
    out.active[e.contact] = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (out.active[i]) {
      out.f_W[i] = Vector2(FT(sums[i][0]), FT(sums[i][1]));
      out.normal_part[i] = FT(sums[i][2]);
      out.tangent_part[i] = FT(ET(sums[i][3] * CGAL::exact(scene.contacts[i].mu)));
    }
  }
  const FT W2 = scene.weight() * scene.weight();
  for (std::size_t i = 0; i < n; ++i) {
    // (f·n̂)² = (a |n|²)² / |n|² = a² |n|²
    out.nu_squared[i] = out.normal_part[i] * out.normal_part[i] * scene.contacts[i].n_W.squared_length() / W2;
  }
  return finish();
}


std::string nu_text(const FT& nu_squared) {
  FT r;
  if (geom::exact_sqrt(nu_squared, r)) {
    return geom::to_rational_string(r);
  }
  return "sqrt(" + geom::to_rational_string(nu_squared) + ")";
}

std::string nu_text(const geom::Root& nu_squared) {
  if (const std::optional<FT> q = geom::rational_value(nu_squared)) {
    return nu_text(*q);
  }
  return "sqrt(" + geom::to_exact_string(nu_squared) + ")";
}

}  // namespace poise::stability
