// URDF reader on urdfdom: moving joints become links, fixed joints are merged into the moving parent body.
// Before urdfdom sees the text: size and XML nesting limits (its XML parser recurses per element) and strict
// UTF-8 (its XML parser reads past a truncated multi-byte sequence); after:
// a tree (no link reached twice), finite numbers within limits::max_model_abs, physical mass properties.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <mutex>
#include <set>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "poise/core/check.hpp"
#include "poise/core/input_file.hpp"
#include "poise/core/limits.hpp"
#include "poise/dyn/model_io.hpp"

namespace poise::dyn {

namespace {

Eigen::Matrix3d rotation(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}
Eigen::Vector3d vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

// Depth of element nesting of an XML text, an upper bound of what the XML parser will recurse through:
// comments, CDATA, declarations and processing instructions are skipped, quoted attribute values may hold
// '>' and '/'. Stops counting once `limit` is exceeded.
std::size_t xml_depth(const std::string& t, std::size_t limit) {
  std::size_t depth = 0, deepest = 0;
  const std::size_t n = t.size();
  auto skip_past = [&](std::size_t from, const char* end) {
    const std::size_t k = t.find(end, from);
    return k == std::string::npos ? n : k + std::char_traits<char>::length(end);
  };
  for (std::size_t i = t.find('<'); i < n && deepest <= limit; i = t.find('<', i)) {
    if (t.compare(i, 4, "<!--") == 0) {
      i = skip_past(i + 4, "-->");
    } else if (t.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_past(i + 9, "]]>");
    } else if (t.compare(i, 2, "<?") == 0) {
      i = skip_past(i + 2, "?>");
    } else if (t.compare(i, 2, "<!") == 0 || t.compare(i, 2, "</") == 0) {
      depth -= (t.compare(i, 2, "</") == 0 && depth > 0) ? 1 : 0;
      i = skip_past(i + 2, ">");
    } else {
      // a start tag: to its '>' outside quotes; "/>" closes it at once
      char quote = 0;
      std::size_t k = i + 1;
      for (; k < n && (quote || t[k] != '>'); ++k) {
        if (quote ? t[k] == quote : (t[k] == '"' || t[k] == '\'')) {
          quote = quote ? 0 : t[k];
        }
      }
      if (!(k < n && t[k - 1] == '/')) {
        deepest = std::max(deepest, ++depth);
      }
      i = k < n ? k + 1 : n;
    }
  }
  return deepest;
}

// First byte offset where t is not UTF-8 text without NUL bytes, or npos. TinyXML (under urdfdom) steps over
// a multi-byte sequence by its lead byte's length, so a sequence truncated by the end of the text or by a NUL
// makes it read past the buffer; strict UTF-8 (no overlong forms, no surrogates, at most U+10FFFF) rules
// that out.
std::size_t invalid_utf8_at(const std::string& t) {
  const auto* u = reinterpret_cast<const unsigned char*>(t.data());
  const std::size_t n = t.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char b = u[i];
    if (b == 0) return i;
    if (b < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // range of the second byte
    if (b >= 0xC2 && b <= 0xDF) {
      len = 2;
    } else if (b >= 0xE0 && b <= 0xEF) {
      len = 3;
      lo = b == 0xE0 ? 0xA0 : 0x80;
      hi = b == 0xED ? 0x9F : 0xBF;
    } else if (b >= 0xF0 && b <= 0xF4) {
      len = 4;
      lo = b == 0xF0 ? 0x90 : 0x80;
      hi = b == 0xF4 ? 0x8F : 0xBF;
    } else {
      return i;
    }
    if (i + len > n || u[i + 1] < lo || u[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k) {
      if (u[i + k] < 0x80 || u[i + k] > 0xBF) return i;
    }
    i += len;
  }
  return std::string::npos;
}

// urdfdom reports its errors through console_bridge; collect them for the message instead of the console
class CollectErrors : public console_bridge::OutputHandler {
 public:
  std::string text;
  void log(const std::string& msg, console_bridge::LogLevel level, const char* /*filename*/, int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      text += (text.empty() ? "" : "; ") + msg;
    }
  }
};

urdf::ModelInterfaceSharedPtr parse_urdf_text(const std::string& xml, std::string& errors) {
  static std::mutex m;  // console_bridge's handler is process-wide
  std::lock_guard<std::mutex> lock(m);
  CollectErrors collect;
  console_bridge::useOutputHandler(&collect);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    collect.text += (collect.text.empty() ? "" : "; ") + std::string(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  errors = collect.text.size() > 300 ? collect.text.substr(0, 300) + "..." : collect.text;
  return model;
}

std::string show(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// mass properties accumulated about the body-frame origin
struct MassSum {
  double m = 0.0;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();  // sum m c
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // inertia about the body origin
};

}  // namespace

Model read_urdf(const std::string& path, bool floating_base) {
  return read_urdf(path, floating_base, InertiaPolicy::physical);
}

namespace {

Model read_urdf_impl(const std::string& path, bool floating_base, InertiaPolicy policy,
                     std::vector<UrdfCollisionMesh>* meshes) {
  const std::string xml = read_input_file(path, "a readable URDF file");
  const std::size_t depth = xml_depth(xml, limits::max_xml_depth);
  if (depth > limits::max_xml_depth) {
    throw InputError(path, "", "XML elements nested at most " + std::to_string(limits::max_xml_depth) + " deep",
                     "deeper nesting");
  }
  if (const std::size_t at = invalid_utf8_at(xml); at != std::string::npos) {
    const auto line = 1 + std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned>(static_cast<unsigned char>(xml[at])));
    throw InputError(path, "", "UTF-8 text without NUL bytes",
                     std::string(xml[at] == '\0' ? "a NUL byte" : "the byte " + std::string(byte)) + " at byte " +
                         std::to_string(at) + " (line " + std::to_string(line) + ")");
  }
  std::string errors;
  const urdf::ModelInterfaceSharedPtr urdf = parse_urdf_text(xml, errors);
  // urdfdom links own their children by shared_ptr: a joint cycle is an ownership cycle that would leak the
  // whole model, so the child lists are cleared on every way out of this function
  struct BreakCycles {
    const urdf::ModelInterfaceSharedPtr& m;
    ~BreakCycles() {
      if (!m) return;
      for (auto& named : m->links_) {
        named.second->child_links.clear();
        named.second->child_joints.clear();
      }
    }
  } break_cycles{urdf};
  // urdfdom may log an error and go on with a default (a mass "nan" becomes 0): any error refuses the file
  if (!urdf || !errors.empty()) throw InputError(path, "", "a valid URDF", errors.empty() ? "a URDF parse error" : errors);
  if (urdf->links_.size() > limits::max_model_links) {
    throw InputError(path, "", "at most " + std::to_string(limits::max_model_links) + " links",
                     std::to_string(urdf->links_.size()));
  }
  auto finite = [&](const std::string& where, std::initializer_list<double> xs) {
    for (double x : xs) {
      if (!std::isfinite(x) || std::abs(x) > limits::max_model_abs) {
        throw InputError(path, where, "finite numbers of magnitude at most " + show(limits::max_model_abs), show(x));
      }
    }
  };
  auto finite_pose = [&](const std::string& where, const urdf::Pose& p) {
    finite(where + " origin xyz", {p.position.x, p.position.y, p.position.z});
    finite(where + " origin rpy", {p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w});
  };
  std::set<std::string> visited;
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
    if (!visited.insert(ul->name).second) {
      throw InputError(path, "link " + ul->name, "a tree (every link the child of at most one joint, no cycle)",
                       "a link reached twice");
    }
    if (ul->inertial) {
      const urdf::Inertial& in = *ul->inertial;
      const std::string where = "link " + ul->name + " inertial";
      finite_pose(where, in.origin);
      finite(where + " mass", {in.mass});
      if (in.mass < 0.0) throw InputError(path, where + " mass", "a mass >= 0 kg", show(in.mass));
      finite(where + " inertia", {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz});
      Eigen::Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const std::string problem = inertia_problem(I, policy == InertiaPolicy::physical);
      if (!problem.empty()) {
        throw InputError(path, where + " inertia",
                         "a physical inertia (positive semi-definite, principal moments satisfying the triangle "
                         "inequalities)",
                         problem);
      }
    }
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
    if (meshes) {
      for (const urdf::CollisionSharedPtr& c : ul->collision_array) {
        if (!c || !c->geometry || c->geometry->type != urdf::Geometry::MESH) continue;
        const auto& mesh = static_cast<const urdf::Mesh&>(*c->geometry);
        const std::string where = "link " + ul->name + " collision";
        finite_pose(where, c->origin);
        finite(where + " mesh scale", {mesh.scale.x, mesh.scale.y, mesh.scale.z});
        UrdfCollisionMesh m;
        m.urdf_link = ul->name;
        m.link = body;
        m.filename = mesh.filename;
        m.scale = vec(mesh.scale);
        m.R_BM = R_BL * rotation(c->origin.rotation);
        m.p_BM = p_BL + R_BL * vec(c->origin.position);
        meshes->push_back(m);
      }
    }
    for (const urdf::JointSharedPtr& uj : ul->child_joints) {
      const urdf::LinkConstSharedPtr child = urdf->getLink(uj->child_link_name);
      if (!child) throw InputError(path, "joint " + uj->name, "a child link that exists", uj->child_link_name);
      finite_pose("joint " + uj->name, uj->parent_to_joint_origin_transform);
      finite("joint " + uj->name + " axis", {uj->axis.x, uj->axis.y, uj->axis.z});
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
        throw InputError(path, "joint " + uj->name + " type", "revolute, continuous, prismatic or fixed",
                             "a floating or planar joint");
      }
      const Eigen::Vector3d axis = vec(uj->axis);
      if (axis.norm() < 1e-12) throw InputError(path, "joint " + uj->name + " axis", "a non-zero axis", "0 0 0");
      link.axis_L = axis.normalized();
      link.R_PL = R_BJ;
      link.p_PL = p_BJ;
      int index;
      try {
        index = add_link(model, link);
      } catch (const poise::InvalidArgument& e) {
        throw InputError(path, "joint " + uj->name, "a consistent joint", e.what());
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
  if (model.links.empty()) throw InputError(path, "robot", "at least one moving joint", "none");
  finalize(model);
  return model;
}

}  // namespace

Model read_urdf(const std::string& path, bool floating_base, InertiaPolicy policy) {
  return read_urdf_impl(path, floating_base, policy, nullptr);
}


std::vector<UrdfCollisionMesh> read_urdf_collision_meshes(const std::string& path, bool floating_base,
                                                          InertiaPolicy policy) {
  std::vector<UrdfCollisionMesh> meshes;
  read_urdf_impl(path, floating_base, policy, &meshes);
  return meshes;
}

}  // namespace poise::dyn
