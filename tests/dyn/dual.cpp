// Dual numbers and vectors (Appendix A): algebra against hand-derived identities and finite differences.
#include <cmath>

#include <catch2/catch.hpp>

#include "poise/dyn/dual.hpp"

using namespace poise::dyn;

TEST_CASE("Dual: eps^2 = 0, products and quotients", "[dyn]") {
  const Dual eps(0.0, 1.0);
  const Dual e2 = eps * eps;
  CHECK(e2.re == 0.0);
  CHECK(e2.du == 0.0);
  const Dual a(2.0, 3.0), b(-1.5, 0.25);
  const Dual p = a * b;
  CHECK(p.re == -3.0);
  CHECK(p.du == 2.0 * 0.25 + 3.0 * -1.5);
  const Dual back = p / b;  // (a b) / b = a
  CHECK(std::abs(back.re - a.re) < 1e-15);
  CHECK(std::abs(back.du - a.du) < 1e-15);
}

TEST_CASE("Dual: f(a + eps b) = f(a) + eps b f'(a) for sin, cos, sqrt (central differences)", "[dyn]") {
  const double a = 0.7, b = 0.3, h = 1e-6;
  const Dual x(a, b);
  CHECK(std::abs(sin(x).du - b * (std::sin(a + h) - std::sin(a - h)) / (2 * h)) < 1e-9);
  CHECK(std::abs(cos(x).du - b * (std::cos(a + h) - std::cos(a - h)) / (2 * h)) < 1e-9);
  CHECK(std::abs(sqrt(x).du - b * (std::sqrt(a + h) - std::sqrt(a - h)) / (2 * h)) < 1e-9);
}

TEST_CASE("DualVector: dot and cross, line-wrench projection gives force along and moment about the axis", "[dyn]") {
  const Eigen::Vector3d e = Eigen::Vector3d(1, 2, 2).normalized(), r(0.3, -0.4, 1.0);
  const Eigen::Vector3d f(3, -1, 2), n0(0.5, 0.2, -0.7);  // force and moment about the origin
  const Dual p = dot(line(e, r), DualVector(f, n0));
  CHECK(std::abs(p.re - e.dot(f)) < 1e-15);
  // moment about the axis through r computed directly: e . (n0 - r x f)
  CHECK(std::abs(p.du - e.dot(n0 - r.cross(f))) < 1e-14);
  // cross product bilinearity: (a + eps a0) x (b + eps b0)
  const DualVector A(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)), B(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1));
  const DualVector C = cross(A, B);
  CHECK(C.re == Eigen::Vector3d(0, 0, 1));
  CHECK(C.du == Eigen::Vector3d(0, -1, 0));  // x cross z + y cross y = -y
}

TEST_CASE("screw_z: the dual rotation moves lines as the rigid screw motion", "[dyn]") {
  const double theta = 0.8, d = 0.25;
  const DualMatrix S = screw_z(Dual(theta, d));
  const Eigen::Vector3d e = Eigen::Vector3d(0.2, 0.5, -1).normalized(), r(0.1, 0.7, -0.3);
  const DualVector L = S * line(e, r);
  // the same line moved by the rigid motion (R_z(theta), translation d z)
  const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const DualVector ref = line(R * e, R * r + Eigen::Vector3d(0, 0, d));
  CHECK((L.re - ref.re).norm() < 1e-15);
  CHECK((L.du - ref.du).norm() < 1e-14);
}
