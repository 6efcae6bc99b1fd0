#pragma once
// The exact 2-variable linear program of the engine: minimise c·x over x ∈ ℝ² subject to a_j·x ≥ b_j.
// It decides the strip ends of the equilibrium region (the duals of the two 3-row force LPs) and the
// second-order value of a motion direction (the twist rate ζ restricted to the persisting constraints).
//
// Method: Seidel's randomized incremental algorithm (expected O(m) for m constraints; the order is a
// fixed-seed shuffle, so results are deterministic). The feasible set is clipped by a symbolic box
// |x|, |y| ≤ M with M larger than any number (numbers a + bM compared lexicographically), and ties are
// broken lexicographically (c·x, then x, then y): the optimum over every prefix is unique, so a violated
// constraint always holds the new optimum. The combinatorial run is done first in interval arithmetic; if
// any comparison is undecided it is repeated on exact rationals. The optimal value is then computed
// exactly from the two constraints defining the optimum.

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <CGAL/Interval_nt.h>

#include "poise/geom/kernel.hpp"

namespace poise::stability {

/// One constraint a·x ≥ b.
struct Lp2Row {
  geom::FT ax, ay, b;
};

struct Lp2Result {
  enum class Status { Infeasible, Unbounded, Optimal };
  Status status = Status::Infeasible;
  geom::FT value = geom::FT(0);  ///< min c·x when Optimal (exact)
  /// Indices of the constraints that define the optimum (≤ 2; fewer when the optimum lies on a face that
  /// reaches infinity, the symbolic box supplying the other side).
  std::vector<std::size_t> basis;
  /// The optimum point when Optimal and the optimum is a vertex (both defining constraints real).
  std::optional<std::array<geom::FT, 2>> x;
  /// The same as GMP rationals.
  geom::FT::ET value_exact;
  std::optional<std::array<geom::FT::ET, 2>> x_exact;
};

/// The constraints given by enclosing intervals (for the filtered run) and, on demand, exactly.
struct Lp2Source {
  using Interval = CGAL::Interval_nt<false>;
  std::vector<std::array<Interval, 3>> approx;                         ///< enclosures of ax, ay, b
  std::function<std::array<geom::FT::ET, 3>(std::size_t)> exact;       ///< the exact row j
};

/// Solves min c·x s.t. rows[j].ax x + rows[j].ay y ≥ rows[j].b, exactly. Rows with a = 0 are allowed
/// (0 ≥ b: infeasible when b > 0, else ignored).
Lp2Result lp2_minimise(const std::array<geom::FT, 2>& c, const std::vector<Lp2Row>& rows);

/// Same, with the constraints as enclosures plus exact rows on demand (no lazy numbers evaluated).
Lp2Result lp2_minimise(const std::array<geom::FT::ET, 2>& c, const Lp2Source& rows);

/// The combinatorial part of lp2_minimise, certified (every sign an interval sign or an exact one): whether
/// the constraints are feasible and which two lines meet at the lexicographic optimum over the symbolic box.
struct Lp2Vertex {
  bool feasible = false;
  /// The two defining lines: indices into the rows, or rows.size() + s for box side s (x ≥ −M, −x ≥ −M,
  /// y ≥ −M, −y ≥ −M). When both are rows the optimum is finite and attained at their meeting point.
  std::array<std::size_t, 2> def{};
  bool finite_vertex(std::size_t nrows) const { return feasible && def[0] < nrows && def[1] < nrows; }
};
Lp2Vertex lp2_vertex(const std::array<geom::FT::ET, 2>& c, const Lp2Source& rows);

/// An optimal vertex found in floating point and certified: y* is the meeting point of rows p, q (exactly),
/// every row holds at y* and c = λ_p a_p + λ_q a_q with λ ≥ 0, each sign an interval sign or, when the
/// interval cannot decide, an exact one (rows' exact values on demand). Weak duality then makes y* optimal.
/// Not necessarily the lexicographic optimum of lp2_vertex when the optimum is not unique. nullopt when the
/// floating-point run finds no finite vertex or the check fails (degenerate or ill-conditioned input): then
/// use lp2_vertex. O(m) in floating point plus one interval pass.
/// \param c_exact  the exact objective, called only when a sign of λ is undecided.
std::optional<std::array<std::size_t, 2>> lp2_certified_vertex(
    const std::array<Lp2Source::Interval, 2>& c, const std::function<std::array<geom::FT::ET, 2>()>& c_exact,
    const Lp2Source& rows);

/// lp2_minimise's exact optimum from the combinatorial answer of lp2_vertex on the same input.
Lp2Result lp2_finish(const std::array<geom::FT::ET, 2>& c, const Lp2Source& rows, const Lp2Vertex& vertex);

}  // namespace poise::stability
