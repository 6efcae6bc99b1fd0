#include "poise/stability/twist_model.hpp"

#include <algorithm>

#include "poise/core/check.hpp"
#include "poise/core/limits.hpp"
#include "poise/stability/exact_rref.hpp"
#include "poise/stability/loads.hpp"
#include "poise/stability/lazy_number.hpp"

namespace poise::stability::detail {

using geom::cross;

Vec3 row_of(const Vector2& d, const Point2& C) { return {d.x(), d.y(), cross(C - CGAL::ORIGIN, d)}; }

std::size_t rank_of(const std::vector<Vec3>& rows) {
  std::vector<std::vector<FT>> M;
  for (const Vec3& r : rows) {
    M.push_back({r[0], r[1], r[2]});
  }
  return rref(M, 3).size();
}

std::vector<Vec3> nullspace(const std::vector<Vec3>& rows) {
  std::vector<std::vector<FT>> M;
  for (const Vec3& r : rows) {
    M.push_back({r[0], r[1], r[2]});
  }
  std::vector<std::size_t> piv = rref(M, 3);
  std::vector<Vec3> basis;
  for (std::size_t f = 0; f < 3; ++f) {
    if (std::find(piv.begin(), piv.end(), f) != piv.end()) {
      continue;
    }
    Vec3 x{FT(0), FT(0), FT(0)};
    x[f] = FT(1);
    for (std::size_t i = 0; i < piv.size(); ++i) {
      x[piv[i]] = -M[i][f];
    }
    basis.push_back(x);
  }
  return basis;
}

std::optional<Vec3> solve_particular(const std::vector<Vec3>& rows, const std::vector<FT>& rhs) {
  std::vector<std::vector<FT>> M;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    M.push_back({rows[i][0], rows[i][1], rows[i][2], rhs[i]});
  }
  std::vector<std::size_t> piv = rref(M, 3);
  for (std::size_t i = piv.size(); i < M.size(); ++i) {
    if (!detail::is_zero(M[i][3])) {
      return std::nullopt;
    }
  }
  Vec3 x{FT(0), FT(0), FT(0)};
  for (std::size_t i = 0; i < piv.size(); ++i) {
    x[piv[i]] = M[i][3];
  }
  return x;
}

TwistModel twist_model(const Scene& scene, const Point2& G) {
  TwistModel c(scene, G);
  c.n = scene.contacts.size();
  POISE_CHECK_ARG(c.n <= limits::max_contacts,
                  "stability_at: " + std::to_string(c.n) + " contacts, more than the limit of " +
                      std::to_string(limits::max_contacts));
  POISE_CHECK_ARG(CGAL::is_positive(scene.weight()), "stability_at: the weight m g must be positive");
  POISE_CHECK_ARG(!scene.has_root_points(), "irrational contact points (Contact::p_root) are not supported yet");
  c.W = scene.weight();
  c.rn.reserve(c.n);
  c.rt.reserve(c.n);
  c.curv.reserve(c.n);
  c.field = scene_field(scene);
  for (const Contact& k : scene.contacts) {
    POISE_CHECK_ARG(!detail::is_zero(k.n_W.squared_length()), "contact " + k.id + ": zero normal");
    c.rn.push_back(row_of(k.n_W, k.p_WC));
    c.rt.push_back(row_of(k.t_W(), k.p_WC));
    ContactCurvature cc = contact_curvature(k);
    POISE_CHECK_ARG(cc != ContactCurvature::Invalid,
                    "contact " + k.id + ": the body and ground curves interpenetrate (need k_m - k_f > 0; " +
                        "corner on corner and line on line are not point contacts)");
    c.curv.push_back(cc);
    const bool adm = cc == ContactCurvature::Admissible;
    c.req.push_back(adm && sigma_rational(k) ? required_acceleration(k) : RequiredAcceleration{});
    if (c.field) {
      c.req_root.push_back(adm ? required_acceleration_root(k, c.field) : RequiredAccelerationT<geom::Root>{});
    }
    c.C_n.push_back((k.p_WC - CGAL::ORIGIN) * k.n_W);
    c.C_t.push_back((k.p_WC - CGAL::ORIGIN) * k.t_W());
  }
  // loads: L travels with the CG; fixed forces F at P
  const LoadResultants ld = load_resultants(scene);
  c.L = ld.L_W;
  c.T = ld.L_W + ld.F_fixed_W;
  c.m_F = ld.m_F;
  c.w_F = ld.w_F;
  set_cg(c, G);
  const Vector2& T = c.T;
  // exact symmetry: all contacts frictionless on straight ground with parallel normals, and the total load
  // has no component along the common tangent (scene-format.md `neutral`)
  if (c.n > 0) {
    bool sym = detail::is_zero(T * scene.contacts[0].t_W());
    std::string ids;
    for (const Contact& k : scene.contacts) {
      sym = sym && k.is_frictionless() && k.ground.is_line() &&
            detail::is_zero(cross(k.n_W, scene.contacts[0].n_W));
      ids += (ids.empty() ? "" : ", ") + k.id;
    }
    if (sym) {
      c.quotient = c.rt[0];
      bool horizontal = detail::is_zero(scene.contacts[0].n_W.x());
      c.neutral_text = "slide along the " + std::string(horizontal ? "horizontal " : "") +
                       "straight frictionless ground of " + ids;
    }
  }
  return c;
}

void set_cg(TwistModel& c, const Point2& G) {
  c.G = G;
  const Vector2 Gv = G - CGAL::ORIGIN;
  c.g = {-c.T.x(), -c.T.y(), -(c.L * Vector2(-Gv.y(), Gv.x()) + c.m_F)};
  c.c0 = c.L * Gv + c.w_F;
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

std::vector<Vec3> first_order_rows(const TwistModel& c, const Mask& S, bool with_quotient) {
  std::vector<Vec3> rows;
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

}  // namespace poise::stability::detail
