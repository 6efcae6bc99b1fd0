#pragma once
// Mode enumeration of the stability core: the persisting sets that leave a nonzero twist space, by their
// geometry (not by subsets of contacts), and the pieces (rays and sectors) of a two-parameter twist cone.
//
// Rows live in ℝ³, so a persisting set with independent rows and a nonzero twist space is
//   • one frictional contact (the pole fixed at its point),
//   • one frictionless contact (a line constraint: a two-parameter family of twists), or
//   • two frictionless contacts with distinct normal lines (the pole at their intersection, or a
//     translation when the lines are parallel);
// every larger independent set immobilises the body. With k_f frictional and k_0 frictionless contacts
// that is at most k + k_0(k_0 − 1)/2 sets. Internal to the stability module (namespace detail).

#include <vector>

#include "poise/stability/twist_model.hpp"

namespace poise::stability::detail {

/// Whether the normal rows of contacts a and b are parallel (the same normal line: dependent rows).
template <class RT>
bool same_normal_line(const TwistModelT<RT>& c, std::size_t a, std::size_t b);

/// Visits every persisting set (as a Mask) in the order of the binary numbers of their membership masks
/// (by the largest index, then the smaller one): every contact alone, and every pair of frictionless
/// contacts with distinct normal lines.
template <class RT, class Visit>
void for_each_persisting_set(const TwistModelT<RT>& c, Visit&& visit) {
  std::vector<std::size_t> frictionless_before;
  for (std::size_t hi = 0; hi < c.n; ++hi) {
    visit(Mask(c.n, {hi}));
    if (!c.scene.contacts[hi].is_frictionless()) {
      continue;
    }
    for (std::size_t lo : frictionless_before) {
      if (!same_normal_line(c, lo, hi)) {
        visit(Mask(c.n, {lo, hi}));
      }
    }
    frictionless_before.push_back(hi);
  }
}

/// A persisting set with its first-order twist space (independent of the CG: computed once per scene).
template <class RT>
struct PersistingSetT {
  std::vector<std::size_t> ids;  ///< ascending
  std::vector<Vec3T<RT>> B;      ///< basis of its twists modulo the neutral symmetry (empty: immobile)
};
using PersistingSet = PersistingSetT<FT>;

/// Every persisting set of for_each_persisting_set, in its order, with its twist space.
template <class RT>
std::vector<PersistingSetT<RT>> persisting_sets(const TwistModelT<RT>& c);

/// A piece of a 2-D cone {c : a_j·c ≥ 0}: a ray u (sector false) or a sector from u to w (angle < π).
template <class RT>
struct PieceT {
  bool sector = false;
  Vec2T<RT> u{}, w{};
};
using Piece = PieceT<FT>;

/// The cone {c ∈ ℝ² : a_j·c ≥ 0 for all j} as rays and sectors (zero constraints ignored; the whole plane
/// as four quadrants).
template <class RT>
std::vector<PieceT<RT>> cone_pieces(const std::vector<Vec2T<RT>>& constraints);

/// Σ c_k B_k for a basis B of a twist plane.
template <class RT>
Vec3T<RT> lift(const std::vector<Vec3T<RT>>& B, const Vec2T<RT>& c) {
  return add3(scale3(c[0], B[0]), scale3(c[1], B[1]));
}

}  // namespace poise::stability::detail
