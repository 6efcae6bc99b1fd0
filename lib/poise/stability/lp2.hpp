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
#include <optional>
#include <vector>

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
};

/// Solves min c·x s.t. rows[j].ax x + rows[j].ay y ≥ rows[j].b, exactly. Rows with a = 0 are allowed
/// (0 ≥ b: infeasible when b > 0, else ignored).
Lp2Result lp2_minimise(const std::array<geom::FT, 2>& c, const std::vector<Lp2Row>& rows);

}  // namespace poise::stability
