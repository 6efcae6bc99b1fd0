// URDF reader on urdfdom: moving joints become links, fixed joints are merged into the moving parent body.
#include <fstream>
#include <functional>

#include <urdf_parser/urdf_parser.h>

#include "poise/core/check.hpp"
#include "poise/dyn/model_io.hpp"

namespace poise::dyn {

namespace {

Eigen::Matrix3d rotation(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}
Eigen::Vector3d vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

// mass properties accumulated about the body-frame origin
struct MassSum {
  double m = 0.0;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();  // sum m c
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // inertia about the body origin
};

}  // namespace

Model read_urdf(const std::string& path, bool floating_base) {
  if (!std::ifstream(path)) throw ModelFileError(path, "(file)", "a readable URDF file", "cannot open");
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDFFile(path);
  } catch (const std::exception& e) {
    throw ModelFileError(path, "(document)", "a valid URDF", e.what());
  }
  if (!urdf) throw ModelFileError(path, "(document)", "a readable, valid URDF", "a parse error (see the console output)");
  Model model;
  model.name = urdf->getName();
  model.gravity_W = Eigen::Vector3d(0.0, 0.0, -9.81);
  std::vector<MassSum> sums;
  std::vector<Link> links;
  int root_body = -1;
  if (floating_base) {
    Link body;
    body.name = urdf->getRoot()->name;
    add_floating_base(model, body);  // mass properties set below
    root_body = 5;
    sums.resize(6);
  }
  // depth-first walk: (link, body index, placement of the link frame in the body frame)
  std::function<void(const urdf::LinkConstSharedPtr&, int, const Eigen::Matrix3d&, const Eigen::Vector3d&)> walk;
  walk = [&](const urdf::LinkConstSharedPtr& ul, int body, const Eigen::Matrix3d& R_BL, const Eigen::Vector3d& p_BL) {
    if (ul->inertial && body >= 0) {
      const urdf::Inertial& in = *ul->inertial;
      const Eigen::Matrix3d R_LI = rotation(in.origin.rotation);
      Eigen::Matrix3d I_I;
      I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Eigen::Vector3d c = p_BL + R_BL * vec(in.origin.position);
      const Eigen::Matrix3d I_C = (R_BL * R_LI) * I_I * (R_BL * R_LI).transpose();
      MassSum& S = sums[body];
      S.m += in.mass;
      S.s += in.mass * c;
      S.J += I_C + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    }
    for (const urdf::JointSharedPtr& uj : ul->child_joints) {
      const urdf::LinkConstSharedPtr child = urdf->getLink(uj->child_link_name);
      if (!child) throw ModelFileError(path, "joint " + uj->name, "a child link that exists", uj->child_link_name);
      const Eigen::Matrix3d R_LJ = rotation(uj->parent_to_joint_origin_transform.rotation);
      const Eigen::Vector3d p_LJ = vec(uj->parent_to_joint_origin_transform.position);
      const Eigen::Matrix3d R_BJ = R_BL * R_LJ;
      const Eigen::Vector3d p_BJ = p_BL + R_BL * p_LJ;
      if (uj->type == urdf::Joint::FIXED) {
        walk(child, body, R_BJ, p_BJ);
        continue;
      }
      Link link;
      link.name = child->name;
      link.joint_name = uj->name;
      link.parent = body;
      if (uj->type == urdf::Joint::REVOLUTE || uj->type == urdf::Joint::CONTINUOUS) {
        link.type = JointType::revolute;
      } else if (uj->type == urdf::Joint::PRISMATIC) {
        link.type = JointType::prismatic;
      } else {
        throw ModelFileError(path, "joint " + uj->name + " type", "revolute, continuous, prismatic or fixed",
                             "a floating or planar joint");
      }
      const Eigen::Vector3d axis = vec(uj->axis);
      if (axis.norm() < 1e-12) throw ModelFileError(path, "joint " + uj->name + " axis", "a non-zero axis", "0 0 0");
      link.axis_L = axis.normalized();
      link.R_PL = R_BJ;
      link.p_PL = p_BJ;
      int index;
      try {
        index = add_link(model, link);
      } catch (const poise::InvalidArgument& e) {
        throw ModelFileError(path, "joint " + uj->name, "a consistent joint", e.what());
      }
      sums.resize(model.links.size());
      walk(child, index, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    }
  };
  walk(urdf->getRoot(), root_body, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  for (int i = 0; i < model.nv(); ++i) {
    const MassSum& S = sums[i];
    Link& l = model.links[i];
    l.mass = S.m;
    if (S.m > 0.0) {
      const Eigen::Vector3d c = S.s / S.m;
      l.com_L = c;
      const Eigen::Matrix3d I = S.J - S.m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      l.inertia_C_L = 0.5 * (I + I.transpose());
    }
  }
  if (model.links.empty()) throw ModelFileError(path, "(robot)", "at least one moving joint", "none");
  finalize(model);
  return model;
}

}  // namespace poise::dyn
