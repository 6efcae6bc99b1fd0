#include "poise/sim/collision_box.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include <Eigen/Geometry>
#include <urdf_parser/urdf_parser.h>

#include "poise/core/check.hpp"

namespace poise::sim {

namespace {

// at most this many triangles in one mesh (a foot mesh has about a thousand)
constexpr std::uint64_t kMaxTriangles = 5'000'000;

Eigen::Isometry3d transform(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// "package://x/y" is not resolvable here; plain and relative paths are taken from the URDF's directory
std::string resolve(const std::string& urdf_path, const std::string& filename) {
  if (!filename.empty() && filename[0] == '/') return filename;
  const std::string prefix = "file://";
  if (filename.rfind(prefix, 0) == 0) return filename.substr(prefix.size());
  return directory_of(urdf_path) + "/" + filename;
}

}  // namespace

std::vector<Eigen::Vector3d> read_stl_vertices(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  POISE_CHECK_ARG(f.good(), "cannot open STL file " + path);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<Eigen::Vector3d> v;
  // binary: 80-byte header, uint32 count, 50 bytes per triangle (normal, 3 vertices, attribute)
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (n <= kMaxTriangles && bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n)) {
      v.reserve(3 * static_cast<std::size_t>(n));
      for (std::uint32_t t = 0; t < n; ++t) {
        for (int k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 12 + 12 * k, 12);
          v.emplace_back(xyz[0], xyz[1], xyz[2]);
        }
      }
      return v;
    }
  }
  // ASCII: "vertex x y z" lines
  POISE_CHECK_ARG(bytes.rfind("solid", 0) == 0, "not an STL file (binary size mismatch, no 'solid'): " + path);
  std::istringstream in(bytes);
  std::string word;
  while (in >> word) {
    if (word == "vertex") {
      Eigen::Vector3d p;
      POISE_CHECK_ARG(static_cast<bool>(in >> p.x() >> p.y() >> p.z()), "bad vertex line in ASCII STL " + path);
      v.push_back(p);
      POISE_CHECK_ARG(v.size() <= 3 * kMaxTriangles, "STL file too large: " + path);
    }
  }
  POISE_CHECK_ARG(!v.empty(), "STL file without vertices: " + path);
  return v;
}


std::vector<CollisionBox> collision_boxes_from_urdf(const std::string& urdf_path, const dyn::Model& model,
                                                    const std::vector<std::string>& links) {
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDFFile(urdf_path);
  } catch (const std::exception& e) {
    POISE_CHECK_ARG(false, urdf_path + ": " + e.what());
  }
  POISE_CHECK_ARG(urdf != nullptr, "cannot parse URDF " + urdf_path);
  std::vector<std::string> names = links;
  if (names.empty()) {
    std::vector<urdf::LinkSharedPtr> all;
    urdf->getLinks(all);
    for (const auto& l : all) {
      for (const urdf::CollisionSharedPtr& c : l->collision_array) {
        if (c && c->geometry && c->geometry->type == urdf::Geometry::MESH) {
          names.push_back(l->name);
          break;
        }
      }
    }
    std::sort(names.begin(), names.end());
  }
  std::vector<CollisionBox> soles;
  for (const std::string& name : names) {
    const urdf::LinkConstSharedPtr foot = urdf->getLink(name);
    POISE_CHECK_ARG(foot != nullptr, "link '" + name + "' is not in " + urdf_path);
    // follow fixed joints up to the moving joint whose child carries the foot
    Eigen::Isometry3d T_BF = Eigen::Isometry3d::Identity();
    urdf::LinkConstSharedPtr l = foot;
    while (l->parent_joint && l->parent_joint->type == urdf::Joint::FIXED) {
      T_BF = transform(l->parent_joint->parent_to_joint_origin_transform) * T_BF;
      l = urdf->getLink(l->parent_joint->parent_link_name);
    }
    CollisionBox sole;
    sole.urdf_link = name;
    for (int i = 0; i < model.nv(); ++i) {
      if (model.links[i].mass > 0.0 && (model.links[i].name == l->name || (!l->parent_joint && model.links[i].floating_base))) {
        sole.link = i;
      }
    }
    if (sole.link < 0 && links.empty()) continue;  // a part of a fixed base
    POISE_CHECK_ARG(sole.link >= 0, "link '" + name + "': its moving body '" + l->name + "' is not in the model");
    // the bounding box of all mesh collision elements of the foot
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    int meshes = 0;
    for (const urdf::CollisionSharedPtr& c : foot->collision_array) {
      if (!c || !c->geometry || c->geometry->type != urdf::Geometry::MESH) continue;
      const auto& mesh = static_cast<const urdf::Mesh&>(*c->geometry);
      const Eigen::Isometry3d T = T_BF * transform(c->origin);
      const Eigen::Vector3d s(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      for (const Eigen::Vector3d& p : read_stl_vertices(resolve(urdf_path, mesh.filename))) {
        const Eigen::Vector3d q = T * Eigen::Vector3d(p.cwiseProduct(s));
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
      ++meshes;
    }
    POISE_CHECK_ARG(meshes > 0, "link '" + name + "' has no mesh collision element in " + urdf_path);
    sole.center_L = 0.5 * (lo + hi);
    sole.half_L = 0.5 * (hi - lo);
    soles.push_back(sole);
  }
  return soles;
}


std::vector<Eigen::Vector3d> sole_corners_W(const CollisionBox& sole, const dyn::Data& data) {
  std::vector<Eigen::Vector3d> c;
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      const Eigen::Vector3d p_L = sole.center_L + Eigen::Vector3d(sx * sole.half_L.x(), sy * sole.half_L.y(), -sole.half_L.z());
      c.push_back(data.p_WO[sole.link] + data.R_WL[sole.link] * p_L);
    }
  }
  // counter-clockwise about z in the link frame: (-,-), (+,-), (+,+), (-,+)
  return {c[0], c[2], c[3], c[1]};
}

}  // namespace poise::sim
