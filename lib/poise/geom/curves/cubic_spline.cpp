#include "poise/geom/curves/cubic_spline.hpp"

#include <algorithm>

#include "poise/core/check.hpp"
#include "poise/core/limits.hpp"

namespace poise::geom::curves {

namespace {

// keeps the lazy number's DAG short along the elimination (exact value computed, children dropped)
FT settle(const FT& v) {
  (void)CGAL::exact(v);
  return v;
}

}  // namespace

CubicSpline make_cubic_spline(std::vector<FT> x, std::vector<FT> y, const std::optional<FT>& slope_from,
                              const std::optional<FT>& slope_to) {
  POISE_CHECK_ARG(x.size() == y.size(), "a spline needs as many y as x values");
  POISE_CHECK_ARG(x.size() >= 2 && x.size() <= limits::max_spline_points,
                  "a spline needs 2 to " + std::to_string(limits::max_spline_points) + " points");
  for (std::size_t i = 1; i < x.size(); ++i) {
    POISE_CHECK_ARG(x[i - 1] < x[i], "spline points need strictly increasing x (point " + std::to_string(i) + ")");
  }
  const std::size_t n = x.size() - 1;
  std::vector<FT> h(n), d(n);
  for (std::size_t i = 0; i < n; ++i) {
    h[i] = x[i + 1] - x[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  // rows a_i M_{i−1} + b_i M_i + c_i M_{i+1} = r_i, i = 0..n (end rows: natural or clamped)
  std::vector<FT> a(n + 1, FT(0)), b(n + 1, FT(1)), c(n + 1, FT(0)), r(n + 1, FT(0));
  if (slope_from) {
    b[0] = FT(2) * h[0];
    c[0] = h[0];
    r[0] = FT(6) * (d[0] - *slope_from);
  }
  if (slope_to) {
    a[n] = h[n - 1];
    b[n] = FT(2) * h[n - 1];
    r[n] = FT(6) * (*slope_to - d[n - 1]);
  }
  for (std::size_t i = 1; i < n; ++i) {
    a[i] = h[i - 1];
    b[i] = FT(2) * (h[i - 1] + h[i]);
    c[i] = h[i];
    r[i] = FT(6) * (d[i] - d[i - 1]);
  }
  // Thomas algorithm (diagonally dominant: no pivoting needed)
  for (std::size_t i = 1; i <= n; ++i) {
    FT f = a[i] / b[i - 1];
    b[i] = settle(b[i] - f * c[i - 1]);
    r[i] = settle(r[i] - f * r[i - 1]);
  }
  std::vector<FT> m(n + 1);
  m[n] = settle(r[n] / b[n]);
  for (std::size_t i = n; i-- > 0;) {
    m[i] = settle((r[i] - c[i] * m[i + 1]) / b[i]);
  }
  return {std::move(x), std::move(y), std::move(m)};
}

Jet jet(const CubicSpline& s, const FT& x) {
  POISE_CHECK_ARG(!(x < s.x.front()) && !(s.x.back() < x), "spline abscissa outside [x_0, x_n]");
  // interval i with x_i ≤ x ≤ x_{i+1}
  std::size_t i = static_cast<std::size_t>(std::upper_bound(s.x.begin(), s.x.end(), x) - s.x.begin());
  i = i == 0 ? 0 : std::min(i - 1, s.x.size() - 2);
  const FT h = s.x[i + 1] - s.x[i], u = s.x[i + 1] - x, v = x - s.x[i];
  const FT &m0 = s.m[i], &m1 = s.m[i + 1];
  const FT A = s.y[i] / h - m0 * h / FT(6), B = s.y[i + 1] / h - m1 * h / FT(6);
  const FT y = (m0 * u * u * u + m1 * v * v * v) / (FT(6) * h) + A * u + B * v;
  const FT y1 = (m1 * v * v - m0 * u * u) / (FT(2) * h) - A + B;
  const FT y2 = (m0 * u + m1 * v) / h;
  return {Point2(x, y), Vector2(1, y1), Vector2(0, y2)};
}

std::vector<Sample> sample(const CubicSpline& s, int n) {
  std::vector<Sample> out;
  const double a = to_double(s.x.front()), b = to_double(s.x.back());
  std::size_t i = 0;
  for (int k = 0; k <= n; ++k) {
    double x = a + (b - a) * k / n;
    while (i + 2 < s.x.size() && to_double(s.x[i + 1]) < x) {
      ++i;
    }
    double x0 = to_double(s.x[i]), x1 = to_double(s.x[i + 1]), h = x1 - x0, u = x1 - x, v = x - x0;
    double m0 = to_double(s.m[i]), m1 = to_double(s.m[i + 1]);
    double A = to_double(s.y[i]) / h - m0 * h / 6, B = to_double(s.y[i + 1]) / h - m1 * h / 6;
    out.push_back({x, (m0 * u * u * u + m1 * v * v * v) / (6 * h) + A * u + B * v});
  }
  return out;
}

}  // namespace poise::geom::curves
