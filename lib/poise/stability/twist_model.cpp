#include "poise/stability/twist_model.hpp"

#include <algorithm>
#include <type_traits>

#include "poise/core/check.hpp"
#include "poise/core/limits.hpp"
#include "poise/stability/exact_rref.hpp"
#include "poise/stability/loads.hpp"
#include "poise/stability/lazy_number.hpp"

namespace poise::stability::detail {

using geom::cross;

using geom::Root;

Vec3 row_of(const Vector2& d, const Point2& C) { return {d.x(), d.y(), cross(C - CGAL::ORIGIN, d)}; }

Vec3T<Root> row_of(const Vector2& d, const geom::RootPoint& C) {
  return {Root(d.x()), Root(d.y()), C.x * d.y() - C.y * d.x()};
}

Vec3T<Root> row_of(const geom::RootPoint& d, const geom::RootPoint& C) { return {d.x, d.y, C.x * d.y - C.y * d.x}; }

template <class RT>
std::size_t rank_of(const std::vector<Vec3T<RT>>& rows) {
  std::vector<std::vector<RT>> M;
  for (const Vec3T<RT>& r : rows) {
    M.push_back({r[0], r[1], r[2]});
  }
  return rref(M, 3).size();
}

template <class RT>
std::vector<Vec3T<RT>> nullspace(const std::vector<Vec3T<RT>>& rows) {
  std::vector<std::vector<RT>> M;
  for (const Vec3T<RT>& r : rows) {
    M.push_back({r[0], r[1], r[2]});
  }
  std::vector<std::size_t> piv = rref(M, 3);
  std::vector<Vec3T<RT>> basis;
  for (std::size_t f = 0; f < 3; ++f) {
    if (std::find(piv.begin(), piv.end(), f) != piv.end()) {
      continue;
    }
    Vec3T<RT> x{RT(0), RT(0), RT(0)};
    x[f] = RT(1);
    for (std::size_t i = 0; i < piv.size(); ++i) {
      x[piv[i]] = -M[i][f];
    }
    basis.push_back(x);
  }
  return basis;
}

template <class RT>
std::optional<Vec3T<RT>> solve_particular(const std::vector<Vec3T<RT>>& rows, const std::vector<RT>& rhs) {
  std::vector<std::vector<RT>> M;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    M.push_back({rows[i][0], rows[i][1], rows[i][2], rhs[i]});
  }
  std::vector<std::size_t> piv = rref(M, 3);
  for (std::size_t i = piv.size(); i < M.size(); ++i) {
    if (!detail::is_zero(M[i][3])) {
      return std::nullopt;
    }
  }
  Vec3T<RT> x{RT(0), RT(0), RT(0)};
  for (std::size_t i = 0; i < piv.size(); ++i) {
    x[piv[i]] = M[i][3];
  }
  return x;
}

namespace {

// the contact's rows and C·n, C·t in RT: the rational point (FT), or the exact one (Root, on `field`)
void put_rows(TwistModelT<FT>& c, const Contact& k) {
  c.rn.push_back(row_of(k.n_W, k.p_WC));
  c.rt.push_back(row_of(k.t_W(), k.p_WC));
  c.C_n.push_back((k.p_WC - CGAL::ORIGIN) * k.n_W);
  c.C_t.push_back((k.p_WC - CGAL::ORIGIN) * k.t_W());
}
void put_rows(TwistModelT<Root>& c, const Contact& k) {
  // the exact point and normal (Contact::p_root, Contact::n_root), never p_WC / n_W, on the scene's field
  const geom::RootPoint p = k.point_root();
  const geom::RootPoint C{geom::in_field(p.x, c.field), geom::in_field(p.y, c.field)};
  const geom::RootPoint m = k.normal_root();
  const geom::RootPoint n{geom::in_field(m.x, c.field), geom::in_field(m.y, c.field)};
  const geom::RootPoint t{n.y, -n.x};
  c.rn.push_back(row_of(n, C));
  c.rt.push_back(row_of(t, C));
  c.C_n.push_back(C.x * n.x + C.y * n.y);
  c.C_t.push_back(C.x * t.x + C.y * t.y);
}

// the exact symmetry's conditions on the normals: T·t_0 = 0 and every n_k ∥ n_0 (rationals on the rational
// path; the exact normals when some are irrational, Contact::n_root)
bool load_along_normals(const Scene& scene, const Vector2& T) {
  if (!scene.has_root_normals()) {
    for (const Contact& k : scene.contacts) {
      if (!detail::is_zero(cross(k.n_W, scene.contacts[0].n_W))) return false;
    }
    return detail::is_zero(T * scene.contacts[0].t_W());
  }
  const geom::RootPoint n0 = scene.contacts[0].normal_root();
  for (const Contact& k : scene.contacts) {
    const geom::RootPoint n = k.normal_root();
    if (!CGAL::is_zero(n.x * n0.y - n.y * n0.x)) return false;
  }
  return CGAL::is_zero(n0.y * T.x() - n0.x * T.y());
}

}  // namespace

template <class RT>
TwistModelT<RT> twist_model(const Scene& scene, const Point2& G) {
  TwistModelT<RT> c(scene, G);
  c.n = scene.contacts.size();
  POISE_CHECK_ARG(c.n <= limits::max_contacts,
                  "stability_at: " + std::to_string(c.n) + " contacts, more than the limit of " +
                      std::to_string(limits::max_contacts));
  POISE_CHECK_ARG(CGAL::is_positive(scene.weight()), "stability_at: the weight m g must be positive");
  if constexpr (std::is_same_v<RT, FT>) {
    POISE_CHECK_ARG(!scene.has_root_points() && !scene.has_root_normals(),
                    "internal: the rational twist model on irrational contact or force points or normals (use "
                    "twist_model<Root>)");
  }
  c.W = scene.weight();
  c.rn.reserve(c.n);
  c.rt.reserve(c.n);
  c.curv.reserve(c.n);
  c.field = scene_field(scene);
  for (const Contact& k : scene.contacts) {
    POISE_CHECK_ARG(!detail::is_zero(k.normal_squared_length()), "contact " + k.id + ": zero normal");
    put_rows(c, k);
    ContactCurvature cc = contact_curvature(k);
    POISE_CHECK_ARG(cc != ContactCurvature::Invalid,
                    "contact " + k.id + ": the body and ground curves interpenetrate (need k_m - k_f > 0; " +
                        "corner on corner and line on line are not point contacts)");
    c.curv.push_back(cc);
    const bool adm = cc == ContactCurvature::Admissible;
    c.req.push_back(adm && sigma_rational(k) ? required_acceleration(k) : RequiredAcceleration{});
    if (c.field || std::is_same_v<RT, geom::Root>) {  // (the algebraic rows need them even on rationals)
      c.req_root.push_back(adm ? required_acceleration_root(k, c.field) : RequiredAccelerationT<geom::Root>{});
    }
  }
  // loads: L travels with the CG; fixed forces F at P
  const LoadResultants ld = load_resultants(scene);
  c.L = ld.L_W;
  c.T = ld.L_W + ld.F_fixed_W;
  if constexpr (std::is_same_v<RT, FT>) {
    c.m_F = ld.m_F;  // rational: has_root_points is false (checked above)
    c.w_F = ld.w_F;
  } else {
    c.m_F = geom::in_field(ld.m_F_exact(), c.field);  // exact even at irrational force points
    c.w_F = geom::in_field(ld.w_F_exact(), c.field);
  }
  set_cg(c, G);
  const Vector2& T = c.T;
  // exact symmetry: all contacts frictionless on straight ground with parallel normals, and the total load
  // has no component along the common tangent (scene-format.md `neutral`)
  if (c.n > 0) {
    bool sym = true;
    std::string ids;
    for (const Contact& k : scene.contacts) {
      sym = sym && k.is_frictionless() && k.ground.is_line();
      ids += (ids.empty() ? "" : ", ") + k.id;
    }
    if (sym && load_along_normals(scene, T)) {
      c.quotient = c.rt[0];
      bool horizontal = CGAL::is_zero(scene.contacts[0].normal_root().x);
      c.neutral_text = "slide along the " + std::string(horizontal ? "horizontal " : "") +
                       "straight frictionless ground of " + ids;
    }
  }
  return c;
}

template <class RT>
void set_cg(TwistModelT<RT>& c, const Point2& G) {
  c.G = G;
  const Vector2 Gv = G - CGAL::ORIGIN;
  if constexpr (std::is_same_v<RT, FT>) {
    c.g = {-c.T.x(), -c.T.y(), -(c.L * Vector2(-Gv.y(), Gv.x()) + c.m_F)};
    c.c0 = c.L * Gv + c.w_F;
  } else {  // m_F, w_F algebraic when a fixed force acts at an irrational point
    c.g = {RT(-c.T.x()), RT(-c.T.y()), RT(-(c.L * Vector2(-Gv.y(), Gv.x()))) - c.m_F};
    c.c0 = RT(c.L * Gv) + c.w_F;
  }
}

Mask::Mask(std::size_t n, std::vector<std::size_t> sorted_ids) : ids(std::move(sorted_ids)), member(n, 0) {
  for (std::size_t i : ids) {
    member[i] = 1;
  }
}

void Mask::insert(std::size_t i) {
  if (!member[i]) {
    member[i] = 1;
    ids.insert(std::lower_bound(ids.begin(), ids.end(), i), i);
  }
}

template <class RT>
std::vector<Vec3T<RT>> first_order_rows(const TwistModelT<RT>& c, const Mask& S, bool with_quotient) {
  std::vector<Vec3T<RT>> rows;
  for (std::size_t i : S.ids) {
    rows.push_back(c.rn[i]);
    if (!c.scene.contacts[i].is_frictionless()) {
      rows.push_back(c.rt[i]);
    }
  }
  if (with_quotient && c.quotient) {
    rows.push_back(*c.quotient);
  }
  return rows;
}

#define POISE_TWIST_MODEL_INST(RT)                                                                          \
  template std::size_t rank_of<RT>(const std::vector<Vec3T<RT>>&);                                          \
  template std::vector<Vec3T<RT>> nullspace<RT>(const std::vector<Vec3T<RT>>&);                             \
  template std::optional<Vec3T<RT>> solve_particular<RT>(const std::vector<Vec3T<RT>>&,                     \
                                                         const std::vector<RT>&);                           \
  template TwistModelT<RT> twist_model<RT>(const Scene&, const Point2&);                                    \
  template void set_cg<RT>(TwistModelT<RT>&, const Point2&);                                                \
  template std::vector<Vec3T<RT>> first_order_rows<RT>(const TwistModelT<RT>&, const Mask&, bool);
POISE_TWIST_MODEL_INST(FT)
POISE_TWIST_MODEL_INST(Root)
#undef POISE_TWIST_MODEL_INST

}  // namespace poise::stability::detail
