#include "poise/stability/exact_simplex.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>

#include "poise/core/check.hpp"
#include "poise/core/interrupt.hpp"

namespace poise::stability {

static_assert(std::is_same<ExactSimplex::ET, mpq_class>::value, "the exact simplex expects GMP's mpq_class");

namespace {

// the least positive integer λ with λ·v integral for every v (the lcm of the denominators)
mpz_class common_denominator(const std::vector<mpq_class>& v) {
  mpz_class l = 1;
  for (const mpq_class& x : v) {
    if (x.get_den() != 1) {
      mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den_mpz_t());
    }
  }
  return l;
}

// the rational n / d in lowest terms
mpq_class quotient(const mpz_class& n, const mpz_class& d) {
  mpq_class q;
  mpz_set(q.get_num_mpz_t(), n.get_mpz_t());
  mpz_set(q.get_den_mpz_t(), d.get_mpz_t());
  q.canonicalize();
  return q;
}

}  // namespace

// columns: the variables, one slack per inequality, one artificial per row, then the right-hand side. Row i
// (negated where b < 0) is scaled by λ_i to integers, its artificial's coefficient too; the initial basis
// (the artificials) is diag(λ), so D = Π λ and M_i = (Π_{l≠i} λ_l) · (scaled row i).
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
  std::vector<mpz_class> lambda(m);
  std::vector<std::vector<ET>> Q(m);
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
    lambda[i] = common_denominator(row);
    Q[i] = std::move(row);
    basis_.push_back(art_ + i);
  }
  D_ = 1;
  for (const mpz_class& l : lambda) {
    D_ *= l;
  }
  M_.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    const mpz_class f = D_ / lambda[i];  // Π_{l≠i} λ_l
    M_[i].resize(width_);
    for (std::size_t j = 0; j < width_; ++j) {
      const mpq_class& q = Q[i][j];
      if (q != 0) {
        mpz_class v = q.get_num() * (lambda[i] / q.get_den());
        M_[i][j] = v * f;
      }
    }
  }
}


bool ExactSimplex::find_feasible() {
  // maximise −Σ artificials (bounded by 0)
  std::vector<ET> c1(width_ - 1, ET(0));
  for (std::size_t i = 0; i < M_.size(); ++i) {
    c1[art_ + i] = ET(-1);
  }
  optimize(c1, width_ - 1);
  for (std::size_t i = 0; i < M_.size(); ++i) {
    if (basis_[i] >= art_ && M_[i].back() != 0) {
      return false;
    }
  }
  // drive zero-level artificials out of the basis where the row has a nonzero variable or slack entry (a
  // degenerate pivot); a row without one is redundant: its artificial stays basic at zero and never leaves
  // (its entries in the other columns stay zero)
  for (std::size_t i = 0; i < M_.size(); ++i) {
    if (basis_[i] < art_) {
      continue;
    }
    for (std::size_t j = 0; j < art_; ++j) {
      if (M_[i][j] != 0) {
        pivot(i, j);
        break;
      }
    }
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
    fill_ray(*ray);
  }
  return Result::Unbounded;
}


void ExactSimplex::fill_ray(std::vector<ET>& ray) const {
  ray.assign(n_, ET(0));
  if (entering_ < n_) {
    ray[entering_] = ET(1);
  }
  for (std::size_t i = 0; i < M_.size(); ++i) {
    if (basis_[i] < n_) {
      ray[basis_[i]] = -quotient(M_[i][entering_], D_);
    }
  }
}


namespace {

using Interval = CGAL::Interval_nt<false>;

// an enclosure of an integer (mpz_get_d truncates: one ulp either side covers it; huge values give ±inf)
Interval enclose(const mpz_class& z) {
  const double d = z.get_d();
  return Interval(std::nextafter(d, -HUGE_VAL), std::nextafter(d, HUGE_VAL));
}

}  // namespace


geom::Root ExactSimplex::reduced_cost_root(const std::vector<geom::Root>& c, std::size_t j) const {
  using geom::FT;
  geom::Root d = j < n_ ? c[j] * FT(ET(D_)) : geom::Root(0);  // slacks cost nothing
  for (std::size_t i = 0; i < M_.size(); ++i) {
    if (basis_[i] < n_ && M_[i][j] != 0) {
      d -= c[basis_[i]] * FT(ET(M_[i][j]));
    }
  }
  return d / FT(ET(D_));
}


ExactSimplex::Result ExactSimplex::maximize_root(const std::vector<geom::Root>& c, std::vector<ET>* ray) {
  POISE_CHECK_ARG(c.size() == n_, "exact simplex: the objective has the wrong number of coefficients");
  std::vector<Interval> ci;
  ci.reserve(n_);
  for (const geom::Root& x : c) {
    ci.emplace_back(geom::to_interval(x));
  }
  // sign of the reduced cost of a nonbasic variable j: sign(c_j D − Σ c_B(i) M_ij) · sign(D), filtered
  auto improving = [&](std::size_t j) {
    {
      CGAL::Protect_FPU_rounding<true> guard;
      Interval d = j < n_ ? ci[j] * enclose(D_) : Interval(0);
      for (std::size_t i = 0; i < M_.size(); ++i) {
        if (basis_[i] < n_ && M_[i][j] != 0) {
          d -= ci[basis_[i]] * enclose(M_[i][j]);
        }
      }
      if (d.inf() > 0 || d.sup() < 0) {
        return (d.inf() > 0) == (sgn(D_) > 0);
      }
    }
    return reduced_cost_root(c, j).sign() == CGAL::POSITIVE;
  };
  std::vector<char> basic(width_, 0);
  while (true) {
    check_interrupt();
    std::fill(basic.begin(), basic.end(), 0);
    for (std::size_t b : basis_) {
      basic[b] = 1;
    }
    std::size_t enter = art_;
    for (std::size_t j = 0; j < art_ && enter == art_; ++j) {
      if (!basic[j] && improving(j)) {
        enter = j;
      }
    }
    if (enter == art_) {
      return Result::Optimal;
    }
    const std::size_t leave = leaving_row(enter);
    if (leave == M_.size()) {
      entering_ = enter;
      if (ray) {
        fill_ray(*ray);
      }
      return Result::Unbounded;
    }
    pivot(leave, enter);
  }
}


std::vector<ExactSimplex::ET> ExactSimplex::point() const {
  std::vector<ET> x(n_, ET(0));
  for (std::size_t i = 0; i < M_.size(); ++i) {
    if (basis_[i] < n_) {
      x[basis_[i]] = quotient(M_[i].back(), D_);
    }
  }
  return x;
}


bool ExactSimplex::edge_step(std::size_t j, std::vector<std::pair<std::size_t, ET>>& delta) const {
  delta.clear();
  if (j >= n_ || std::find(basis_.begin(), basis_.end(), j) != basis_.end()) {
    return false;
  }
  // θ_max = min over the rows with T_ij = M_ij / D > 0 of x_i / T_ij = M_i,rhs / M_ij
  const int s = sgn(D_);
  std::optional<std::size_t> arg;
  for (std::size_t i = 0; i < M_.size(); ++i) {
    if (sgn(M_[i][j]) * s <= 0) {
      continue;
    }
    if (M_[i].back() == 0) {
      return false;  // degenerate: blocked at θ = 0
    }
    if (!arg || cmp(M_[i].back() * M_[*arg][j], M_[*arg].back() * M_[i][j]) < 0) {
      arg = i;
    }
  }
  const ET theta = arg ? ET(quotient(M_[*arg].back(), M_[*arg][j]) / 2) : ET(1);
  delta.emplace_back(j, theta);
  for (std::size_t i = 0; i < M_.size(); ++i) {
    if (basis_[i] < n_ && M_[i][j] != 0) {
      delta.emplace_back(basis_[i], ET(-theta * quotient(M_[i][j], D_)));
    }
  }
  return true;
}


// Bareiss' exact-division pivot on (r, col): row r unchanged, the others (M_ij M_rc − M_ic M_rj)/D, D ← M_rc
void ExactSimplex::pivot(std::size_t r, std::size_t col) {
  const mpz_class p = M_[r][col];
  POISE_ASSERT(p != 0);
  mpz_class t;
  for (std::size_t i = 0; i < M_.size(); ++i) {
    if (i == r) {
      continue;
    }
    std::vector<IT>& row = M_[i];
    const mpz_class f = row[col];
    for (std::size_t j = 0; j < width_; ++j) {
      if (f == 0) {
        if (row[j] != 0) {
          row[j] *= p;
          mpz_divexact(row[j].get_mpz_t(), row[j].get_mpz_t(), D_.get_mpz_t());
        }
        continue;
      }
      const IT& rj = M_[r][j];
      if (row[j] == 0 && rj == 0) {
        continue;
      }
      t = row[j] * p;
      if (rj != 0) {
        t -= f * rj;
      }
      mpz_divexact(row[j].get_mpz_t(), t.get_mpz_t(), D_.get_mpz_t());
    }
  }
  D_ = p;
  basis_[r] = col;
}


// the reduced cost c_j − Σ c_B(i) M_ij / D has the sign of (c_j D − Σ c_B(i) M_ij) · sign(D)
int ExactSimplex::reduced_cost_sign(const std::vector<IT>& c, std::size_t j) const {
  mpz_class d = c[j] * D_;
  for (std::size_t i = 0; i < M_.size(); ++i) {
    const IT& cb = c[basis_[i]];
    if (cb != 0 && M_[i][j] != 0) {
      d -= cb * M_[i][j];
    }
  }
  return sgn(d) * sgn(D_);
}


// maximise c·x over the first ncols columns (Bland's rule: the first improving column enters, ratio ties go
// to the smallest basic index); false when unbounded (entering_ is the unbounded column)
bool ExactSimplex::optimize(const std::vector<ET>& c_q, std::size_t ncols) {
  // a positive multiple of c with integer entries: the same optimum, the same signs
  const mpz_class l = common_denominator(c_q);
  std::vector<IT> c(width_, IT(0));
  for (std::size_t j = 0; j < c_q.size() && j < width_; ++j) {
    if (c_q[j] != 0) {
      c[j] = c_q[j].get_num() * (l / c_q[j].get_den());
    }
  }
  std::vector<char> basic(width_, 0);
  while (true) {
    check_interrupt();  // one exact pivot costs O(k) integer operations on k contacts
    std::fill(basic.begin(), basic.end(), 0);
    for (std::size_t b : basis_) {
      basic[b] = 1;
    }
    std::size_t enter = ncols;
    for (std::size_t j = 0; j < ncols && enter == ncols; ++j) {
      if (!basic[j] && reduced_cost_sign(c, j) > 0) {
        enter = j;
      }
    }
    if (enter == ncols) {
      return true;
    }
    const std::size_t leave = leaving_row(enter);
    if (leave == M_.size()) {
      entering_ = enter;
      return false;
    }
    pivot(leave, enter);
  }
}


// ratio test over the rows with T_ie = M_ie / D > 0; ratios M_i,rhs / M_ie (denominators of one sign)
std::size_t ExactSimplex::leaving_row(std::size_t enter) const {
  const int s = sgn(D_);
  std::size_t leave = M_.size();
  mpz_class lhs, rhs;
  for (std::size_t i = 0; i < M_.size(); ++i) {
    if (sgn(M_[i][enter]) * s <= 0) {
      continue;
    }
    if (leave == M_.size()) {
      leave = i;
      continue;
    }
    // ratio_i < ratio_leave  ⇔  M_i,rhs M_leave,e < M_leave,rhs M_i,e  (the product of the denominators is > 0)
    lhs = M_[i].back() * M_[leave][enter];
    rhs = M_[leave].back() * M_[i][enter];
    const int cmp_lr = cmp(lhs, rhs);
    if (cmp_lr < 0 || (cmp_lr == 0 && basis_[i] < basis_[leave])) {
      leave = i;
    }
  }
  return leave;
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
