#include "poise/geom/curves/polynomial.hpp"

#include "poise/core/check.hpp"
#include "poise/core/limits.hpp"

namespace poise::geom::curves {

PolynomialGraph make_polynomial_graph(std::vector<FT> coeffs, FT from, FT to) {
  POISE_CHECK_ARG(!coeffs.empty() && coeffs.size() <= limits::max_polynomial_degree + 1,
                  "a polynomial needs 1 to " + std::to_string(limits::max_polynomial_degree + 1) + " coefficients");
  POISE_CHECK_ARG(from < to, "a polynomial graph needs from < to");
  return {std::move(coeffs), std::move(from), std::move(to)};
}

FT polynomial_derivative(const std::vector<FT>& c, const FT& x, int k) {
  // Horner on the k-th derivative's coefficients c_i · i!/(i−k)!
  FT acc(0);
  for (std::size_t i = c.size(); i-- > static_cast<std::size_t>(k);) {
    FT f(1);
    for (int j = 0; j < k; ++j) {
      f *= FT(static_cast<long>(i) - j);
    }
    acc = acc * x + c[i] * f;
  }
  return acc;
}

Jet jet(const PolynomialGraph& g, const FT& x) {
  return {Point2(x, polynomial_derivative(g.coeffs, x, 0)), Vector2(1, polynomial_derivative(g.coeffs, x, 1)),
          Vector2(0, polynomial_derivative(g.coeffs, x, 2))};
}

std::vector<Sample> sample(const PolynomialGraph& g, int n) {
  std::vector<Sample> out;
  const double a = to_double(g.from), b = to_double(g.to);
  std::vector<double> c;
  for (const FT& k : g.coeffs) {
    c.push_back(to_double(k));
  }
  for (int i = 0; i <= n; ++i) {
    double x = a + (b - a) * i / n, y = 0;
    for (std::size_t k = c.size(); k-- > 0;) {
      y = y * x + c[k];
    }
    out.push_back({x, y});
  }
  return out;
}

}  // namespace poise::geom::curves
