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

void emit(const dyn::Model& model, int i, std::ostringstream& os, int depth, const MjcfWorld* world) {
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
  if (world) {
    // robot geoms: contype 1, conaffinity 0 (no self-collision), zero friction (the planes' counts)
    const auto boxes = [&](const std::vector<CollisionBox>& list, const char* prefix) {
      for (std::size_t k = 0; k < list.size(); ++k) {
        if (list[k].link != last) continue;
        os << ind << "  <geom name=\"" << prefix << k << "\" type=\"box\" pos=\"" << vec(list[k].center_L)
           << "\" size=\"" << vec(list[k].half_L) << "\" contype=\"1\" conaffinity=\"0\" condim=\"3\""
           << " friction=\"0 0 0\" mass=\"0\"/>\n";
      }
    };
    boxes(world->soles, "sole");
    boxes(world->parts, "part");
  }
  for (int c : model.children[last]) emit(model, c, os, depth + 1, world);
  os << ind << "</body>\n";
}

std::string mjcf(const dyn::Model& model, const MjcfWorld* world) {
  POISE_CHECK_ARG(model.children.size() == model.links.size(), "call dyn::finalize(model) first");
  std::ostringstream os;
  os << "<mujoco model=\"" << model.name << "\">\n"
     << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\"/>\n"
     << "  <option gravity=\"" << vec(model.gravity_W) << "\" timestep=\"" << num(world ? world->timestep : 0.001)
     << "\"" << (world ? " cone=\"elliptic\"" : "") << ">\n"
     << "    <flag contact=\"" << (world ? "enable" : "disable")
     << "\" limit=\"disable\" passive=\"disable\" frictionloss=\"disable\"/>\n"
     << "  </option>\n";
  // contacts: the exact Coulomb cone (elliptic), as the statics link and the friction check use it, not
  // MuJoCo's default pyramid (which also costs 4 instead of 3 constraint rows per contact)
  // room for every sole corner and a fall onto many parts; njmax sizes dense njmax^2 buffers, keep it small
  if (world) os << "  <size nconmax=\"150\" njmax=\"600\"/>\n";
  os << "  <worldbody>\n";
  if (world) {
    os << "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 0\" size=\"10 10 0.1\" contype=\"0\" conaffinity=\"1\""
       << " condim=\"3\" friction=\"" << num(world->floor_friction) << " 0 0\"/>\n";
    if (world->box) {
      const PlaneBox& b = *world->box;
      const Eigen::Vector3d c(b.center_W.x(), b.center_W.y(), 0.5 * b.center_W.z());
      const Eigen::Vector3d h(b.half_xy.x(), b.half_xy.y(), 0.5 * b.center_W.z());
      os << "    <geom name=\"box\" type=\"box\" pos=\"" << vec(c) << "\" size=\"" << vec(h)
         << "\" contype=\"0\" conaffinity=\"1\" condim=\"3\" friction=\"" << num(b.friction) << " 0 0\"/>\n";
    }
  }
  for (int i = 0; i < model.nv(); ++i) {
    if (model.links[i].parent < 0) emit(model, i, os, 2, world);
  }
  os << "  </worldbody>\n</mujoco>\n";
  return os.str();
}

}  // namespace

std::string to_mjcf(const dyn::Model& model) { return mjcf(model, nullptr); }


std::string to_mjcf(const dyn::Model& model, const MjcfWorld& world) {
  POISE_CHECK_ARG(world.timestep > 0.0 && world.timestep <= 0.01, "plant step in (0, 0.01] s");
  POISE_CHECK_ARG(world.floor_friction >= 0.0, "floor friction >= 0");
  if (world.box) POISE_CHECK_ARG(world.box->center_W.z() > 0.0 && world.box->friction >= 0.0, "box top above the floor");
  return mjcf(model, &world);
}

}  // namespace poise::sim
