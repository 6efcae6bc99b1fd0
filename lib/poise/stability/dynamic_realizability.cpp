#include "poise/stability/dynamic_realizability.hpp"

#include <algorithm>
#include <functional>

#include "poise/core/check.hpp"
#include "poise/stability/exact_rref.hpp"
#include "poise/stability/exact_simplex.hpp"

namespace poise::stability {

namespace {

using geom::cross;
using ET = FT::ET;
using Vec3 = std::array<FT, 3>;

FT dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// --- the scene at the CG: rows in CG twist coordinates u = (a_Gx, a_Gy, α) ---

struct Setup {
  const Scene& scene;
  Point2 G;
  FT m;
  std::vector<Vec3> rn, rt;  // a_C·n = rn·ζ_G, a_C·t = rt·ζ_G
  Vec3 w0{};                 // load wrench at G: (F_x, F_y, τ_G)
  Setup(const Scene& s, const Point2& p) : scene(s), G(p), m(s.mass) {}
};

Vec3 row_at(const Vector2& d, const Point2& C, const Point2& G) { return {d.x(), d.y(), cross(C - G, d)}; }

Setup make_setup(const Scene& scene, const Point2& G, const InertiaModel& inertia) {
  POISE_CHECK_ARG(CGAL::is_positive(scene.mass), "dynamic criterion: the mass must be positive");
  POISE_CHECK_ARG(!inertia.I_G || CGAL::is_positive(*inertia.I_G),
                  "dynamic criterion: the rotational inertia about the CG must be positive");
  Setup s(scene, G);
  for (const Contact& c : scene.contacts) {
    POISE_CHECK_ARG(!CGAL::is_zero(c.n_W.squared_length()), "contact " + c.id + ": zero normal");
    s.rn.push_back(row_at(c.n_W, c.p_WC, G));
    s.rt.push_back(row_at(c.t_W(), c.p_WC, G));
  }
  Vector2 F(0, -scene.weight());
  FT tau(0);
  for (const AppliedForce& a : scene.applied) {
    F = F + a.f_W;
    if (!a.at_cg) {
      tau += cross(a.p_WP - G, a.f_W);
    }
  }
  s.w0 = {F.x(), F.y(), tau};
  return s;
}

// force directions a start allows at each contact (0, 1 or 2 generators)
struct Generator {
  std::size_t contact;
  Vector2 f_W;  // unit-multiplier force
  Vec3 wrench;  // (f, (C − G) × f)
};

std::vector<Generator> generators(const Setup& s, const MotionStart& st) {
  std::vector<Generator> out;
  for (std::size_t i = 0; i < st.contacts.size(); ++i) {
    const Contact& c = s.scene.contacts[i];
    std::vector<Vector2> dirs;
    switch (st.contacts[i]) {
      case ContactStart::Separates: break;
      case ContactStart::Slides: dirs.push_back(c.n_W); break;
      case ContactStart::Sticks: dirs = {c.n_W + c.mu * c.t_W(), c.n_W - c.mu * c.t_W()}; break;
      case ContactStart::SlipsPositive: dirs.push_back(c.n_W - c.mu * c.t_W()); break;
      case ContactStart::SlipsNegative: dirs.push_back(c.n_W + c.mu * c.t_W()); break;
    }
    for (const Vector2& d : dirs) {
      out.push_back({i, d, row_at(d, c.p_WC, s.G)});
    }
  }
  return out;
}

// the status cone K of u: equalities p·u = 0 and strict inequalities p·u > 0
struct StatusCone {
  std::vector<Vec3> eq, pos;
};

StatusCone status_cone(const Setup& s, const MotionStart& st) {
  StatusCone k;
  for (std::size_t i = 0; i < st.contacts.size(); ++i) {
    switch (st.contacts[i]) {
      case ContactStart::Separates: k.pos.push_back(s.rn[i]); break;
      case ContactStart::Slides: k.eq.push_back(s.rn[i]); break;
      case ContactStart::Sticks:
        k.eq.push_back(s.rn[i]);
        k.eq.push_back(s.rt[i]);
        break;
      case ContactStart::SlipsPositive:
        k.eq.push_back(s.rn[i]);
        k.pos.push_back(s.rt[i]);
        break;
      case ContactStart::SlipsNegative: {
        k.eq.push_back(s.rn[i]);
        const Vec3& r = s.rt[i];
        k.pos.push_back({-r[0], -r[1], -r[2]});
        break;
      }
    }
  }
  return k;
}

// How the ω component of u is tied to the moment τ_G(α).
enum class OmegaCase { Known, Positive, Negative, Zero };

std::vector<ET> ets(const std::vector<FT>& v) {
  std::vector<ET> out;
  for (const FT& x : v) {
    out.push_back(CGAL::exact(x));
  }
  return out;
}

// One LP: variables α (one per generator), [ω_aux], t. u = (w0_F + Σ α F_k, Ω) with Ω = κ τ_G(α) (known),
// ±ω_aux (unknown, τ_G ≷ 0 strictly, ω_aux > 0), or 0 (unknown, τ_G = 0). Maximise t ≤ 1 over p·u ≥ t on
// the strict rows. Realizable iff max t > 0.
std::optional<DynamicStart> solve_case(const Setup& s, const MotionStart& st, const std::vector<Generator>& gens,
                                       const StatusCone& K, OmegaCase oc, const std::optional<FT>& kappa) {
  const std::size_t na = gens.size();
  const bool aux = oc == OmegaCase::Positive || oc == OmegaCase::Negative;
  const std::size_t iw = na, it = na + (aux ? 1 : 0), nv = it + 1;
  // u_k = u0_k + Σ U[k][j] x_j
  std::array<std::vector<FT>, 3> U;
  Vec3 u0{s.w0[0], s.w0[1], FT(0)};
  for (auto& r : U) {
    r.assign(nv, FT(0));
  }
  std::vector<FT> tau(nv, FT(0));  // τ_G(α) − τ0
  for (std::size_t j = 0; j < na; ++j) {
    U[0][j] = gens[j].wrench[0];
    U[1][j] = gens[j].wrench[1];
    tau[j] = gens[j].wrench[2];
  }
  const FT tau0 = s.w0[2];
  switch (oc) {
    case OmegaCase::Known:
      for (std::size_t j = 0; j < na; ++j) {
        U[2][j] = *kappa * tau[j];
      }
      u0[2] = *kappa * tau0;
      break;
    case OmegaCase::Positive: U[2][iw] = FT(1); break;
    case OmegaCase::Negative: U[2][iw] = FT(-1); break;
    case OmegaCase::Zero: break;
  }
  std::vector<SimplexRow> rows;
  using Rel = SimplexRow::Rel;
  auto add_row = [&](const std::vector<FT>& a, Rel rel, const FT& b) { rows.push_back({ets(a), rel, CGAL::exact(b)}); };
  auto functional = [&](const Vec3& p) {  // coefficients and constant of p·u
    std::vector<FT> a(nv, FT(0));
    for (std::size_t j = 0; j < nv; ++j) {
      a[j] = p[0] * U[0][j] + p[1] * U[1][j] + p[2] * U[2][j];
    }
    return std::make_pair(a, dot3(p, u0));
  };
  for (const Vec3& p : K.eq) {
    auto [a, c] = functional(p);
    add_row(a, Rel::Eq, -c);
  }
  for (const Vec3& p : K.pos) {
    auto [a, c] = functional(p);
    a[it] -= FT(1);
    add_row(a, Rel::Ge, -c);
  }
  if (aux) {
    // ω_aux ≥ t and ±τ_G ≥ t
    std::vector<FT> a(nv, FT(0));
    a[iw] = FT(1);
    a[it] = FT(-1);
    add_row(a, Rel::Ge, FT(0));
    std::vector<FT> b = tau;
    FT sg = oc == OmegaCase::Positive ? FT(1) : FT(-1);
    for (FT& v : b) {
      v *= sg;
    }
    b[it] = FT(-1);
    add_row(b, Rel::Ge, -sg * tau0);
  } else if (oc == OmegaCase::Zero) {
    add_row(tau, Rel::Eq, -tau0);
  }
  std::vector<FT> tmax(nv, FT(0));
  tmax[it] = FT(1);
  add_row(tmax, Rel::Le, FT(1));
  std::vector<ET> c(nv, ET(0));
  c[it] = ET(1);
  const SimplexSolution sol = simplex_maximize(nv, rows, c);
  if (sol.status != SimplexSolution::Status::Optimal || !(sol.value > 0)) {
    return std::nullopt;
  }
  // the witness: u = m ζ_G for κ = m / I_G
  DynamicStart d;
  d.start = st;
  d.f_W.assign(s.scene.contacts.size(), Vector2(0, 0));
  Vec3 u = u0;
  FT tauG = tau0;
  for (std::size_t j = 0; j < nv; ++j) {
    FT x(sol.x[j]);
    for (std::size_t k = 0; k < 3; ++k) {
      u[k] += U[k][j] * x;
    }
    tauG += tau[j] * x;
    if (j < na) {
      d.f_W[gens[j].contact] = d.f_W[gens[j].contact] + x * gens[j].f_W;
    }
  }
  d.zeta_G = {u[0] / s.m, u[1] / s.m, u[2] / s.m};
  if (oc == OmegaCase::Known) {
    d.I_G = s.m / *kappa;
  } else if (oc == OmegaCase::Zero) {
    d.I_G = s.m;  // any inertia: α = 0; one metre of radius of gyration for the record
    d.zeta_G[2] = FT(0);
  } else {
    // κ τ_G = u_ω  ⇒  I_G = m τ_G / u_ω
    d.I_G = s.m * tauG / u[2];
  }
  return d;
}

std::optional<DynamicStart> solve_pattern(const Setup& s, const MotionStart& st, const InertiaModel& inertia,
                                          const std::vector<Vec3>& extra_eq = {}) {
  std::vector<Generator> gens = generators(s, st);
  StatusCone K = status_cone(s, st);
  K.eq.insert(K.eq.end(), extra_eq.begin(), extra_eq.end());
  // u ≠ 0: with no strict row, try each signed coordinate of u in turn
  std::vector<StatusCone> cones;
  if (K.pos.empty()) {
    for (std::size_t k = 0; k < 3; ++k) {
      for (int sg : {1, -1}) {
        StatusCone c = K;
        Vec3 p{FT(0), FT(0), FT(0)};
        p[k] = FT(sg);
        c.pos.push_back(p);
        cones.push_back(c);
      }
    }
  } else {
    cones.push_back(K);
  }
  for (const StatusCone& c : cones) {
    if (inertia.known()) {
      if (auto d = solve_case(s, st, gens, c, OmegaCase::Known, s.m / *inertia.I_G)) {
        return d;
      }
      continue;
    }
    for (OmegaCase oc : {OmegaCase::Positive, OmegaCase::Negative, OmegaCase::Zero}) {
      if (auto d = solve_case(s, st, gens, c, oc, std::nullopt)) {
        return d;
      }
    }
  }
  return std::nullopt;
}

std::string start_name(const Scene& scene, const MotionStart& st) {
  std::vector<std::string> kept, lifted;
  for (std::size_t i = 0; i < st.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    bool corner = c.body.is_corner() || c.ground.is_corner();
    switch (st.contacts[i]) {
      case ContactStart::Separates: lifted.push_back(c.id); break;
      case ContactStart::Slides: kept.push_back("sliding on " + c.id); break;
      case ContactStart::Sticks: kept.push_back((corner ? "pivoting about " : "rolling on ") + c.id); break;
      case ContactStart::SlipsPositive: kept.push_back("slipping on " + c.id + " along +t"); break;
      case ContactStart::SlipsNegative: kept.push_back("slipping on " + c.id + " along -t"); break;
    }
  }
  std::string name;
  if (kept.empty()) {
    return "free fall clear of every contact";
  }
  for (std::size_t k = 0; k < kept.size(); ++k) {
    name += (k == 0 ? "" : k + 1 == kept.size() ? " and " : ", ") + kept[k];
  }
  if (!lifted.empty()) {
    name += ", lifting ";
    for (std::size_t k = 0; k < lifted.size(); ++k) {
      name += (k == 0 ? "" : ", ") + lifted[k];
    }
  }
  return name;
}

std::size_t rank_of(const std::vector<Vec3>& rows) {
  std::vector<std::vector<FT>> M;
  for (const Vec3& r : rows) {
    M.push_back({r[0], r[1], r[2]});
  }
  return detail::rref(M, 3).size();
}

void check_start(const Scene& scene, const MotionStart& st) {
  POISE_CHECK_ARG(st.contacts.size() == scene.contacts.size(),
                  "motion start: one status per contact (" + std::to_string(scene.contacts.size()) + ")");
  for (std::size_t i = 0; i < st.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    ContactStart k = st.contacts[i];
    POISE_CHECK_ARG(k == ContactStart::Separates || (k == ContactStart::Slides) == c.is_frictionless(),
                    "motion start: contact " + c.id + (c.is_frictionless() ? " is frictionless (slides or separates)"
                                                                            : " has friction (sticks, slips or separates)"));
  }
}

}  // namespace


std::string to_string(ContactStart s) {
  switch (s) {
    case ContactStart::Separates: return "separates";
    case ContactStart::Slides: return "slides";
    case ContactStart::Sticks: return "sticks";
    case ContactStart::SlipsPositive: return "slips +t";
    case ContactStart::SlipsNegative: return "slips -t";
  }
  return "?";
}


std::optional<DynamicStart> realize_start(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                          const MotionStart& start) {
  check_start(scene, start);
  const Setup s = make_setup(scene, p_WG, inertia);
  std::optional<DynamicStart> d = solve_pattern(s, start, inertia);
  if (d) {
    d->name = start_name(scene, start);
  }
  return d;
}


std::optional<DynamicStart> realize_direction(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                              const Twist& xi) {
  const Setup s = make_setup(scene, p_WG, inertia);
  // ξ at the CG: v_G = v_O + ω k×G
  Vector2 Gv = p_WG - CGAL::ORIGIN;
  Vec3 u{xi.v_W.x() - xi.omega * Gv.y(), xi.v_W.y() + xi.omega * Gv.x(), xi.omega};
  POISE_CHECK_ARG(!(CGAL::is_zero(u[0]) && CGAL::is_zero(u[1]) && CGAL::is_zero(u[2])),
                  "realize_direction: the twist direction must be nonzero");
  MotionStart st;
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    CGAL::Sign sn = CGAL::sign(dot3(s.rn[i], u));
    if (sn == CGAL::NEGATIVE) {
      return std::nullopt;  // penetrates
    }
    if (sn == CGAL::POSITIVE) {
      st.contacts.push_back(ContactStart::Separates);
    } else if (scene.contacts[i].is_frictionless()) {
      st.contacts.push_back(ContactStart::Slides);
    } else {
      CGAL::Sign stt = CGAL::sign(dot3(s.rt[i], u));
      st.contacts.push_back(stt == CGAL::ZERO       ? ContactStart::Sticks
                            : stt == CGAL::POSITIVE ? ContactStart::SlipsPositive
                                                    : ContactStart::SlipsNegative);
    }
  }
  // ζ ∥ u: the two functionals of u^⊥ (the nullspace of the row u) vanish on ζ
  std::vector<Vec3> eq;
  {
    std::vector<std::vector<FT>> M{{u[0], u[1], u[2]}};
    std::vector<std::size_t> piv = detail::rref(M, 3);
    for (std::size_t f = 0; f < 3; ++f) {
      if (f == piv[0]) {
        continue;
      }
      Vec3 x{FT(0), FT(0), FT(0)};
      x[f] = FT(1);
      x[piv[0]] = -M[0][f];
      eq.push_back(x);
    }
  }
  // the direction itself: u·ζ > 0 (with ζ ∥ u this fixes the sense)
  std::vector<Generator> gens = generators(s, st);
  StatusCone K = status_cone(s, st);
  K.eq.insert(K.eq.end(), eq.begin(), eq.end());
  K.pos.push_back(u);
  std::optional<DynamicStart> d;
  if (inertia.known()) {
    d = solve_case(s, st, gens, K, OmegaCase::Known, s.m / *inertia.I_G);
  } else {
    for (OmegaCase oc : {OmegaCase::Positive, OmegaCase::Negative, OmegaCase::Zero}) {
      if ((d = solve_case(s, st, gens, K, oc, std::nullopt))) {
        break;
      }
    }
  }
  if (d) {
    d->name = start_name(scene, st);
  }
  return d;
}


std::vector<DynamicStart> realizable_starts(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                            bool first_only) {
  const std::size_t n = scene.contacts.size();
  POISE_CHECK_ARG(n <= max_dynamic_contacts,
                  "dynamic criterion: at most " + std::to_string(max_dynamic_contacts) + " contacts, got " +
                      std::to_string(n));
  const Setup s = make_setup(scene, p_WG, inertia);
  std::vector<DynamicStart> out;
  // kept sets P whose normal rows leave a motion (rank ≤ 2), by depth-first growth (rank never drops)
  std::vector<std::size_t> kept;
  std::function<bool(std::size_t)> visit_kept;
  std::function<bool(std::size_t, MotionStart&)> visit_status = [&](std::size_t k, MotionStart& st) {
    if (k == kept.size()) {
      // the kinematic rows of this pattern must leave a nonzero motion
      std::vector<Vec3> rows;
      for (std::size_t i : kept) {
        rows.push_back(s.rn[i]);
        if (st.contacts[i] == ContactStart::Sticks) {
          rows.push_back(s.rt[i]);
        }
      }
      if (rank_of(rows) == 3) {
        return false;
      }
      if (std::optional<DynamicStart> d = solve_pattern(s, st, inertia)) {
        d->name = start_name(scene, st);
        out.push_back(*d);
        return first_only;
      }
      return false;
    }
    std::size_t i = kept[k];
    std::vector<ContactStart> options =
        scene.contacts[i].is_frictionless()
            ? std::vector<ContactStart>{ContactStart::Slides}
            : std::vector<ContactStart>{ContactStart::Sticks, ContactStart::SlipsPositive, ContactStart::SlipsNegative};
    for (ContactStart o : options) {
      st.contacts[i] = o;
      if (visit_status(k + 1, st)) {
        return true;
      }
    }
    st.contacts[i] = ContactStart::Separates;
    return false;
  };
  visit_kept = [&](std::size_t from) {
    MotionStart st;
    st.contacts.assign(n, ContactStart::Separates);
    if (visit_status(0, st)) {
      return true;
    }
    for (std::size_t i = from; i < n; ++i) {
      kept.push_back(i);
      std::vector<Vec3> rows;
      for (std::size_t j : kept) {
        rows.push_back(s.rn[j]);
      }
      if (rank_of(rows) <= 2 && visit_kept(i + 1)) {
        return true;
      }
      kept.pop_back();
    }
    return false;
  };
  visit_kept(0);
  return out;
}

}  // namespace poise::stability
