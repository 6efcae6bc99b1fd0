#pragma once
// The exact linear program of the stability module: maximise c·x subject to rows a·x (=, ≥, ≤) b and
// x ≥ 0, exactly (no rounding, no lazy numbers). A dense two-phase tableau with Bland's rule (no cycling),
// kept fraction-free: every row is scaled to integers once, and the tableau is stored as integers M over one
// common denominator D = det(basis) (M = adj(basis)·A), updated by Bareiss' exact-division pivot
// M'_ij = (M_ij M_rc − M_ic M_rj)/D — GMP integer products and exact divisions, no gcds. CGAL's exact LP
// solver is GPL-only and GLPK is floating point, hence this one.
//
// Its users: the maximal-support equilibrium witness (3 equality rows, one column per cone edge: each pivot
// O(k)) and the dynamic realizability of motion starts. The 2-variable LPs of the strip ends and of the
// second-order values have their own expected-linear solver beside it (lp2.hpp: Seidel's algorithm behind
// an interval filter), which is the fast special case for two free variables.

#include <cstddef>
#include <utility>
#include <vector>

#include <gmpxx.h>

#include "poise/geom/algebraic.hpp"
#include "poise/geom/kernel.hpp"

namespace poise::stability {

/// One constraint row a·x (=, ≥, ≤) b of an exact LP.
struct SimplexRow {
  enum class Rel { Eq, Ge, Le };
  std::vector<geom::FT::ET> a;  ///< one coefficient per variable
  Rel rel = Rel::Eq;
  geom::FT::ET b = 0;
};

/// The tableau; keeps its basis between solves, so several objectives can be optimised in turn over the
/// same feasible set (each from the previous optimum).
class ExactSimplex {
 public:
  using ET = geom::FT::ET;
  enum class Result { Optimal, Unbounded };

  /// Variables x_0 … x_{nvars−1} ≥ 0 and the rows.
  ExactSimplex(std::size_t nvars, const std::vector<SimplexRow>& rows);

  /// Phase I: a feasible basis; false when the rows have no solution x ≥ 0.
  bool find_feasible();

  /// Phase II from the current feasible basis (call find_feasible first): maximise c·x. On Unbounded, `ray`
  /// (when given) is a recession direction over the variables with c·ray > 0, and the basis stays feasible.
  Result maximize(const std::vector<ET>& c, std::vector<ET>* ray = nullptr);

  /// The same for an algebraic objective (one entry per variable): the constraints stay rational, so the
  /// basic solutions and the ray do too; only the pricing signs are algebraic (an interval filter on
  /// to_interval, else the exact sign). Used where the costs are moments about irrational contact points.
  Result maximize_root(const std::vector<geom::Root>& c, std::vector<ET>* ray = nullptr);

  /// The reduced cost c_j − c_B B⁻¹ A_j of variable j at the current basis, exactly (c as in maximize_root).
  geom::Root reduced_cost_root(const std::vector<geom::Root>& c, std::size_t j) const;

  /// The current basic solution over the variables.
  std::vector<ET> point() const;

  /// The edge of the feasible set from the current basic solution x that raises the nonbasic variable j:
  /// x + θ d (d_j = 1, the basic variables adjusted), feasible for θ ∈ [0, θ_max]. False when θ_max = 0 (a
  /// degenerate vertex blocks the edge) or j is basic; otherwise `delta` = θ d, sparse (variable, value),
  /// with θ = θ_max/2, or θ = 1 when the edge is a ray; x + delta is feasible and has x_j > 0.
  bool edge_step(std::size_t j, std::vector<std::pair<std::size_t, ET>>& delta) const;

 private:
  void pivot(std::size_t r, std::size_t col);
  bool optimize(const std::vector<ET>& c, std::size_t ncols);
  /// the ratio test's leaving row for the entering column (Bland's ties), M_.size() when unbounded
  std::size_t leaving_row(std::size_t enter) const;
  void fill_ray(std::vector<ET>& ray) const;

  using IT = mpz_class;
  /// sign of the reduced cost of column j for the integer objective c
  int reduced_cost_sign(const std::vector<IT>& c, std::size_t j) const;

  std::size_t n_, art_ = 0, width_ = 0, entering_ = 0;
  std::vector<std::vector<IT>> M_;  ///< the tableau times D (integers), last column the right-hand side
  IT D_ = 1;                        ///< the common denominator, det of the basis (nonzero, any sign)
  std::vector<std::size_t> basis_;
};

/// Solution of one LP.
struct SimplexSolution {
  enum class Status { Infeasible, Unbounded, Optimal };
  Status status = Status::Infeasible;
  std::vector<geom::FT::ET> x;  ///< an optimal vertex when Optimal (a feasible one when Unbounded)
  geom::FT::ET value = 0;       ///< c·x
};

/// Maximises c·x over {x ≥ 0 : rows}, exactly.
SimplexSolution simplex_maximize(std::size_t nvars, const std::vector<SimplexRow>& rows,
                                 const std::vector<geom::FT::ET>& c);

}  // namespace poise::stability
