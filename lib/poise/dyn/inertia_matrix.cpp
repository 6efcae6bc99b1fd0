#include "poise/dyn/inertia_matrix.hpp"

#include "poise/dyn/dual.hpp"

namespace poise::dyn {

namespace {

// Momentum wrench (about the W origin) of a composite body (m, s = sum m c, J about the origin) moving with
// a unit joint rate of a revolute (angular) or prismatic (linear) joint with axis e through P.
inline DualVector unit_rate_wrench(bool angular, const Eigen::Vector3d& e, const Eigen::Vector3d& P, double m,
                                   const Eigen::Vector3d& s, const Eigen::Matrix3d& J) {
  if (angular) {
    const Eigen::Vector3d v0 = P.cross(e);  // velocity of the point at the W origin
    return {m * v0 + e.cross(s), J * e + s.cross(v0)};
  }
  return {m * e, s.cross(e)};
}

}  // namespace

namespace detail {

void composite_bodies(const Model& model, Data& data) {
  const int n = model.nv();
  for (int i = 0; i < n; ++i) {
    const double m = model.links[i].mass;
    const Eigen::Vector3d c = data.p_WO[i] + data.d_W[i];
    data.composite_mass[i] = m;
    data.composite_first_moment_W[i] = m * c;
    data.composite_inertia_W[i] =
        data.I_C_W[i] + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.links[i].parent;
    if (p >= 0) {
      data.composite_mass[p] += data.composite_mass[i];
      data.composite_first_moment_W[p] += data.composite_first_moment_W[i];
      data.composite_inertia_W[p] += data.composite_inertia_W[i];
    }
  }
}

}  // namespace detail

const Eigen::MatrixXd& generalized_inertia(const Model& model, Data& data, const Eigen::VectorXd& q) {
  const int n = model.nv();
  forward_kinematics(model, data, q);
  detail::composite_bodies(model, data);
  data.mass_matrix.setZero(n, n);
  data.reaction_inertia_matrix.setZero(n, n);
  for (int i = 0; i < n; ++i) {
    const bool rev = model.links[i].type == JointType::revolute;
    // F: wrench of subtree i for p_i (unit joint rate); Fc: for the complement p'_i
    const double mc = data.composite_mass[i];
    const Eigen::Vector3d& sc = data.composite_first_moment_W[i];
    const Eigen::Matrix3d& Jc = data.composite_inertia_W[i];
    const DualVector F = unit_rate_wrench(rev, data.e_W[i], data.p_WO[i], mc, sc, Jc);
    const DualVector Fc = unit_rate_wrench(!rev, data.e_W[i], data.p_WO[i], mc, sc, Jc);
    for (int k = i; k >= 0; k = model.links[k].parent) {
      // dual projection on the joint line of k: real part e.f, dual part moment about the axis
      const DualVector ek = line(data.e_W[k], data.p_WO[k]);
      const Dual pF = dot(ek, F);
      const bool revk = model.links[k].type == JointType::revolute;
      const double tau_k = revk ? pF.du : pF.re;
      const double react_k = revk ? pF.re : pF.du;
      data.mass_matrix(k, i) = tau_k;
      data.mass_matrix(i, k) = tau_k;
      data.reaction_inertia_matrix(k, i) = react_k;
      if (k != i) {
        const Dual pFc = dot(ek, Fc);
        data.reaction_inertia_matrix(i, k) = revk ? pFc.du : pFc.re;
      }
    }
  }
  return data.mass_matrix;
}

const Eigen::MatrixXd& convective_inertia(const Model& model, Data& data, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& qd) {
  const int n = model.nv();
  forward_kinematics(model, data, q);
  forward_velocities(model, data, qd);
  data.convective_inertia_matrix.setZero(n, n);
  data.reaction_convective_inertia_matrix.setZero(n, n);
  std::vector<int> path;
  std::vector<Eigen::Vector3d> Jw, Jv, Wn, Wf;
  for (int k = 0; k < n; ++k) {
    const Link& lk = model.links[k];
    const Eigen::Vector3d c = data.p_WO[k] + data.d_W[k];
    const Eigen::Vector3d vc = data.v_W[k] + data.w_W[k].cross(data.d_W[k]);
    const Eigen::Matrix3d& I = data.I_C_W[k];
    const Eigen::Vector3d& wk = data.w_W[k];
    path.clear();
    for (int j = k; j >= 0; j = model.links[j].parent) path.push_back(j);
    const std::size_t np = path.size();
    Jw.resize(np);
    Jv.resize(np);
    Wn.resize(np);
    Wf.resize(np);
    // COM-form Jacobian columns N_k (angular, linear) and the wrench columns M Ndot + W M E N
    for (std::size_t a = 0; a < np; ++a) {
      const int j = path[a];
      const Eigen::Vector3d& e = data.e_W[j];
      const Eigen::Vector3d ed = data.w_W[j].cross(e);
      Eigen::Vector3d jwd, jvd;
      if (model.links[j].type == JointType::revolute) {
        const Eigen::Vector3d r = c - data.p_WO[j];
        Jw[a] = e;
        Jv[a] = e.cross(r);
        jwd = ed;
        jvd = ed.cross(r) + e.cross(vc - data.v_W[j]);
      } else {
        Jw[a].setZero();
        Jv[a] = e;
        jwd.setZero();
        jvd = ed;
      }
      Wn[a] = I * jwd + wk.cross(I * Jw[a]);
      Wf[a] = lk.mass * jvd;
    }
    for (std::size_t a = 0; a < np; ++a) {
      const int ja = path[a];
      const bool reva = model.links[ja].type == JointType::revolute;
      const Eigen::Vector3d& ea = data.e_W[ja];
      const Eigen::Vector3d ra = c - data.p_WO[ja];
      for (std::size_t b = 0; b < np; ++b) {
        const int jb = path[b];
        data.convective_inertia_matrix(ja, jb) += Jw[a].dot(Wn[b]) + Jv[a].dot(Wf[b]);
        data.reaction_convective_inertia_matrix(ja, jb) += reva ? ea.dot(Wf[b]) : ea.dot(Wn[b] + ra.cross(Wf[b]));
      }
    }
  }
  return data.convective_inertia_matrix;
}

}  // namespace poise::dyn
