// Test-only reference: the strip ends by enumerating every basic solution (generator pairs) and every extreme
// ray of the recession cone (generator triples), O(k³); compared with the engine's dual 2-variable LPs.
#include "stability/reference/reference.hpp"

#include <array>
#include <functional>

#include "poise/core/check.hpp"
#include "poise/stability/exact_rref.hpp"

namespace poise::stability::reference {

namespace {

using geom::cross;


struct Loads {
  Vector2 L, R;
  FT m_F;
};

// resultants of the loads: L travels with the CG, the rest acts at fixed body points
Loads loads(const Scene& scene) {
  Vector2 L(0, -scene.weight());
  Vector2 F_fixed(0, 0);
  FT m_F(0);
  for (const AppliedForce& a : scene.applied) {
    if (a.at_cg) {
      L = L + a.f_W;
    } else {
      F_fixed = F_fixed + a.f_W;
      m_F += cross(a.p_WP - CGAL::ORIGIN, a.f_W);
    }
  }
  return {L, -(L + F_fixed), m_F};
}

}  // namespace


EquilibriumRegion equilibrium_region(const Scene& scene) {
  EquilibriumRegion region;
  Loads ld = loads(scene);
  region.L_W = ld.L;
  region.R_W = ld.R;
  region.m_F = ld.m_F;
  region.edges = cone_edges(scene);
  const auto& E = region.edges;
  const Vector2& R = ld.R;

  // the combinatorial loops run on the exact rationals themselves (no lazy DAG: many tests are exact zeros,
  // which interval filters cannot decide)
  using ET = FT::ET;
  struct EdgeQ {
    ET x, y, m;
  };
  std::vector<EdgeQ> Q;
  Q.reserve(E.size());
  for (const ConeEdge& e : E) {
    // the generator from the contact itself (n ± μ t and its moment C × e), not from the engine's helper
    const Contact& c = scene.contacts[e.contact];
    const Vector2 g = e.side == 0 ? c.n_W : c.n_W + (e.side * c.mu) * c.t_W();
    Q.push_back({CGAL::exact(g.x()), CGAL::exact(g.y()), CGAL::exact(cross(c.p_WC - CGAL::ORIGIN, g))});
  }
  const ET rx = CGAL::exact(R.x()), ry = CGAL::exact(R.y());
  auto crs = [](const ET& ax, const ET& ay, const ET& bx, const ET& by) { return ET(ax * by - ay * bx); };

  // candidate values of Σ α m at basic solutions (≤ 2 nonzero α: two equality rows)
  std::optional<ET> lo, hi;
  EdgeCombination at_lo, at_hi;
  auto consider = [&](const ET& value, const EdgeCombination& comb) {
    if (!lo || value < *lo) {
      lo = value;
      at_lo = comb;
    }
    if (!hi || value > *hi) {
      hi = value;
      at_hi = comb;
    }
  };
  if (rx == 0 && ry == 0) {
    consider(ET(0), {});
  }
  for (std::size_t j = 0; j < Q.size(); ++j) {
    const EdgeQ& e = Q[j];
    ET d = e.x * rx + e.y * ry;
    if (crs(e.x, e.y, rx, ry) == 0 && d > 0) {
      ET a = d / ET(e.x * e.x + e.y * e.y);
      consider(ET(a * e.m), {{j, FT(a)}});
    }
  }
  for (std::size_t j = 0; j < Q.size(); ++j) {
    for (std::size_t k = j + 1; k < Q.size(); ++k) {
      ET d = crs(Q[j].x, Q[j].y, Q[k].x, Q[k].y);
      if (d == 0) {
        continue;
      }
      ET nj = crs(rx, ry, Q[k].x, Q[k].y), nk = crs(Q[j].x, Q[j].y, rx, ry);
      // α_j = nj/d ≥ 0 and α_k = nk/d ≥ 0
      if ((d > 0 && (nj < 0 || nk < 0)) || (d < 0 && (nj > 0 || nk > 0))) {
        continue;
      }
      ET aj = nj / d, ak = nk / d;
      EdgeCombination comb;
      if (aj != 0) comb.push_back({j, FT(aj)});
      if (ak != 0) comb.push_back({k, FT(ak)});
      consider(ET(aj * Q[j].m + ak * Q[k].m), comb);
    }
  }
  if (!lo) {
    region.kind = EquilibriumRegion::Kind::Empty;
    return region;
  }
  region.at_lo = std::move(at_lo);
  region.at_hi = std::move(at_hi);

  // unboundedness: extreme rays of {α ≥ 0 : Σ α e = 0} (support ≤ 3) carrying a nonzero couple
  bool pos_couple = false, neg_couple = false;
  auto couple = [&](const ET& moment) {
    pos_couple = pos_couple || moment > 0;
    neg_couple = neg_couple || moment < 0;
  };
  for (std::size_t i = 0; i < Q.size() && !(pos_couple && neg_couple); ++i) {
    for (std::size_t j = i + 1; j < Q.size(); ++j) {
      const EdgeQ &ei = Q[i], &ej = Q[j];
      ET d = crs(ei.x, ei.y, ej.x, ej.y);
      if (d == 0) {
        // anti-parallel pair: c e_i + e_j = 0 with c = −(e_i·e_j)/|e_i|² > 0
        ET dd = ei.x * ej.x + ei.y * ej.y;
        if (dd < 0) {
          couple(ET(-dd / ET(ei.x * ei.x + ei.y * ei.y) * ei.m + ej.m));
        }
        continue;
      }
      for (std::size_t k = 0; k < Q.size(); ++k) {
        if (k == i || k == j) {
          continue;
        }
        // a e_i + b e_j = −e_k with a, b > 0: a = (e_j × e_k)/d, b = (e_k × e_i)/d
        const EdgeQ& ek = Q[k];
        ET na = crs(ej.x, ej.y, ek.x, ek.y), nb = crs(ek.x, ek.y, ei.x, ei.y);
        bool positive = d > 0 ? (na > 0 && nb > 0) : (na < 0 && nb < 0);
        if (positive) {
          couple(ET((na * ei.m + nb * ej.m) / d + ek.m));
        }
      }
    }
  }

  if (!neg_couple) {
    region.s_lo = FT(*lo) + ld.m_F;
  } else {
    region.at_lo.clear();
  }
  if (!pos_couple) {
    region.s_hi = FT(*hi) + ld.m_F;
  } else {
    region.at_hi.clear();
  }
  if (CGAL::is_zero(ld.L.squared_length())) {
    // s(G) ≡ 0: every CG or none
    bool ok = (!region.s_lo || !CGAL::is_positive(*region.s_lo)) &&
              (!region.s_hi || !CGAL::is_negative(*region.s_hi));
    region.kind = ok ? EquilibriumRegion::Kind::Plane : EquilibriumRegion::Kind::Empty;
    return region;
  }
  if (!region.s_lo && !region.s_hi) {
    region.kind = EquilibriumRegion::Kind::Plane;
  } else if (!region.s_lo || !region.s_hi) {
    region.kind = EquilibriumRegion::Kind::HalfPlane;
  } else if (*region.s_lo == *region.s_hi) {
    region.kind = EquilibriumRegion::Kind::Line;
  } else {
    region.kind = EquilibriumRegion::Kind::Strip;
  }
  return region;
}


}  // namespace poise::stability::reference
