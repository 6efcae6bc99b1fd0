#include "poise/sim/mjcf.hpp"

#include <iomanip>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "poise/core/check.hpp"

namespace poise::sim {

namespace {

std::string num(double x) {
  std::ostringstream os;
  os << std::setprecision(17) << x;
  return os.str();
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

bool mergeable(const dyn::Model& model, int i) {
  const dyn::Link& l = model.links[i];
  if (l.mass > 0.0 || model.children[i].size() != 1) return false;
  const dyn::Link& c = model.links[model.children[i][0]];
  return c.R_PL.isIdentity(0.0) && c.p_PL.isZero(0.0);
}

void emit(const dyn::Model& model, int i, std::ostringstream& os, int depth) {
  const std::string ind(2 * depth, ' ');
  // the joints of this MuJoCo body: a run of mergeable massless links ending in a massive one
  std::vector<int> run{i};
  while (mergeable(model, run.back())) run.push_back(model.children[run.back()][0]);
  const int last = run.back();
  const dyn::Link& first = model.links[i];
  const dyn::Link& body = model.links[last];
  POISE_CHECK_ARG(body.mass > 0.0, "link '" + body.name + "' is massless: MuJoCo needs a positive mass");
  const Eigen::Quaterniond q(first.R_PL);
  os << ind << "<body name=\"" << body.name << "\" pos=\"" << vec(first.p_PL) << "\" quat=\"" << num(q.w()) << " "
     << num(q.x()) << " " << num(q.y()) << " " << num(q.z()) << "\">\n";
  for (int k : run) {
    const dyn::Link& l = model.links[k];
    os << ind << "  <joint name=\"" << l.joint_name << "\" type=\""
       << (l.type == dyn::JointType::revolute ? "hinge" : "slide") << "\" pos=\"0 0 0\" axis=\"" << vec(l.axis_L)
       << "\" limited=\"false\" damping=\"0\" armature=\"0\"/>\n";
  }
  // principal axes computed here (Eigen, to 1e-16) so that MuJoCo's compiler does not re-diagonalize
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(body.inertia_C_L);
  Eigen::Matrix3d V = eig.eigenvectors();
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  const Eigen::Quaterniond qi(V);
  os << ind << "  <inertial pos=\"" << vec(body.com_L) << "\" quat=\"" << num(qi.w()) << " " << num(qi.x()) << " "
     << num(qi.y()) << " " << num(qi.z()) << "\" mass=\"" << num(body.mass) << "\" diaginertia=\""
     << vec(eig.eigenvalues()) << "\"/>\n";
  for (int c : model.children[last]) emit(model, c, os, depth + 1);
  os << ind << "</body>\n";
}

}  // namespace

std::string to_mjcf(const dyn::Model& model) {
  POISE_CHECK_ARG(model.children.size() == model.links.size(), "call dyn::finalize(model) first");
  std::ostringstream os;
  os << "<mujoco model=\"" << model.name << "\">\n"
     << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\"/>\n"
     << "  <option gravity=\"" << vec(model.gravity_W) << "\" timestep=\"0.001\">\n"
     << "    <flag contact=\"disable\" limit=\"disable\" passive=\"disable\" frictionloss=\"disable\"/>\n"
     << "  </option>\n"
     << "  <worldbody>\n";
  for (int i = 0; i < model.nv(); ++i) {
    if (model.links[i].parent < 0) emit(model, i, os, 2);
  }
  os << "  </worldbody>\n</mujoco>\n";
  return os.str();
}

}  // namespace poise::sim
