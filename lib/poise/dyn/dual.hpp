#pragma once
// Dual numbers, dual vectors and dual 3x3 matrices (thesis Appendix A; theory/dynamics.md §2.5).
//
// A dual number is a + eps a0 with eps^2 = 0, stored as the pair (re, du). A dual vector stores two
// 3-vectors: a twist is omega + eps v_O (real part angular velocity [rad/s], dual part the velocity of the
// reference point O [m/s]); a wrench is f + eps n_O (real part force [N], dual part moment about O [N m]);
// a unit line (Pluecker) is e + eps (r x e). The key identity used for joint-axis reaction forces (JARF):
// for a joint line e_hat and the wrench w_hat transmitted through the joint, both referred to one point,
//   dot(e_hat, w_hat) = (e . f) + eps (e . n_O + (r x e) . f) = JARF + eps tau.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace poise::dyn {

/// Dual number re + eps du (eps^2 = 0).
struct Dual {
  double re = 0.0;  ///< real part
  double du = 0.0;  ///< dual part (coefficient of eps)

  constexpr Dual() = default;
  constexpr Dual(double r, double d = 0.0) : re(r), du(d) {}

  friend constexpr Dual operator+(Dual a, Dual b) { return {a.re + b.re, a.du + b.du}; }
  friend constexpr Dual operator-(Dual a, Dual b) { return {a.re - b.re, a.du - b.du}; }
  friend constexpr Dual operator-(Dual a) { return {-a.re, -a.du}; }
  friend constexpr Dual operator*(Dual a, Dual b) { return {a.re * b.re, a.re * b.du + a.du * b.re}; }
  /// Division; the real part of b must be non-zero (pure dual numbers have no inverse).
  friend constexpr Dual operator/(Dual a, Dual b) {
    return {a.re / b.re, (a.du * b.re - a.re * b.du) / (b.re * b.re)};
  }
};

/// f(a + eps a0) = f(a) + eps a0 f'(a).
inline Dual sin(Dual a) { return {std::sin(a.re), a.du * std::cos(a.re)}; }
inline Dual cos(Dual a) { return {std::cos(a.re), -a.du * std::sin(a.re)}; }
/// Square root; the real part must be positive.
inline Dual sqrt(Dual a) {
  const double s = std::sqrt(a.re);
  return {s, a.du / (2.0 * s)};
}

/// Dual 3-vector re + eps du.
struct DualVector {
  Eigen::Vector3d re = Eigen::Vector3d::Zero();  ///< real part
  Eigen::Vector3d du = Eigen::Vector3d::Zero();  ///< dual part

  DualVector() = default;
  DualVector(const Eigen::Vector3d& r, const Eigen::Vector3d& d) : re(r), du(d) {}

  friend DualVector operator+(const DualVector& a, const DualVector& b) { return {a.re + b.re, a.du + b.du}; }
  friend DualVector operator-(const DualVector& a, const DualVector& b) { return {a.re - b.re, a.du - b.du}; }
  /// Dual scalar times dual vector.
  friend DualVector operator*(Dual s, const DualVector& v) { return {s.re * v.re, s.re * v.du + s.du * v.re}; }

  /// 6-vector image [re; du] (the "computer implementation" of Appendix A).
  Eigen::Matrix<double, 6, 1> stacked() const {
    Eigen::Matrix<double, 6, 1> x;
    x << re, du;
    return x;
  }
};

/// Dual dot product: a.b + eps (a.b0 + a0.b).
inline Dual dot(const DualVector& a, const DualVector& b) {
  return {a.re.dot(b.re), a.re.dot(b.du) + a.du.dot(b.re)};
}
/// Dual cross product: a x b + eps (a x b0 + a0 x b).
inline DualVector cross(const DualVector& a, const DualVector& b) {
  return {a.re.cross(b.re), a.re.cross(b.du) + a.du.cross(b.re)};
}

/// Dual 3x3 matrix A + eps A0; acts on [re; du] 6-vectors as [[A, O], [A0, A]].
struct DualMatrix {
  Eigen::Matrix3d re = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d du = Eigen::Matrix3d::Zero();

  DualMatrix() = default;
  DualMatrix(const Eigen::Matrix3d& r, const Eigen::Matrix3d& d) : re(r), du(d) {}

  friend DualVector operator*(const DualMatrix& A, const DualVector& x) {
    return {A.re * x.re, A.re * x.du + A.du * x.re};
  }
  friend DualMatrix operator*(const DualMatrix& A, const DualMatrix& B) {
    return {A.re * B.re, A.re * B.du + A.du * B.re};
  }
  /// Real 6x6 image [[A, O], [A0, A]].
  Eigen::Matrix<double, 6, 6> real_image() const {
    Eigen::Matrix<double, 6, 6> M;
    M << re, Eigen::Matrix3d::Zero(), du, re;
    return M;
  }
};

/// Skew-symmetric cross-product matrix: skew(a) b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

/// Unit line (Pluecker coordinates) through point r_W with unit direction e_W: e + eps (r x e).
inline DualVector line(const Eigen::Vector3d& e_W, const Eigen::Vector3d& r_W) { return {e_W, r_W.cross(e_W)}; }

/// Dual twist propagation matrix 1 - eps skew(r_ij) (the DeNOC A_ij, r_ij from O_j to O_i): it maps the
/// twist omega + eps v_Oj of a body to omega + eps v_Oi of the same body.
inline DualMatrix twist_propagation(const Eigen::Vector3d& r_ij) { return {Eigen::Matrix3d::Identity(), -skew(r_ij)}; }

/// Dual rotation by the dual angle theta + eps d about the line through the origin along unit z (a screw
/// motion: rotation theta about z and translation d along z), used for one DH step.
inline DualMatrix screw_z(Dual angle) {
  const Dual c = cos(angle), s = sin(angle);
  DualMatrix R;
  R.re << c.re, -s.re, 0, s.re, c.re, 0, 0, 0, 1;
  R.du << c.du, -s.du, 0, s.du, c.du, 0, 0, 0, 0;
  return R;
}

}  // namespace poise::dyn
