#include "poise/stability/exact_simplex.hpp"

#include <algorithm>

#include "poise/core/check.hpp"

namespace poise::stability {

// columns: the variables, one slack per inequality, one artificial per row, then the right-hand side
ExactSimplex::ExactSimplex(std::size_t nvars, const std::vector<SimplexRow>& rows) : n_(nvars) {
  std::size_t nslack = 0;
  for (const SimplexRow& r : rows) {
    POISE_CHECK_ARG(r.a.size() == n_, "exact simplex: a row has the wrong number of coefficients");
    nslack += r.rel == SimplexRow::Rel::Eq ? 0 : 1;
  }
  art_ = n_ + nslack;
  const std::size_t m = rows.size();
  width_ = art_ + m + 1;
  std::size_t s = n_;
  T_.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    std::vector<ET> row(width_, ET(0));
    for (std::size_t j = 0; j < n_; ++j) {
      row[j] = rows[i].a[j];
    }
    if (rows[i].rel != SimplexRow::Rel::Eq) {
      row[s++] = rows[i].rel == SimplexRow::Rel::Ge ? ET(-1) : ET(1);
    }
    row.back() = rows[i].b;
    if (row.back() < 0) {
      for (ET& v : row) {
        v = -v;
      }
    }
    row[art_ + i] = ET(1);
    T_.push_back(std::move(row));
    basis_.push_back(art_ + i);
  }
}


bool ExactSimplex::find_feasible() {
  // maximise −Σ artificials (bounded by 0)
  std::vector<ET> c1(width_ - 1, ET(0));
  for (std::size_t i = 0; i < T_.size(); ++i) {
    c1[art_ + i] = ET(-1);
  }
  optimize(c1, width_ - 1);
  for (std::size_t i = 0; i < T_.size(); ++i) {
    if (basis_[i] >= art_ && T_[i].back() != 0) {
      return false;
    }
  }
  // drive zero-level artificials out of the basis, or drop their (redundant) rows
  for (std::size_t i = 0; i < T_.size();) {
    if (basis_[i] < art_) {
      ++i;
      continue;
    }
    std::size_t col = art_;
    for (std::size_t j = 0; j < art_; ++j) {
      if (T_[i][j] != 0) {
        col = j;
        break;
      }
    }
    if (col == art_) {
      T_.erase(T_.begin() + static_cast<long>(i));
      basis_.erase(basis_.begin() + static_cast<long>(i));
      continue;
    }
    pivot(i, col);
    ++i;
  }
  return true;  // from now on only the columns before the artificials may enter
}


ExactSimplex::Result ExactSimplex::maximize(const std::vector<ET>& c, std::vector<ET>* ray) {
  std::vector<ET> c2(width_ - 1, ET(0));
  for (std::size_t j = 0; j < n_ && j < c.size(); ++j) {
    c2[j] = c[j];
  }
  if (optimize(c2, art_)) {
    return Result::Optimal;
  }
  if (ray) {
    ray->assign(n_, ET(0));
    if (entering_ < n_) {
      (*ray)[entering_] = ET(1);
    }
    for (std::size_t i = 0; i < T_.size(); ++i) {
      if (basis_[i] < n_) {
        (*ray)[basis_[i]] = -T_[i][entering_];
      }
    }
  }
  return Result::Unbounded;
}


std::vector<ExactSimplex::ET> ExactSimplex::point() const {
  std::vector<ET> x(n_, ET(0));
  for (std::size_t i = 0; i < T_.size(); ++i) {
    if (basis_[i] < n_) {
      x[basis_[i]] = T_[i].back();
    }
  }
  return x;
}


void ExactSimplex::pivot(std::size_t r, std::size_t col) {
  ET inv = ET(1) / T_[r][col];
  for (ET& v : T_[r]) {
    if (v != 0) {
      v *= inv;
    }
  }
  for (std::size_t i = 0; i < T_.size(); ++i) {
    if (i != r && T_[i][col] != 0) {
      ET f = T_[i][col];
      for (std::size_t j = 0; j < width_; ++j) {
        if (T_[r][j] != 0) {
          T_[i][j] -= f * T_[r][j];
        }
      }
    }
  }
  basis_[r] = col;
}


// maximise c·x over the first ncols columns (Bland's rule: the first improving column enters, ratio ties go
// to the smallest basic index); false when unbounded (entering_ is the unbounded column)
bool ExactSimplex::optimize(const std::vector<ET>& c, std::size_t ncols) {
  std::vector<char> basic(width_, 0);
  while (true) {
    std::fill(basic.begin(), basic.end(), 0);
    for (std::size_t b : basis_) {
      basic[b] = 1;
    }
    std::size_t enter = ncols;
    for (std::size_t j = 0; j < ncols && enter == ncols; ++j) {
      if (basic[j]) {
        continue;
      }
      ET d = c[j];
      for (std::size_t i = 0; i < T_.size(); ++i) {
        if (T_[i][j] != 0 && c[basis_[i]] != 0) {
          d -= c[basis_[i]] * T_[i][j];
        }
      }
      if (d > 0) {
        enter = j;
      }
    }
    if (enter == ncols) {
      return true;
    }
    std::size_t leave = T_.size();
    ET best(0);
    for (std::size_t i = 0; i < T_.size(); ++i) {
      if (T_[i][enter] > 0) {
        ET ratio = T_[i].back() / T_[i][enter];
        if (leave == T_.size() || ratio < best || (ratio == best && basis_[i] < basis_[leave])) {
          leave = i;
          best = ratio;
        }
      }
    }
    if (leave == T_.size()) {
      entering_ = enter;
      return false;
    }
    pivot(leave, enter);
  }
}


SimplexSolution simplex_maximize(std::size_t nvars, const std::vector<SimplexRow>& rows,
                                 const std::vector<geom::FT::ET>& c) {
  using ET = geom::FT::ET;
  SimplexSolution out;
  ExactSimplex lp(nvars, rows);
  if (!lp.find_feasible()) {
    return out;
  }
  out.status = lp.maximize(c) == ExactSimplex::Result::Optimal ? SimplexSolution::Status::Optimal
                                                                 : SimplexSolution::Status::Unbounded;
  out.x = lp.point();
  out.value = ET(0);
  for (std::size_t j = 0; j < nvars && j < c.size(); ++j) {
    out.value += c[j] * out.x[j];
  }
  return out;
}

}  // namespace poise::stability
