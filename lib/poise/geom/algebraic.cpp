#include "poise/geom/algebraic.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include <gmpxx.h>
#include <mpfr.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/mpz_class.h>
#include <CGAL/version.h>

#include "poise/core/check.hpp"
#include "poise/core/limits.hpp"

namespace poise::geom {

namespace {
using ET = FT::ET;
static_assert(std::is_same_v<ET, mpq_class>, "the field arithmetic reads the GMP rationals of the kernel");
using Integer = mpz_class;
using Interval = CGAL::Interval_nt<false>;

// ---- exact coefficients ------------------------------------------------------------------------------------
// The coefficients of a Root are FT handles, but the field arithmetic computes them on the GMP rationals
// directly and stores each result as an exact leaf: the canonical form needs an exact zero test of every
// coefficient sum (frequent exact cancellations: persisting and conforming contacts), which on lazy FT sums
// evaluated their whole DAG (std::call_once, a futex syscall, an MPFR interval per node). A leaf's interval
// is the cheap truncated double widened by one ulp (exact rationals: the filter only needs an enclosure).

// an enclosure of e: mpq_get_d truncates toward zero, so e lies between d and its next double away from 0
Interval enclosure(const ET& e) {
  const int s = mpq_sgn(e.get_mpq_t());
  if (s == 0) return Interval(0);
  const double d = mpq_get_d(e.get_mpq_t());
  // an integer of at most 53 bits is a double exactly
  if (mpz_cmp_ui(mpq_denref(e.get_mpq_t()), 1) == 0 && mpz_sizeinbase(mpq_numref(e.get_mpq_t()), 2) <= 53) {
    return Interval(d);
  }
  // near the overflow or subnormal ranges the truncation is system dependent: the directed MPFR route
  if (!std::isfinite(d) || std::abs(d) < 1e-290 || std::abs(d) > 1e290) return Interval(CGAL::to_interval(e));
  return s > 0 ? Interval(d, std::nextafter(d, HUGE_VAL)) : Interval(std::nextafter(d, -HUGE_VAL), d);
}

// an FT leaf holding e (not lazy: its exact value is there from the start)
struct ExactLeaf final : CGAL::Lazy_exact_nt_rep<ET> {
  ExactLeaf(const Interval& i, ET&& e) : CGAL::Lazy_exact_nt_rep<ET>(i, std::move(e)) {}
  void update_exact() const override {}
};
FT leaf(ET&& e) {
  const Interval i = enclosure(e);
  return FT(new ExactLeaf(i, std::move(e)));
}

// the exact value of q; for a leaf without std::call_once (whose first pass costs a futex syscall). The
// peek reads the representation of CGAL 5.5's Lazy_exact_nt (Debian 12); other versions take exact().
const ET& ex(const FT& q) {
#if CGAL_VERSION_NR >= 1050500000 && CGAL_VERSION_NR < 1050600000
  using Rep = FT::Self_rep;
  const auto* r = static_cast<const Rep*>(static_cast<CGAL::Rep*>(q.for_compact_container()));
  if (!r->is_lazy()) {
    std::atomic_thread_fence(std::memory_order_acquire);
    return r->exact_unsafe();
  }
#endif
  return q.exact();
}

// the sign of q: its interval, else its exact value
CGAL::Sign sign_ft(const FT& q) {
  const Interval& i = q.approx();
  if (i.inf() > 0) return CGAL::POSITIVE;
  if (i.sup() < 0) return CGAL::NEGATIVE;
  if (i.inf() == 0 && i.sup() == 0) return CGAL::ZERO;
  return CGAL::enum_cast<CGAL::Sign>(mpq_sgn(ex(q).get_mpq_t()));
}
CGAL::Comparison_result compare_ft(const FT& a, const FT& b) {
  const Interval &i = a.approx(), &j = b.approx();
  if (i.sup() < j.inf()) return CGAL::SMALLER;
  if (i.inf() > j.sup()) return CGAL::LARGER;
  const int c = mpq_cmp(ex(a).get_mpq_t(), ex(b).get_mpq_t());
  return c < 0 ? CGAL::SMALLER : (c > 0 ? CGAL::LARGER : CGAL::EQUAL);
}
FT add_ft(const FT& a, const FT& b) { return leaf(ET(ex(a) + ex(b))); }
FT sub_ft(const FT& a, const FT& b) { return leaf(ET(ex(a) - ex(b))); }
// whether q is exactly 1 (a point interval encloses only its point)
bool is_one(const FT& q) { return q.approx().inf() == 1 && q.approx().sup() == 1; }
FT mul_ft(const FT& a, const FT& b) {
  if (is_one(a)) return b;
  if (is_one(b)) return a;
  return leaf(ET(ex(a) * ex(b)));
}
FT neg_ft(const FT& a) { return leaf(ET(-ex(a))); }
}  // namespace

// ---- the field descriptor ----------------------------------------------------------------------------------

class Field {
 public:
  /// the generators b_j (ascending), their refined base elements c_j = k_j² b_j, and √b_j as intervals
  std::vector<Integer> b, c, k;
  std::vector<Interval> sqrt_b;
};

namespace {

const std::vector<long>& small_primes() {
  static const std::vector<long> primes = [] {
    std::vector<long> p;
    for (long n = 2; n < 1000; ++n) {
      bool prime = true;
      for (long d : p) {
        if (d * d > n) break;
        if (n % d == 0) {
          prime = false;
          break;
        }
      }
      if (prime) p.push_back(n);
    }
    return p;
  }();
  return primes;
}

bool is_square(const Integer& z) { return mpz_perfect_square_p(z.get_mpz_t()) != 0; }
Integer isqrt(const Integer& z) {
  Integer r;
  mpz_sqrt(r.get_mpz_t(), z.get_mpz_t());
  return r;
}
bool divides(const Integer& d, const Integer& z) { return mpz_divisible_p(z.get_mpz_t(), d.get_mpz_t()) != 0; }
Integer exact_div(const Integer& z, const Integer& d) {
  Integer q;
  mpz_divexact(q.get_mpz_t(), z.get_mpz_t(), d.get_mpz_t());
  return q;
}

// gcd factor refinement: pairwise coprime c (each > 1, none a square) such that every input is a product of
// powers of them; no factoring (each step replaces a, b with a/g, g, b/g: the product strictly decreases)
std::vector<Integer> refine(std::vector<Integer> in) {
  const std::vector<Integer> inputs = in;
  std::vector<Integer> out;
  auto push = [&](Integer z) {
    while (z > 1 && is_square(z)) {
      z = isqrt(z);
    }
    if (z > 1) in.push_back(z);
  };
  std::vector<Integer> pending;
  pending.swap(in);
  for (Integer& z : pending) push(z);
  while (!in.empty()) {
    Integer z = in.back();
    in.pop_back();
    bool merged = false;
    for (std::size_t i = 0; i < out.size(); ++i) {
      Integer g = gcd(z, out[i]);
      if (g == 1) continue;
      const Integer a = exact_div(out[i], g), bq = exact_div(z, g);
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
      push(g);
      push(a);
      push(bq);
      merged = true;
      break;
    }
    if (!merged) out.push_back(z);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  // only the elements of odd multiplicity in some input generate: the others contribute squares
  std::vector<Integer> used;
  for (const Integer& c : out) {
    bool odd = false;
    for (Integer z : inputs) {
      unsigned e = 0;
      while (divides(c, z)) {
        z = exact_div(z, c);
        ++e;
      }
      odd = odd || e % 2 == 1;
    }
    if (odd) used.push_back(c);
  }
  return used;
}

FieldPtr make_field(const std::vector<Integer>& base) {
  if (base.empty()) return nullptr;
  // strip small square factors: c = k²·b (b not a square since c is not)
  std::vector<std::array<Integer, 3>> g;  // b, c, k
  for (const Integer& c : base) {
    Integer b = c, k = 1;
    for (long p : small_primes()) {
      const Integer pp = Integer(p) * Integer(p);
      if (pp > b) break;
      while (divides(pp, b)) {
        b = exact_div(b, pp);
        k *= p;
      }
    }
    g.push_back({b, c, k});
  }
  std::sort(g.begin(), g.end(), [](const auto& x, const auto& y) { return x[0] < y[0]; });
  auto f = std::make_shared<Field>();
  CGAL::Protect_FPU_rounding<true> guard;
  for (const auto& e : g) {
    f->b.push_back(e[0]);
    f->c.push_back(e[1]);
    f->k.push_back(e[2]);
    f->sqrt_b.push_back(CGAL::sqrt(Interval(CGAL::to_interval(e[0]))));
  }
  return f;
}

// √z = s·√b_S in f when z is a product of powers of f's c_j and b_j times a square (always when z is a
// product of powers of the c_j, or one of the b_j); nullopt otherwise (z may still lie in f: the callers
// then refine f with z, correct and only larger)
struct Expressed {
  Integer s;
  Monomial m;
};
std::optional<Expressed> express(Integer z, const Field& f) {
  Expressed out{Integer(1), Monomial()};
  auto times_root = [&](std::size_t j) {  // out·√b_j
    if (out.m.test(j)) {
      out.s *= f.b[j];
      out.m = out.m.without(j);
    } else {
      out.m = out.m ^ Monomial::single(j);
    }
  };
  for (std::size_t j = 0; j < f.c.size(); ++j) {
    unsigned e = 0, d = 0;
    while (divides(f.c[j], z)) {
      z = exact_div(z, f.c[j]);
      ++e;
    }
    while (divides(f.b[j], z)) {
      z = exact_div(z, f.b[j]);
      ++d;
    }
    // √(c^e b^d) = c^⌊e/2⌋ (k√b)^(e mod 2) b^⌊d/2⌋ √b^(d mod 2)
    Integer p;
    mpz_pow_ui(p.get_mpz_t(), f.c[j].get_mpz_t(), e / 2);
    out.s *= p;
    mpz_pow_ui(p.get_mpz_t(), f.b[j].get_mpz_t(), d / 2);
    out.s *= p;
    if (e % 2 == 1) {
      out.s *= f.k[j];
      times_root(j);
    }
    if (d % 2 == 1) {
      times_root(j);
    }
  }
  if (!is_square(z)) return std::nullopt;
  out.s *= isqrt(z);
  return out;
}

// whether a ⊇ b: every generator of b is a product of a's generators times a rational square (express
// decides it exactly, a's base being pairwise coprime)
bool contains_generators(const Field& a, const Field& b) {
  for (const Integer& x : b.b) {
    if (!std::binary_search(a.b.begin(), a.b.end(), x) && !express(x, a)) return false;
  }
  return true;
}

// b_S as an integer
Integer radicand(const Field& f, const Monomial& m) {
  Integer r = 1;
  m.for_each([&](std::size_t j) { r *= f.b[j]; });
  return r;
}

FT to_ft(const Integer& z) { return leaf(ET(z)); }
// n/d in lowest terms
ET ratio(const Integer& n, const Integer& d) {
  ET q(n, d);
  q.canonicalize();
  return q;
}

void check_terms(std::size_t n, const char* what) {
  POISE_CHECK_ARG(n <= limits::max_algebraic_terms,
                  std::string("exact algebraic number: ") + what + " would have " + std::to_string(n) +
                      " terms, more than the limit of " + std::to_string(limits::max_algebraic_terms) +
                      " (square roots of too many square classes combined in one value)");
}

}  // namespace

std::string to_string(const FieldPtr& f) {
  if (!f) return "Q";
  std::string s = "Q(";
  for (std::size_t j = 0; j < f->b.size(); ++j) {
    s += (j ? ", sqrt(" : "sqrt(") + f->b[j].get_str() + ")";
  }
  return s + ")";
}

std::size_t generator_count(const FieldPtr& f) { return f ? f->b.size() : 0; }

namespace {
Integer radicand_integer(const FT& q) {
  POISE_CHECK_ARG(CGAL::is_positive(q), "sqrt_root: the square root of a nonpositive number " +
                                            to_rational_string(q) + " is not real");
  const ET& e = ex(q);
  return Integer(e.get_num() * e.get_den());  // √(p/q) = √(p·q)/q
}
}  // namespace

FieldPtr field_of(const std::vector<FT>& radicands) {
  std::vector<Integer> z;
  for (const FT& q : radicands) {
    z.push_back(radicand_integer(q));
  }
  return make_field(refine(z));
}

FieldPtr join(const FieldPtr& a, const FieldPtr& b) {
  if (!a || a == b) return b ? b : a;
  if (!b) return a;
  if (contains_generators(*a, *b)) return a;
  if (contains_generators(*b, *a)) return b;
  std::vector<Integer> z = a->b;
  z.insert(z.end(), b->b.begin(), b->b.end());
  return make_field(refine(z));
}

// ---- monomials ---------------------------------------------------------------------------------------------

Monomial Monomial::single(std::size_t j) {
  Monomial m;
  m.w_.assign(j / 64 + 1, 0);
  m.w_[j / 64] = std::uint64_t(1) << (j % 64);
  return m;
}

bool Monomial::test(std::size_t j) const { return j / 64 < w_.size() && ((w_[j / 64] >> (j % 64)) & 1u); }

void Monomial::trim() {
  while (!w_.empty() && w_.back() == 0) w_.pop_back();
}

Monomial operator^(const Monomial& a, const Monomial& b) {
  Monomial r = a.w_.size() >= b.w_.size() ? a : b;
  const Monomial& s = a.w_.size() >= b.w_.size() ? b : a;
  for (std::size_t k = 0; k < s.w_.size(); ++k) r.w_[k] ^= s.w_[k];
  r.trim();
  return r;
}

Monomial Monomial::without(std::size_t j) const {
  Monomial r = *this;
  if (r.test(j)) {
    r.w_[j / 64] ^= std::uint64_t(1) << (j % 64);
    r.trim();
  }
  return r;
}

std::size_t Monomial::top() const {
  POISE_ASSERT(!w_.empty());
  return (w_.size() - 1) * 64 + 63 - static_cast<std::size_t>(__builtin_clzll(w_.back()));
}

bool operator<(const Monomial& a, const Monomial& b) {
  if (a.w_.size() != b.w_.size()) return a.w_.size() < b.w_.size();
  for (std::size_t k = a.w_.size(); k-- > 0;) {
    if (a.w_[k] != b.w_[k]) return a.w_[k] < b.w_[k];
  }
  return false;
}

// ---- values ------------------------------------------------------------------------------------------------

namespace {

// x on the field f ⊇ x's field (every generator of x's field expressed in f)
Root lift(const Root& x, const FieldPtr& f) {
  if (x.is_rational() || x.field() == f) return x;
  const Field& g = *x.field();
  std::vector<Expressed> gen;
  gen.reserve(g.b.size());
  for (const Integer& b : g.b) {
    std::optional<Expressed> e = express(b, *f);
    POISE_ASSERT(e.has_value());
    gen.push_back(*e);
  }
  FT a0 = x.rational_part();
  std::vector<Root::Term> t;
  for (const Root::Term& term : x.terms()) {
    Integer s = 1;
    Monomial m;
    term.m.for_each([&](std::size_t j) {
      // √b_S·√b_T = b_{S∩T}·√b_{S△T} in f
      const Monomial both = m ^ gen[j].m;
      Integer common = 1;
      m.for_each([&](std::size_t i) {
        if (gen[j].m.test(i)) common *= f->b[i];
      });
      s *= gen[j].s * common;
      m = both;
    });
    const FT c = leaf(ET(ex(term.c) * s));
    if (m.empty()) {
      a0 = add_ft(a0, c);
    } else {
      t.push_back({m, c});
    }
  }
  std::sort(t.begin(), t.end(), [](const Root::Term& p, const Root::Term& q) { return p.m < q.m; });
  // distinct generators of g map to coprime sets of f: distinct monomials stay distinct
  return Root::from_parts(a0, Root::Terms(t.begin(), t.end()), f);
}

// both on one field
std::pair<Root, Root> common(const Root& x, const Root& y) {
  if (x.field() == y.field() || x.is_rational() || y.is_rational()) return {x, y};
  const FieldPtr f = join(x.field(), y.field());
  return {lift(x, f), lift(y, f)};
}

const FieldPtr& field_of_pair(const Root& x, const Root& y) { return x.is_rational() ? y.field() : x.field(); }

// a ± b exactly, a itself when b = 0
FT add_or_sub(const FT& a, const FT& b, bool negate_b) {
  if (sign_ft(b) == CGAL::ZERO) return a;
  return negate_b ? sub_ft(a, b) : add_ft(a, b);
}

// whether x is the rational 0 (its leaf interval, or its exact value)
bool is_zero_value(const Root& x) { return x.is_rational() && sign_ft(x.rational_part()) == CGAL::ZERO; }

Root add(const Root& x0, const Root& y0, bool negate_y) {
  // an exact zero operand (frequent: twist rows, sums started at 0) costs no new coefficients
  if (is_zero_value(y0)) return x0;
  if (is_zero_value(x0)) return negate_y ? -y0 : y0;
  if (y0.is_rational() && x0.is_rational()) {
    return Root(add_or_sub(x0.rational_part(), y0.rational_part(), negate_y));
  }
  auto [x, y] = common(x0, y0);
  const FT a0 = add_or_sub(x.rational_part(), y.rational_part(), negate_y);
  Root::Terms t;
  t.reserve(x.terms().size() + y.terms().size());
  auto i = x.terms().begin(), ie = x.terms().end();
  auto j = y.terms().begin(), je = y.terms().end();
  while (i != ie || j != je) {
    if (j == je || (i != ie && i->m < j->m)) {
      t.push_back(*i++);
    } else if (i == ie || j->m < i->m) {
      t.push_back({j->m, negate_y ? neg_ft(j->c) : j->c});
      ++j;
    } else {
      ET c = negate_y ? ET(ex(i->c) - ex(j->c)) : ET(ex(i->c) + ex(j->c));
      if (mpq_sgn(c.get_mpq_t()) != 0) t.push_back({i->m, leaf(std::move(c))});
      ++i;
      ++j;
    }
  }
  check_terms(t.size(), "a sum");
  FieldPtr f = t.empty() ? nullptr : field_of_pair(x, y);
  return Root::from_parts(a0, std::move(t), std::move(f));
}

Root scale(const Root& x, const FT& s) {
  if (x.is_rational()) {
    if (sign_ft(x.rational_part()) == CGAL::ZERO || sign_ft(s) == CGAL::ZERO) return Root(0);
    return Root(mul_ft(x.rational_part(), s));
  }
  if (sign_ft(s) == CGAL::ZERO) return Root(0);
  const ET& e = ex(s);
  if (e == 1) return x;
  if (e == -1) return -x;
  Root::Terms t = x.terms();
  for (Root::Term& term : t) term.c = leaf(ET(ex(term.c) * e));
  return Root::from_parts(mul_ft(x.rational_part(), s), std::move(t), x.field());
}

Root multiply(const Root& x0, const Root& y0) {
  if (x0.is_rational() && y0.is_rational()) return Root(mul_ft(x0.rational_part(), y0.rational_part()));
  if (y0.is_rational()) return scale(x0, y0.rational_part());
  if (x0.is_rational()) return scale(y0, x0.rational_part());
  auto [x, y] = common(x0, y0);
  const Field& f = *x.field();
  const std::size_t nx = x.terms().size(), ny = y.terms().size();
  POISE_CHECK_ARG(nx * ny <= 16 * limits::max_algebraic_terms,
                  "exact algebraic number: a product of values of " + std::to_string(nx) + " and " +
                      std::to_string(ny) + " terms, more than the limit of " +
                      std::to_string(limits::max_algebraic_terms) + " terms per value allows");
  const ET &xa = ex(x.rational_part()), &ya = ex(y.rational_part());
  ET a0 = xa * ya;
  struct Exact {
    Monomial m;
    ET c;
  };
  std::vector<Exact> t;
  t.reserve(nx * ny + nx + ny);
  if (mpq_sgn(ya.get_mpq_t()) != 0) {
    for (const Root::Term& a : x.terms()) t.push_back({a.m, ex(a.c) * ya});
  }
  if (mpq_sgn(xa.get_mpq_t()) != 0) {
    for (const Root::Term& b : y.terms()) t.push_back({b.m, ex(b.c) * xa});
  }
  for (const Root::Term& a : x.terms()) {
    for (const Root::Term& b : y.terms()) {
      Monomial m = a.m ^ b.m;
      Integer common_b = 1;
      a.m.for_each([&](std::size_t j) {
        if (b.m.test(j)) common_b *= f.b[j];
      });
      ET c = ex(a.c) * ex(b.c);
      if (common_b != 1) c *= common_b;
      if (m.empty()) {
        a0 += c;
      } else {
        t.push_back({std::move(m), std::move(c)});
      }
    }
  }
  std::stable_sort(t.begin(), t.end(), [](const Exact& p, const Exact& q) { return p.m < q.m; });
  Root::Terms out;
  for (std::size_t i = 0; i < t.size();) {
    std::size_t j = i + 1;
    ET c = std::move(t[i].c);
    while (j < t.size() && t[j].m == t[i].m) c += t[j++].c;
    // a single contribution is a product of nonzeros; a sum may cancel
    if (mpq_sgn(c.get_mpq_t()) != 0) out.push_back({t[i].m, leaf(std::move(c))});
    i = j;
  }
  check_terms(out.size(), "a product");
  FieldPtr fp = out.empty() ? nullptr : x.field();
  return Root::from_parts(leaf(std::move(a0)), std::move(out), std::move(fp));
}

// x = u + v·√b_j with u, v free of √b_j
std::pair<Root, Root> split(const Root& x, std::size_t j) {
  Root::Terms tu, tv;
  const Field& f = *x.field();
  (void)f;
  for (const Root::Term& term : x.terms()) {
    if (term.m.test(j)) {
      tv.push_back({term.m.without(j), term.c});
    } else {
      tu.push_back(term);
    }
  }
  // v's rational part is the coefficient of √b_j alone (its monomial became empty)
  FT v0(0);
  if (!tv.empty() && tv.front().m.empty()) {
    v0 = tv.front().c;
    tv.erase(tv.begin());
  }
  FieldPtr fu = tu.empty() ? nullptr : x.field(), fv = tv.empty() ? nullptr : x.field();
  return {Root::from_parts(x.rational_part(), std::move(tu), fu), Root::from_parts(v0, std::move(tv), fv)};
}

// u − v√b_j (the conjugate over the other generators)
Root conjugate(const Root& x, std::size_t j) {
  Root::Terms t = x.terms();
  for (Root::Term& term : t) {
    if (term.m.test(j)) term.c = neg_ft(term.c);
  }
  return Root::from_parts(x.rational_part(), std::move(t), x.field());
}

Root inverse(const Root& y) {
  if (y.is_rational()) {
    POISE_CHECK_ARG(sign_ft(y.rational_part()) != CGAL::ZERO, "exact algebraic number: division by zero");
    return Root(leaf(ET(1 / ex(y.rational_part()))));
  }
  // y·ȳ = u² − b v² (y = u + v√b_j) lies in the field without √b_j and is nonzero (the √b_S are
  // independent); formed from u and v, not as y·ȳ, whose cancelling √b_j terms would each cost an exact
  // zero test of the lazy rationals
  const std::size_t j = y.terms().back().m.top();
  const auto [u, v] = split(y, j);
  const Root norm = multiply(u, u) - scale(multiply(v, v), to_ft(y.field()->b[j]));
  return multiply(conjugate(y, j), inverse(norm));
}

// ---- signs -------------------------------------------------------------------------------------------------

Interval filter(const Root& x) {
  Interval s = CGAL::approx(x.rational_part());
  const Field& f = *x.field();
  for (const Root::Term& term : x.terms()) {
    Interval r(1);
    term.m.for_each([&](std::size_t j) { r = r * f.sqrt_b[j]; });
    s = s + CGAL::approx(term.c) * r;
  }
  return s;
}

// directed MPFR bounds of x at precision p
struct Mpfr {
  mpfr_t v;
  explicit Mpfr(mpfr_prec_t p) { mpfr_init2(v, p); }
  ~Mpfr() { mpfr_clear(v); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
};

void bounds(const Root& x, mpfr_prec_t p, mpfr_t lo, mpfr_t hi) {
  Mpfr a(p), b(p), s(p), t(p), u(p), w(p);
  auto rational_bounds = [&](const FT& q, mpfr_t l, mpfr_t h) {
    const ET& e = ex(q);
    mpfr_set_q(l, e.get_mpq_t(), MPFR_RNDD);
    mpfr_set_q(h, e.get_mpq_t(), MPFR_RNDU);
  };
  rational_bounds(x.rational_part(), lo, hi);
  if (x.is_rational()) return;
  const Field& f = *x.field();
  for (const Root::Term& term : x.terms()) {
    const Integer r = radicand(f, term.m);
    mpfr_set_z(w.v, r.get_mpz_t(), MPFR_RNDD);
    mpfr_sqrt(s.v, w.v, MPFR_RNDD);  // √b_S ∈ [s, t], s > 0
    mpfr_set_z(w.v, r.get_mpz_t(), MPFR_RNDU);
    mpfr_sqrt(t.v, w.v, MPFR_RNDU);
    rational_bounds(term.c, a.v, b.v);  // c ∈ [a, b]
    // [a, b]·[s, t] with s > 0
    if (mpfr_sgn(a.v) >= 0) {
      mpfr_mul(u.v, a.v, s.v, MPFR_RNDD);
      mpfr_mul(w.v, b.v, t.v, MPFR_RNDU);
    } else if (mpfr_sgn(b.v) <= 0) {
      mpfr_mul(u.v, a.v, t.v, MPFR_RNDD);
      mpfr_mul(w.v, b.v, s.v, MPFR_RNDU);
    } else {
      mpfr_mul(u.v, a.v, t.v, MPFR_RNDD);
      mpfr_mul(w.v, b.v, t.v, MPFR_RNDU);
    }
    mpfr_add(lo, lo, u.v, MPFR_RNDD);
    mpfr_add(hi, hi, w.v, MPFR_RNDU);
  }
}

constexpr mpfr_prec_t first_precision = 128, last_precision = 1 << 14;

CGAL::Sign sign_of(const Root& x) {
  if (x.is_rational()) return sign_ft(x.rational_part());
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const Interval i = filter(x);
    if (i.inf() > 0) return CGAL::POSITIVE;
    if (i.sup() < 0) return CGAL::NEGATIVE;
  }
  // x ≠ 0 (canonical form with a term): intervals of growing precision decide it
  for (mpfr_prec_t p = first_precision; p <= last_precision; p *= 2) {
    Mpfr lo(p), hi(p);
    bounds(x, p, lo.v, hi.v);
    if (mpfr_sgn(lo.v) > 0) return CGAL::POSITIVE;
    if (mpfr_sgn(hi.v) < 0) return CGAL::NEGATIVE;
  }
  // exact: x = u + v√b_j
  const std::size_t j = x.terms().back().m.top();
  auto [u, v] = split(x, j);
  const CGAL::Sign su = sign_of(u), sv = sign_of(v);
  if (sv == CGAL::ZERO || sv == su) return su == CGAL::ZERO ? sv : su;
  if (su == CGAL::ZERO) return sv;
  const Root d = multiply(u, u) - multiply(multiply(v, v), Root(to_ft(x.field()->b[j])));
  return su == CGAL::POSITIVE ? sign_of(d) : CGAL::opposite(sign_of(d));
}

}  // namespace

Root Root::from_parts(FT a0, Terms t, FieldPtr f) {
  Root r(std::move(a0));
  r.t_ = std::move(t);
  r.f_ = r.t_.empty() ? nullptr : std::move(f);
  return r;
}

Root::Root(const FT& a0, const FT& a1, const FT& r) : Root(a0 + sqrt_root(r) * a1) {}

Root Root::operator-() const {
  Terms t = t_;
  for (Term& term : t) term.c = neg_ft(term.c);
  return from_parts(sign_ft(a0_) == CGAL::ZERO ? a0_ : neg_ft(a0_), std::move(t), f_);
}

Root& Root::operator+=(const Root& y) { return *this = add(*this, y, false); }
Root& Root::operator-=(const Root& y) { return *this = add(*this, y, true); }
Root& Root::operator*=(const Root& y) { return *this = multiply(*this, y); }
Root& Root::operator/=(const Root& y) { return *this = *this / y; }

CGAL::Sign Root::sign() const { return sign_of(*this); }

Root operator+(const Root& x, const Root& y) { return add(x, y, false); }
Root operator-(const Root& x, const Root& y) { return add(x, y, true); }
Root operator*(const Root& x, const Root& y) { return multiply(x, y); }
Root operator/(const Root& x, const Root& y) {
  if (y.is_rational()) {
    POISE_CHECK_ARG(sign_ft(y.rational_part()) != CGAL::ZERO, "exact algebraic number: division by zero");
    return scale(x, leaf(ET(1 / ex(y.rational_part()))));
  }
  return multiply(x, inverse(y));
}
Root operator*(const Root& x, const FT& y) { return scale(x, y); }
Root operator*(const FT& x, const Root& y) { return scale(y, x); }
Root operator/(const Root& x, const FT& y) {
  POISE_CHECK_ARG(sign_ft(y) != CGAL::ZERO, "exact algebraic number: division by zero");
  return scale(x, leaf(ET(1 / ex(y))));
}
Root operator+(const Root& x, const FT& y) { return add(x, Root(y), false); }
Root operator+(const FT& x, const Root& y) { return add(Root(x), y, false); }
Root operator-(const Root& x, const FT& y) { return add(x, Root(y), true); }
Root operator-(const FT& x, const Root& y) { return add(Root(x), y, true); }
Root operator/(const FT& x, const Root& y) { return Root(x) / y; }

CGAL::Comparison_result compare(const Root& x, const Root& y) {
  if (x.is_rational() && y.is_rational()) return compare_ft(x.rational_part(), y.rational_part());
  return CGAL::enum_cast<CGAL::Comparison_result>((x - y).sign());
}

bool operator==(const Root& x, const Root& y) {
  if (x.is_rational() && y.is_rational()) return compare_ft(x.rational_part(), y.rational_part()) == CGAL::EQUAL;
  return is_zero_value(x - y);
}

Root sqrt_root(const FT& q) { return sqrt_root(q, nullptr); }

Root sqrt_root(const FT& q, const FieldPtr& f) {
  const Integer z = radicand_integer(q);
  const Integer den(ex(q).get_den());
  if (is_square(z)) return Root(leaf(ratio(isqrt(z), den)));
  FieldPtr g = f;
  std::optional<Expressed> e = g ? express(z, *g) : std::nullopt;
  if (!e) {
    // z is a product of powers of the refined base of f's generators and z
    std::vector<Integer> base = f ? f->b : std::vector<Integer>{};
    base.push_back(z);
    g = make_field(refine(base));
    if (f && contains_generators(*g, *f) && g->b.size() == f->b.size()) g = f;
    e = express(z, *g);
    POISE_ASSERT(e.has_value());
  }
  const FT s = leaf(ratio(e->s, den));
  if (e->m.empty()) return Root(s);
  Root::Terms t;
  t.push_back({e->m, s});
  return Root::from_parts(FT(0), std::move(t), g);
}

Root in_field(const Root& x, const FieldPtr& f) {
  if (x.is_rational() || !f || x.field() == f) return x;
  return lift(x, join(f, x.field()));
}

std::optional<FT> rational_value(const Root& x) {
  if (x.is_rational()) return x.rational_part();
  return std::nullopt;
}

std::string to_exact_string(const Root& x) {
  if (x.is_rational()) return to_rational_string(x.rational_part());
  const Field& f = *x.field();
  std::vector<std::pair<Integer, const Root::Term*>> terms;
  for (const Root::Term& t : x.terms()) terms.emplace_back(radicand(f, t.m), &t);
  std::sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string s;
  if (!CGAL::is_zero(x.rational_part())) s = to_rational_string(x.rational_part());
  for (const auto& [r, t] : terms) {
    const bool neg = CGAL::is_negative(t->c);
    const FT ac = neg ? -t->c : t->c;
    const std::string root = "sqrt(" + r.get_str() + ")";
    const std::string term = ac == FT(1) ? root : to_rational_string(ac) + "*" + root;
    if (s.empty()) {
      s = (neg ? "-" : "") + term;
    } else {
      s += (neg ? " - " : " + ") + term;
    }
  }
  return s;
}

std::pair<double, double> to_interval(const Root& x) {
  if (x.is_rational()) return CGAL::to_interval(x.rational_part());
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const Interval i = filter(x);
    if (i.inf() > 0 || i.sup() < 0) return {i.inf(), i.sup()};
  }
  const CGAL::Sign sg = x.sign();
  for (mpfr_prec_t p = first_precision;; p *= 2) {
    Mpfr lo(p), hi(p);
    bounds(x, p, lo.v, hi.v);
    if (mpfr_sgn(lo.v) == sg && mpfr_sgn(hi.v) == sg) {
      double l = mpfr_get_d(lo.v, MPFR_RNDD), h = mpfr_get_d(hi.v, MPFR_RNDU);
      return {l, h};
    }
    if (p >= last_precision) {
      // the sign is exact; the magnitude is below the last precision's resolution
      double l = mpfr_get_d(lo.v, MPFR_RNDD), h = mpfr_get_d(hi.v, MPFR_RNDU);
      return sg == CGAL::POSITIVE ? std::pair<double, double>{0.0, h} : std::pair<double, double>{l, 0.0};
    }
  }
}

double to_double(const Root& x) {
  if (x.is_rational()) return to_double(x.rational_part());
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const Interval i = filter(x);
    // tight and of one sign: the midpoint is within a few ulps
    if ((i.inf() > 0 || i.sup() < 0) && std::isfinite(i.inf()) && std::isfinite(i.sup()) &&
        i.sup() - i.inf() <= 4 * std::numeric_limits<double>::epsilon() * std::max(-i.inf(), i.sup())) {
      return i.inf() + (i.sup() - i.inf()) / 2;
    }
  }
  const CGAL::Sign sg = x.sign();
  for (mpfr_prec_t p = first_precision;; p *= 2) {
    Mpfr lo(p), hi(p);
    bounds(x, p, lo.v, hi.v);
    const double l = mpfr_get_d(lo.v, MPFR_RNDN), h = mpfr_get_d(hi.v, MPFR_RNDN);
    if ((l == h && mpfr_sgn(lo.v) == sg && mpfr_sgn(hi.v) == sg) || p >= last_precision) {
      double d = sg == CGAL::POSITIVE ? std::max(h, 0.0) : std::min(l, 0.0);
      if (d == 0) {
        d = sg == CGAL::POSITIVE ? std::numeric_limits<double>::denorm_min()
                                 : -std::numeric_limits<double>::denorm_min();
      }
      return d;
    }
  }
}

std::string to_decimal_string(const Root& x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", to_double(x));
  return buf;
}

FT rational_in_bound(const Root& x) {
  POISE_ASSERT(CGAL::is_positive(x));
  if (std::optional<FT> r = rational_value(x)) {
    return *r;
  }
  return rational_between(Root(0), x);
}

FT rational_between(const Root& lo, const Root& hi) {
  POISE_ASSERT(lo < hi);
  // bisection on rational brackets of [lo, hi]: each step halves the bracket, so it ends inside (lo, hi)
  FT a(std::nextafter(to_interval(lo).first, -HUGE_VAL)), b(std::nextafter(to_interval(hi).second, HUGE_VAL));
  while (!(Root(a) <= lo)) {
    a = a - (CGAL::abs(a) + FT(1));
  }
  while (!(hi <= Root(b))) {
    b = b + (CGAL::abs(b) + FT(1));
  }
  for (;;) {
    const FT mid = (a + b) / FT(2);
    const Root m(mid);
    if (lo < m && m < hi) {
      return mid;
    }
    (m <= lo ? a : b) = mid;
  }
}

}  // namespace poise::geom
