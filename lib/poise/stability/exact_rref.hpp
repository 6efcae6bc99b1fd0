#pragma once
// Exact reduced row echelon form of a small dense matrix, shared by the equilibrium witness and the stability
// core (rows of a few exact rationals; no pivoting strategy is needed: every nonzero pivot is exact).

#include <cstddef>
#include <utility>
#include <vector>

#include "poise/geom/kernel.hpp"
#include "poise/stability/lazy_number.hpp"

namespace poise::stability::detail {

/// Brings M (rows of equal length) to reduced row echelon form in place, pivoting only in the first `ncols`
/// columns (columns beyond are carried along, e.g. an augmented right-hand side).
/// \return the pivot columns, in order. NT: geom::FT, or geom::Root on scenes with irrational contact points.
template <class NT>
std::vector<std::size_t> rref(std::vector<std::vector<NT>>& M, std::size_t ncols) {
  using FT = NT;
  std::vector<std::size_t> pivots;
  std::size_t r = 0;
  for (std::size_t c = 0; c < ncols && r < M.size(); ++c) {
    std::size_t p = r;
    while (p < M.size() && detail::is_zero(M[p][c])) {
      ++p;
    }
    if (p == M.size()) {
      continue;
    }
    std::swap(M[p], M[r]);
    FT inv = FT(1) / M[r][c];
    for (FT& v : M[r]) {
      v *= inv;
    }
    for (std::size_t q = 0; q < M.size(); ++q) {
      if (q != r && !detail::is_zero(M[q][c])) {
        FT f = M[q][c];
        for (std::size_t k = 0; k < M[q].size(); ++k) {
          M[q][k] -= f * M[r][k];
        }
      }
    }
    pivots.push_back(c);
    ++r;
  }
  return pivots;
}

}  // namespace poise::stability::detail
