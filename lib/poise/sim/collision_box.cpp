#include "poise/sim/collision_box.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>


#include "poise/core/check.hpp"
#include "poise/dyn/model_io.hpp"

namespace poise::sim {

namespace {

// at most this many triangles in one mesh (a foot mesh has about a thousand)
constexpr std::uint64_t kMaxTriangles = 5'000'000;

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
  // dyn's reader: its XML pre-checks and the same merge of fixed joints into the moving bodies as `model`
  // (inertia policy irrelevant here: the model itself was read under its own)
  const std::vector<dyn::UrdfCollisionMesh> meshes = dyn::read_urdf_collision_meshes(
      urdf_path, model.num_floating == 6, dyn::InertiaPolicy::allow_triangle_violation);
  std::vector<std::string> names = links;
  if (names.empty()) {
    for (const dyn::UrdfCollisionMesh& m : meshes) names.push_back(m.urdf_link);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
  }
  std::vector<CollisionBox> boxes;
  for (const std::string& name : names) {
    CollisionBox box;
    box.urdf_link = name;
    // the bounding box of all mesh collision elements of the link, in its carrying body's frame
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    int count = 0;
    for (const dyn::UrdfCollisionMesh& m : meshes) {
      if (m.urdf_link != name) continue;
      box.link = m.link;
      for (const Eigen::Vector3d& p : read_stl_vertices(resolve(urdf_path, m.filename))) {
        const Eigen::Vector3d q = m.R_BM * p.cwiseProduct(m.scale) + m.p_BM;
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
      ++count;
    }
    POISE_CHECK_ARG(count > 0, "link '" + name + "' is not a link with a mesh collision element of " + urdf_path);
    if (box.link < 0 && links.empty()) continue;  // a part of a fixed base
    POISE_CHECK_ARG(box.link >= 0 && box.link < model.nv() && model.links[box.link].mass > 0.0,
                    "link '" + name + "': its moving body is not in the model");
    box.center_L = 0.5 * (lo + hi);
    box.half_L = 0.5 * (hi - lo);
    boxes.push_back(box);
  }
  return boxes;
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
