// Model readers: JSON DH (standard and modified) and URDF (biped12, fixed joints merged).
#include <fstream>

#include <catch2/catch.hpp>

#include <urdf_parser/urdf_parser.h>

#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"

using namespace poise::dyn;

namespace {
const std::string kBiped12 = "/work/shared/models/biped12/Biped_12DOF_210923.urdf";
std::string biped12_path() {
  const std::string local = std::string(POISE_SOURCE_DIR) + "/../shared/models/biped12/Biped_12DOF_210923.urdf";
  std::ifstream f(local);
  return f ? local : kBiped12;
}
}  // namespace

TEST_CASE("read_dh_json: standard and modified DH give the same planar chain", "[dyn]") {
  // a planar 2R written in both conventions; link frames differ, the dynamics must not
  const std::string std_dh = R"({"dh": "standard", "gravity": [0, -9.81, 0], "links": [
    {"parent": 0, "a": 1.0, "mass": 1.5, "com": [-0.5, 0, 0], "inertia": [0.1, 0.1, 0.125]},
    {"parent": 1, "a": 0.8, "mass": 1.0, "com": [-0.4, 0, 0], "inertia": [0.05, 0.05, 0.05]}]})";
  const std::string mod_dh = R"({"dh": "modified", "gravity": [0, -9.81, 0], "links": [
    {"parent": 0, "a": 0.0, "mass": 1.5, "com": [0.5, 0, 0], "inertia": [0.1, 0.1, 0.125]},
    {"parent": 1, "a": 1.0, "mass": 1.0, "com": [0.4, 0, 0], "inertia": [0.05, 0.05, 0.05]}]})";
  const Model a = parse_dh_json(std_dh), b = parse_dh_json(mod_dh);
  Data da = make_data(a), db = make_data(b);
  const Eigen::Vector2d q(0.3, -0.7), qd(0.5, 1.5), qdd(-1.0, 2.0);
  const Eigen::VectorXd ta = inverse_dynamics(a, da, q, qd, qdd), tb = inverse_dynamics(b, db, q, qd, qdd);
  CHECK((ta - tb).norm() < 1e-12);
}

TEST_CASE("read_dh_json: errors name file, field, expected and found", "[dyn]") {
  try {
    parse_dh_json(R"({"links": [{"parent": 3}]})", "m.json");
    FAIL("no throw");
  } catch (const ModelFileError& e) {
    CHECK(e.file == "m.json");
    CHECK(e.field == "links[0].parent");
    CHECK(e.found == "3");
  }
  CHECK_THROWS_AS(parse_dh_json(R"({"dh": "craig", "links": [{"parent": 0}]})"), ModelFileError);
  CHECK_THROWS_AS(parse_dh_json(R"({"links": [{"parent": 0, "alpha": "two"}]})"), ModelFileError);
  CHECK_THROWS_AS(parse_dh_json(R"({"links": [{"parent": 0, "inertia": [1, 1, 5]}]})"), ModelFileError);
  CHECK_THROWS_AS(parse_dh_json("{not json"), ModelFileError);
  CHECK_THROWS_AS(read_model("/nonexistent/model.json"), ModelFileError);
}

TEST_CASE("read_urdf: biped12 has 12 revolute joints and keeps the total mass when floating", "[dyn]") {
  const std::string path = biped12_path();
  const Model fixed = read_urdf(path);
  CHECK(fixed.nv() == 12);
  const Model floating = read_urdf(path, true);
  CHECK(floating.nv() == 18);
  // total mass: sum over every URDF link straight from urdfdom (independent of the merging)
  const auto urdf = urdf::parseURDFFile(path);
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  double m = 0;
  for (const auto& l : links)
    if (l->inertial) m += l->inertial->mass;
  CHECK(std::abs(total_mass(floating) - m) < 1e-12);
  CHECK(std::abs(m - 1.40) < 0.02);  // "about 1.40 kg" (models/biped12/README.md)
  for (const Link& l : fixed.links) CHECK(l.mass > 0.0);
}
