#include "poise/dyn/model.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "poise/core/check.hpp"

namespace poise::dyn {

namespace {
std::string show(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
}  // namespace

std::string inertia_problem(const Eigen::Matrix3d& I, bool triangle) {
  if (!I.allFinite()) {
    return "an inertia with a non-finite entry";
  }
  const double scale = I.cwiseAbs().maxCoeff();
  const double tol = 1e-9 * scale;
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > tol) {
    return "a non-symmetric inertia";
  }
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (I + I.transpose()),
                                                                           Eigen::EigenvaluesOnly)
                                .eigenvalues();  // ascending
  if (e[0] < -tol) {
    return "an inertia with a negative principal moment " + show(e[0]) + " kg m^2 (not positive semi-definite)";
  }
  if (triangle && e[0] + e[1] < e[2] - tol) {
    return "principal moments " + show(e[0]) + ", " + show(e[1]) + ", " + show(e[2]) +
           " kg m^2 violating the triangle inequality I1 + I2 >= I3";
  }
  return "";
}

int add_link(Model& model, Link link) {
  const int index = model.nv();
  POISE_CHECK_ARG(link.parent >= -1 && link.parent < index,
                  "link '" + link.name + "': parent index must name an earlier link (or -1 for the base)");
  POISE_CHECK_ARG(std::abs(link.axis_L.norm() - 1.0) < 1e-9, "link '" + link.name + "': joint axis must be a unit vector");
  POISE_CHECK_ARG(std::isfinite(link.mass) && link.mass >= 0.0, "link '" + link.name + "': mass must be finite and >= 0");
  const std::string inertia = inertia_problem(link.inertia_C_L, false);
  POISE_CHECK_ARG(inertia.empty(), "link '" + link.name + "': " + inertia);
  POISE_CHECK_ARG(link.p_PL.allFinite() && link.com_L.allFinite() && link.R_PL.allFinite(),
                  "link '" + link.name + "': placement and COM must be finite");
  POISE_CHECK_ARG((link.R_PL.transpose() * link.R_PL - Eigen::Matrix3d::Identity()).norm() < 1e-9,
                  "link '" + link.name + "': R_PL must be a rotation");
  if (link.joint_name.empty()) link.joint_name = link.name + "_joint";
  model.links.push_back(std::move(link));
  return index;
}

int add_floating_base(Model& model, Link body) {
  POISE_CHECK_ARG(model.links.empty(), "the floating base must be added before any other link");
  const char* names[6] = {"base_x", "base_y", "base_z", "base_rz", "base_ry", "base_rx"};
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                   Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  for (int k = 0; k < 6; ++k) {
    Link l;
    l.name = (k < 5) ? body.name + "_" + names[k] : body.name;
    l.joint_name = body.name + "_" + names[k];
    l.parent = k - 1;
    l.type = (k < 3) ? JointType::prismatic : JointType::revolute;
    l.axis_L = axes[k];
    l.actuated = false;
    l.floating_base = true;
    if (k == 5) {
      l.mass = body.mass;
      l.com_L = body.com_L;
      l.inertia_C_L = body.inertia_C_L;
    }
    add_link(model, l);
  }
  model.num_floating = 6;
  return 5;
}

void finalize(Model& model) {
  POISE_CHECK_ARG(model.nv() > 0, "model '" + model.name + "' has no moving link");
  model.children.assign(model.links.size(), {});
  for (int i = 0; i < model.nv(); ++i) {
    const Link& l = model.links[i];
    POISE_CHECK_ARG(l.parent < i, "link '" + l.name + "': parent must come first");
    if (l.parent >= 0) model.children[l.parent].push_back(i);
  }
}

double total_mass(const Model& model) {
  double m = 0.0;
  for (const Link& l : model.links) m += l.mass;
  return m;
}

Data make_data(const Model& model) {
  const std::size_t n = model.links.size();
  Data d;
  d.R_WL.resize(n);
  d.p_WO.resize(n);
  d.e_W.resize(n);
  d.d_W.resize(n);
  d.I_C_W.resize(n);
  d.w_W.resize(n);
  d.v_W.resize(n);
  d.wd_W.resize(n);
  d.a_W.resize(n);
  d.n_W.resize(n);
  d.f_W.resize(n);
  d.composite_inertia_W.resize(n);
  d.composite_first_moment_W.resize(n);
  d.composite_mass.resize(n);
  d.articulated_inertia.resize(n);
  d.articulated_axis_wrench.resize(n);
  d.articulated_bias_wrench.resize(n);
  d.joint_rate_twist.resize(n);
  const auto nv = static_cast<Eigen::Index>(n);
  d.articulated_joint_inertia.setZero(nv);
  d.reduced_joint_force.setZero(nv);
  d.tau.setZero(nv);
  d.joint_reaction.setZero(nv);
  d.qdd.setZero(nv);
  d.mass_matrix.setZero(nv, nv);
  d.reaction_inertia_matrix.setZero(nv, nv);
  d.convective_inertia_matrix.setZero(nv, nv);
  d.reaction_convective_inertia_matrix.setZero(nv, nv);
  d.scratch.setZero(nv);
  return d;
}

void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q) {
  POISE_CHECK_SIZE(q.size(), model.nv());
  POISE_CHECK_SIZE(static_cast<int>(data.R_WL.size()), model.nv());
  for (int i = 0; i < model.nv(); ++i) {
    const Link& l = model.links[i];
    Eigen::Matrix3d R_WP = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p_WP = Eigen::Vector3d::Zero();
    if (l.parent >= 0) {
      R_WP = data.R_WL[l.parent];
      p_WP = data.p_WO[l.parent];
    }
    const Eigen::Matrix3d R_WJ = R_WP * l.R_PL;  // joint frame before the joint motion
    data.e_W[i] = R_WJ * l.axis_L;
    if (l.type == JointType::revolute) {
      data.R_WL[i] = R_WJ * Eigen::AngleAxisd(q[i], l.axis_L).toRotationMatrix();
      data.p_WO[i] = p_WP + R_WP * l.p_PL;
    } else {
      data.R_WL[i] = R_WJ;
      data.p_WO[i] = p_WP + R_WP * l.p_PL + data.e_W[i] * q[i];
    }
    data.d_W[i] = data.R_WL[i] * l.com_L;
    data.I_C_W[i] = data.R_WL[i] * l.inertia_C_L * data.R_WL[i].transpose();
  }
}

void forward_velocities(const Model& model, Data& data, const Eigen::VectorXd& qd) {
  POISE_CHECK_SIZE(qd.size(), model.nv());
  for (int i = 0; i < model.nv(); ++i) {
    const Link& l = model.links[i];
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
    if (l.parent >= 0) {
      w = data.w_W[l.parent];
      v = data.v_W[l.parent] + w.cross(data.p_WO[i] - data.p_WO[l.parent]);
    }
    if (l.type == JointType::revolute) {
      w += data.e_W[i] * qd[i];
    } else {
      v += data.e_W[i] * qd[i];
    }
    data.w_W[i] = w;
    data.v_W[i] = v;
  }
}

bool is_ancestor(const Model& model, int a, int b) {
  while (b >= 0) {
    if (b == a) return true;
    b = model.links[b].parent;
  }
  return false;
}

}  // namespace poise::dyn
