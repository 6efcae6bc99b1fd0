// Numbers of multi-quadratic fields Q(√b_1, …, √b_n): canonical generators, joins of fields, exact texts,
// decimals without cancellation, rationals inside bounds, and arithmetic and signs of random values against
// an independent high-precision oracle (Boost.Multiprecision MPFR floats at 2000 bits evaluating the same
// expressions from the radicands' own square roots, never the library's field). Expected values by hand
// (squares and square roots in the comments) or from exact integer arithmetic where named.
// POISE_ALGEBRAIC_VALUES=N sets the number of random values (default 12,000).
#include "poise/geom/algebraic.hpp"

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <boost/multiprecision/mpfr.hpp>
#include <catch2/catch.hpp>
#include <gmpxx.h>

#include "poise/core/check.hpp"

using poise::geom::FT;
using poise::geom::Root;
namespace g = poise::geom;

namespace {
FT q(const std::string& s) { return FT(mpq_class(s)); }
}  // namespace

TEST_CASE("algebraic: square roots of rationals and their fields", "[geom]") {
  CHECK(g::to_exact_string(g::sqrt_root(FT(20))) == "2*sqrt(5)");       // √20 = 2√5
  CHECK(g::to_exact_string(g::sqrt_root(q("5/4"))) == "1/2*sqrt(5)");   // √(5/4) = √5/2
  CHECK(g::to_exact_string(g::sqrt_root(q("2/9"))) == "1/3*sqrt(2)");   // √(2/9) = √18/9 = √2/3
  CHECK(g::to_exact_string(g::sqrt_root(q("8/3"))) == "2/3*sqrt(6)");   // √(8/3) = √24/3 = 2√6/3
  CHECK(g::rational_value(g::sqrt_root(q("4/9"))) == q("2/3"));         // √(4/9) = 2/3
  CHECK(g::rational_value(g::sqrt_root(q("25/16"))) == q("5/4"));
  CHECK(g::sqrt_root(FT(20)) * g::sqrt_root(FT(5)) == Root(10));        // 2√5·√5 = 10
  CHECK_THROWS_AS(g::sqrt_root(FT(-2)), poise::InvalidArgument);
  // 10 and 15 refine to the coprime generators 2, 3, 5 (gcd 5): Q(√2, √3, √5)
  const g::FieldPtr f = g::field_of({FT(10), FT(15)});
  CHECK(g::to_string(f) == "Q(sqrt(2), sqrt(3), sqrt(5))");
  CHECK(g::to_string(g::field_of({FT(4), q("9/16")})) == "Q");
}

TEST_CASE("algebraic: joins of fields (√12 with √18, huge coprime and non-coprime radicands)", "[geom]") {
  const Root a = g::sqrt_root(FT(12)), b = g::sqrt_root(FT(18));  // 2√3 and 3√2, fields Q(√3), Q(√2)
  CHECK(g::to_exact_string(a + b) == "3*sqrt(2) + 2*sqrt(3)");
  CHECK(g::to_exact_string(a * b) == "6*sqrt(6)");  // √216 = 6√6
  CHECK(a * b == g::sqrt_root(FT(216)));
  CHECK(g::generator_count((a + b).field()) == 2);
  CHECK(g::rational_value((a + b) * (a - b)) == FT(-6));  // 12 − 18
  // no factoring: 6 and 35 are coprime generators; a value re-expressed on a larger field prints the same
  const g::FieldPtr big = g::field_of({FT(6), FT(35)});
  CHECK(g::to_string(big) == "Q(sqrt(6), sqrt(35))");
  const Root c = g::sqrt_root(FT(24)) + FT(1);  // 1 + 2√6
  const Root c_big = g::in_field(c, big);
  CHECK(c_big.field() == big);
  CHECK(g::to_exact_string(c_big) == "1 + 2*sqrt(6)");
  CHECK(c_big == c);
  CHECK(g::sqrt_root(FT(210), big) == g::sqrt_root(FT(6)) * g::sqrt_root(FT(35)));  // √210 = √6·√35
  CHECK(g::sqrt_root(FT(210), big).field() == big);
  // √12 = 2√3 on Q(√6, √35): the field is refined to Q(√2, √3, √35)
  CHECK(g::to_string(g::in_field(a, big).field()) == "Q(sqrt(2), sqrt(3), sqrt(35))");
  CHECK(g::in_field(a, big) == a);
  // 40-digit radicands P·Q and Q·R (P, Q, R pairwise coprime, not squares; no factoring needed):
  // √(PQ)·√(QR) = Q·√(PR)
  const mpz_class P("1000000000000000000117"), Q("99999999999999999989"), R("1234567890123456789013");
  REQUIRE(gcd(P, Q) == 1);
  REQUIRE(gcd(Q, R) == 1);
  REQUIRE(gcd(P, R) == 1);
  const Root pq = g::sqrt_root(FT(mpq_class(P * Q))), qr = g::sqrt_root(FT(mpq_class(Q * R)));
  const Root prod = pq * qr;
  CHECK(prod == g::sqrt_root(FT(mpq_class(P * R))) * FT(mpq_class(Q)));
  CHECK(g::generator_count(prod.field()) == 3);
  CHECK(g::to_exact_string(prod) == mpz_class(Q).get_str() + "*sqrt(" + mpz_class(P * R).get_str() + ")");
  // huge coprime radicands: independent, so √P + √R − √P − √R vanishes and √P·√R does not collapse
  const Root sp = g::sqrt_root(FT(mpq_class(P))), sr = g::sqrt_root(FT(mpq_class(R)));
  CHECK(CGAL::is_zero(sp + sr - sp - sr));
  CHECK_FALSE(g::rational_value(sp * sr).has_value());
  CHECK(CGAL::is_negative(sp - sr));  // P ≈ 1.0e21 < R ≈ 1.23e21
}

TEST_CASE("algebraic: exact texts", "[geom]") {
  CHECK(g::to_exact_string(Root(FT(0), q("3/5"), FT(5))) == "3/5*sqrt(5)");
  CHECK(g::to_exact_string(Root(q("1/2"), FT(-1), FT(5))) == "1/2 - sqrt(5)");
  CHECK(g::to_exact_string(Root(q("-7/3"))) == "-7/3");
  // 1/2 − 3/5√5 + √30, terms ascending by radicand
  const Root x = Root(q("1/2")) + g::sqrt_root(FT(30)) - q("3/5") * g::sqrt_root(FT(5));
  CHECK(g::to_exact_string(x) == "1/2 - 3/5*sqrt(5) + sqrt(30)");
  CHECK(g::to_exact_string(-g::sqrt_root(FT(2))) == "-sqrt(2)");
}

TEST_CASE("algebraic: exact zeros by cancellation", "[geom]") {
  const Root s2 = g::sqrt_root(FT(2)), s3 = g::sqrt_root(FT(3)), s6 = g::sqrt_root(FT(6));
  const Root z = (s2 + s3) * (s2 + s3) - FT(5) - FT(2) * s6;  // (√2+√3)² = 5 + 2√6
  CHECK(CGAL::is_zero(z));
  CHECK(CGAL::sign(z) == CGAL::ZERO);
  CHECK(g::rational_value(z) == FT(0));
  CHECK(g::to_exact_string(z) == "0");
  // √2·√3 − √6 = 0 across fields Q(√2), Q(√3), Q(√6)
  CHECK(s2 * s3 == s6);
  CHECK(CGAL::compare(s2 * s3, s6) == CGAL::EQUAL);
}

TEST_CASE("algebraic: CGAL's number-type interface and one canonical text per number", "[geom]") {
  const Root s2 = g::sqrt_root(FT(2)), s3 = g::sqrt_root(FT(3)), s5 = g::sqrt_root(FT(5));
  // √3 − √2 − 1/3 < 0: (√3 − √2)² = 5 − 2√6 ≈ 0.1010 < 1/9 (by hand)
  const Root x = s3 - s2 - q("1/3");
  CHECK(CGAL::sign(x) == CGAL::NEGATIVE);
  CHECK(CGAL::is_negative(x));
  CHECK_FALSE(CGAL::is_positive(x));
  CHECK_FALSE(CGAL::is_zero(x));
  CHECK(CGAL::abs(x) == -x);
  CHECK(CGAL::abs(-x) == -x);
  CHECK(CGAL::compare(s3 - s2, Root(q("1/3"))) == CGAL::SMALLER);
  CHECK(CGAL::compare(Root(q("1/3")), s3 - s2) == CGAL::LARGER);
  CHECK(CGAL::is_zero(x - x));
  CHECK(CGAL::sign(x - x) == CGAL::ZERO);
  const std::pair<double, double> i = CGAL::to_interval(x);
  CHECK(i.first <= CGAL::to_double(x));
  CHECK(CGAL::to_double(x) <= i.second);
  CHECK(i.second < 0);
  // 1/(√2 + √3 + √5) = (√2 + √3 − √5)/((√2 + √3)² − 5) = (√2 + √3 − √5)/(2√6) = (3√2 + 2√3 − √30)/12
  const Root inv = Root(1) / (s2 + s3 + s5);
  CHECK(g::to_exact_string(inv) == "1/4*sqrt(2) + 1/6*sqrt(3) - 1/12*sqrt(30)");
  CHECK(inv * (s2 + s3 + s5) == Root(1));
  // the same number built on three fields prints one text: 5 + 2√6 from (√2 + √3)², on Q(√6), on Q(√2, √3, √5)
  const Root a = (s2 + s3) * (s2 + s3), b = Root(5) + FT(2) * g::sqrt_root(FT(6));
  const Root c = g::in_field(b, g::field_of({FT(2), FT(3), FT(5)}));
  CHECK(g::generator_count(c.field()) == 3);
  for (const Root* v : {&a, &b, &c}) {
    CHECK(g::to_exact_string(*v) == "5 + 2*sqrt(6)");
  }
  CHECK(a == b);
  CHECK(CGAL::compare(a, c) == CGAL::EQUAL);
  // a value whose field is contained in another meets it on that field (no new descriptor)
  const g::FieldPtr f = g::field_of({FT(5), FT(10)});  // generators 2, 5
  CHECK(g::to_string(f) == "Q(sqrt(2), sqrt(5))");
  CHECK(g::in_field(g::sqrt_root(FT(10)), f).field() == f);
  CHECK(g::join(f, g::sqrt_root(FT(40)).field()) == f);  // √40 = 2√10
}

TEST_CASE("algebraic: decimals without cancellation", "[geom]") {
  // 99/70 − √2 ≈ 7.2e-5: the Pell approximation, where a0 + a1·√m in doubles loses ~5 digits
  const Root x(q("99/70"), FT(-1), FT(2));
  const long double want = 99.0L / 70.0L - std::sqrt(2.0L);
  CHECK(g::to_double(x) == Approx(static_cast<double>(want)).epsilon(1e-14));
  CHECK(CGAL::is_positive(x));
  CHECK(g::to_decimal_string(Root(FT(0), q("2/5"), FT(5))) == "0.894427191");  // 2/√5
  const std::pair<double, double> i = g::to_interval(x);
  CHECK(i.first <= static_cast<double>(want));
  CHECK(static_cast<double>(want) <= i.second);
}

TEST_CASE("algebraic: rationals inside irrational bounds", "[geom]") {
  const Root s2 = g::sqrt_root(FT(2));
  const FT t = g::rational_in_bound(s2 - Root(1));  // 0 < t ≤ √2 − 1
  CHECK(CGAL::is_positive(t));
  CHECK(Root(t) <= s2 - Root(1));
  // between √2 and 99/70 (a gap of 7.2e-5)
  const FT u = g::rational_between(s2, Root(q("99/70")));
  CHECK(s2 < Root(u));
  CHECK(Root(u) < Root(q("99/70")));
  // between √2·√3 and √6 + 10^-30 (two generators)
  const Root lo = g::sqrt_root(FT(2)) * g::sqrt_root(FT(3));
  const FT v = g::rational_between(lo, lo + q("1/1000000000000000000000000000000"));
  CHECK(lo < Root(v));
}

TEST_CASE("algebraic: near-zeros decided past the filter (continued fractions of sqrt(2)*sqrt(3))", "[geom]") {
  // p_k/q_k − √2·√3 for the convergents of √6 = [2; 2, 4, 2, 4, ...]: |·| ≈ 1/q_k², far below the double
  // filter's resolution from k ≈ 12 on; expected sign: that of p_k² − 6 q_k² (exact integers, an independent
  // route). The last ones (q up to 2^8500) is beyond the last MPFR precision: the exact conjugation decides it.
  const Root s6 = g::sqrt_root(FT(2)) * g::sqrt_root(FT(3));
  mpz_class p0 = 1, q0 = 0, p1 = 2, q1 = 1;  // convergents p_{-1}/q_{-1}, p_0/q_0
  int checked = 0;
  for (int k = 1; k <= 5200; ++k) {
    const int a = k % 2 == 1 ? 2 : 4;
    const mpz_class p2 = a * p1 + p0, q2 = a * q1 + q0;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    if (k % 10 != 0 && k != 5200) continue;
    const Root x = Root(FT(mpq_class(p1, q1))) - s6;
    const mpz_class pell = p1 * p1 - 6 * q1 * q1;
    const CGAL::Sign want = pell > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
    CHECK(CGAL::sign(x) == want);
    ++checked;
  }
  CHECK(checked > 500);
  CHECK(mpz_sizeinbase(q1.get_mpz_t(), 2) > 8300);
}

// The field arithmetic stores every coefficient it computes as an exact leaf whose double interval is the
// truncated double widened by one ulp (a point for an integer of at most 53 bits; the directed MPFR route
// near overflow and underflow). Checked here against the exact rationals (mpq comparisons with the interval
// ends, independent of how they were computed), on the rational part and on a term of sums and products.
TEST_CASE("algebraic: coefficient enclosures of sums and products contain the exact rationals", "[geom]") {
  std::mt19937_64 gen(20261220);
  auto uni = [&](long lo, long hi) { return std::uniform_int_distribution<long>(lo, hi)(gen); };
  const Root s2 = g::sqrt_root(FT(2));
  std::vector<mpq_class> q = {mpq_class(0), mpq_class(1), mpq_class(-1), mpq_class(1, 3), mpq_class(-22, 7),
                              mpq_class(mpz_class(1) << 53), mpq_class((mpz_class(1) << 53) + 1),
                              mpq_class(mpz_class(1) << 1100), mpq_class(mpz_class(1), mpz_class(1) << 1100),
                              mpq_class(-(mpz_class(3) << 1020), mpz_class(7))};
  for (int i = 0; i < 200; ++i) {
    mpq_class r(mpz_class(uni(-1000000007L, 1000000007L)), mpz_class(uni(1, 999999937L)));
    r.canonicalize();
    q.push_back(r);
  }
  auto contains = [](const FT& c, const mpq_class& v) {
    const std::pair<double, double> i = CGAL::to_interval(c);
    return (std::isinf(i.first) ? i.first < 0 : mpq_class(i.first) <= v) &&
           (std::isinf(i.second) ? i.second > 0 : v <= mpq_class(i.second));
  };
  auto tight = [](const FT& c) {  // within two ulps away from the extremes
    const std::pair<double, double> i = CGAL::to_interval(c);
    return std::abs(i.first) > 1e300 || std::abs(i.first) < 1e-280 ||
           i.second <= std::nextafter(std::nextafter(i.first, HUGE_VAL), HUGE_VAL);
  };
  int checked = 0;
  for (std::size_t a = 0; a < q.size(); ++a) {
    const std::size_t b = static_cast<std::size_t>(uni(0, static_cast<long>(q.size()) - 1));
    const Root x = Root(FT(q[a])) + s2, y = Root(FT(q[b])) * s2;
    const Root sum = x + y - s2;    // q_a + q_b·√2: the rational part a difference of √2 terms' sum
    const Root prod = x * Root(FT(q[b]));  // q_a q_b + q_b √2
    const mpq_class ps = q[a], pp = q[a] * q[b];
    CHECK(contains(sum.rational_part(), ps));
    CHECK(contains(prod.rational_part(), pp));
    CHECK(tight(prod.rational_part()));
    if (q[b] != 0) {
      REQUIRE(sum.terms().size() == 1);
      CHECK(contains(sum.terms()[0].c, q[b]));
      CHECK(contains(prod.terms()[0].c, q[b]));
    } else {
      CHECK(sum.is_rational());  // the √2 terms cancelled exactly
    }
    checked += 1;
  }
  CHECK(checked == static_cast<int>(q.size()));
  // integers of at most 53 bits: point intervals (the exact-one shortcut of products relies on it)
  const Root one = (Root(FT(3)) + s2) * (Root(FT(3)) - s2) - Root(FT(6));  // 9 − 2 − 6
  CHECK(CGAL::to_interval(one.rational_part()) == std::make_pair(1.0, 1.0));
  CHECK(one.is_rational());
}

TEST_CASE("algebraic: the size of a value is limited", "[geom]") {
  // Π (1 + √p) over 11 primes has 2^11 = 2048 terms, more than limits::max_algebraic_terms = 1024
  const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31};
  Root x(1);
  auto grow = [&]() {
    for (int p : primes) x = x * (Root(1) + g::sqrt_root(FT(p)));
  };
  CHECK_THROWS_AS(grow(), poise::InvalidArgument);
  CHECK_THROWS_AS(Root(1) / Root(0), poise::InvalidArgument);
}

namespace {

// the oracle: MPFR floats at 2000 bits
using Real = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<2000>>;

struct Radicand {
  std::string num, den;  // decimal integers
};

struct Val {
  Root x;
  Real v;
};

int values_from_env(int fallback) {
  const char* s = std::getenv("POISE_ALGEBRAIC_VALUES");
  return s ? std::max(1, std::atoi(s)) : fallback;
}

}  // namespace

TEST_CASE("algebraic: random field arithmetic and signs against a 2000-bit MPFR oracle", "[geom][random]") {
  std::mt19937_64 gen(20261216);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); };
  // radicands: small integers and rationals (squares among them), and 40-digit products of three
  // pairwise coprime 21-digit numbers (shared factors between radicands, no factoring in the library)
  const std::vector<std::string> bigs = {"1000000000000000000117", "99999999999999999989", "1234567890123456789013"};
  std::vector<Radicand> pool;
  for (const char* s : {"2", "3", "5", "6", "7", "10", "12", "15", "18", "20", "21", "30", "8", "50", "45", "4"}) {
    pool.push_back({s, "1"});
  }
  for (auto [n, d] : std::vector<std::pair<const char*, const char*>>{{"2", "9"}, {"4", "9"}, {"5", "4"}, {"8", "3"}, {"3", "7"}}) {
    pool.push_back({n, d});
  }
  for (std::size_t i = 0; i < bigs.size(); ++i) {
    for (std::size_t j = i; j < bigs.size(); ++j) {
      pool.push_back({mpz_class(mpz_class(bigs[i]) * mpz_class(bigs[j])).get_str(), "1"});
    }
  }
  const int target = values_from_env(12000);
  int values = 0, zeros = 0, nonzeros = 0, disagreements = 0;
  auto check = [&](const Val& a, bool expect_zero) {
    ++values;
    const CGAL::Sign s = CGAL::sign(a.x);
    const Real mag = abs(a.v);
    const Real tiny = Real("1e-500");
    CGAL::Sign want = mag < tiny ? CGAL::ZERO : (a.v > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE);
    if (expect_zero && want != CGAL::ZERO) {
      FAIL("an expected exact zero is " << a.v.str(30) << " in the oracle");
    }
    if (s != want) {
      ++disagreements;
      FAIL_CHECK("sign " << int(s) << " vs oracle " << a.v.str(30) << " for " << g::to_exact_string(a.x));
      return;
    }
    if (s == CGAL::ZERO) {
      ++zeros;
      return;
    }
    ++nonzeros;
    const double d = g::to_double(a.x);
    const Real err = abs(Real(d) - a.v);
    if (err > mag * Real(8 * std::numeric_limits<double>::epsilon())) {
      ++disagreements;
      FAIL_CHECK("to_double " << d << " vs oracle " << a.v.str(20));
    }
  };
  while (values < target) {
    // 1–4 radicands of one case
    const int k = uni(1, 4);
    std::vector<Val> base;
    for (int i = 0; i < k; ++i) {
      const Radicand& r = pool[static_cast<std::size_t>(uni(0, static_cast<int>(pool.size()) - 1))];
      const FT qr = FT(mpq_class(mpz_class(r.num), mpz_class(r.den)));
      base.push_back({g::sqrt_root(qr), sqrt(Real(r.num) / Real(r.den))});
    }
    auto rat = [&]() {
      const int p = uni(-9, 9), d = uni(1, 7);
      return Val{Root(FT(p) / FT(d)), Real(p) / Real(d)};
    };
    auto mul = [](const Val& a, const Val& b) { return Val{a.x * b.x, a.v * b.v}; };
    auto add = [](const Val& a, const Val& b) { return Val{a.x + b.x, a.v + b.v}; };
    auto sub = [](const Val& a, const Val& b) { return Val{a.x - b.x, a.v - b.v}; };
    auto div = [](const Val& a, const Val& b) { return Val{a.x / b.x, a.v / b.v}; };
    // random values c0 + Σ c_i √r_i + c_ij √r_i √r_j
    auto value = [&]() {
      Val v = rat();
      for (const Val& b : base) {
        if (uni(0, 3) > 0) v = add(v, mul(rat(), b));
      }
      if (k >= 2 && uni(0, 1)) v = add(v, mul(rat(), mul(base[0], base[1])));
      return v;
    };
    Val x = value(), y = value();
    check(x, false);
    check(y, false);
    check(add(x, y), false);
    check(sub(x, y), false);
    const Val xy = mul(x, y);
    check(xy, false);
    if (!CGAL::is_zero(y.x)) {
      const Val r = div(x, y);
      check(r, false);
      check(sub(mul(r, y), x), true);                       // (x/y)·y − x = 0
      const Val one{Root(1), Real(1)};
      check(sub(mul(y, div(one, y)), one), true);  // y·(1/y) − 1 = 0
    }
    // (√a + √b)² − a − b − 2√(ab), √(ab) from the product's own square root
    if (k >= 2) {
      const Val s = add(base[0], base[1]);
      const Val ab = mul(base[0], base[1]);
      const Val a2 = mul(base[0], base[0]), b2 = mul(base[1], base[1]);
      check(sub(sub(sub(mul(s, s), a2), b2), mul(Val{Root(2), Real(2)}, ab)), true);
    }
    // x·y + x·(−y) = 0, and the near-zero x − (the double nearest x, as a rational): past the filter
    check(add(xy, mul(x, Val{-y.x, -y.v})), true);
    const double dx = g::to_double(x.x);
    check(sub(x, Val{Root(FT(dx)), Real(dx)}), false);
  }
  INFO(values << " values, " << zeros << " exact zeros, " << nonzeros << " nonzero");
  CHECK(disagreements == 0);
  CHECK(zeros > values / 10);
}
