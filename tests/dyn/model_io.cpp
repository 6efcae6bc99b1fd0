// Model readers: JSON DH (standard and modified) and URDF (biped12, fixed joints merged).
#include <fstream>

#include <catch2/catch.hpp>

#include <urdf_parser/urdf_parser.h>

#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"

using namespace poise::dyn;
using poise::InputError;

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
  } catch (const InputError& e) {
    CHECK(e.file() == "m.json");
    CHECK(e.json_path() == "links[0].parent");
    CHECK(e.found() == "3");
  }
  CHECK_THROWS_AS(parse_dh_json(R"({"dh": "craig", "links": [{"parent": 0}]})"), InputError);
  CHECK_THROWS_AS(parse_dh_json(R"({"links": [{"parent": 0, "alpha": "two"}]})"), InputError);
  CHECK_THROWS_AS(parse_dh_json(R"({"links": [{"parent": 0, "inertia": [1, 1, 5]}]})"), InputError);
  CHECK_THROWS_AS(parse_dh_json("{not json"), InputError);
  CHECK_THROWS_AS(read_model("/nonexistent/model.json"), InputError);
}

TEST_CASE("read_urdf: biped12 has 12 revolute joints and keeps the total mass when floating", "[dyn]") {
  const std::string path = biped12_path();
  // its CAD-exported inertias violate the triangle inequality (side_attach_L_hip1: 0, 5e-6, 1.2e-5 kg m^2)
  CHECK_THROWS_WITH(read_urdf(path), Catch::Matchers::Contains("link side_attach_L_hip1 inertial inertia"));
  const Model fixed = read_urdf(path, false, InertiaPolicy::allow_triangle_violation);
  CHECK(fixed.nv() == 12);
  const Model floating = read_urdf(path, true, InertiaPolicy::allow_triangle_violation);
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

namespace {
// writes a URDF under the build tree and returns its path
std::string urdf_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(POISE_BINARY_DIR) + "/tests/dyn_" + name + ".urdf";
  std::ofstream(path) << text;
  return path;
}

std::string urdf_error(const std::string& path) {
  try {
    read_model(path);
  } catch (const InputError& e) {
    CHECK(e.file() == path);
    return std::string(e.what()).substr(path.size());  // what() starts with the file
  }
  FAIL("no InputError for " << path);
  return "";
}

std::string one_link(const std::string& mass, const std::string& inertia) {
  return "<robot name=\"r\"><link name=\"base\"/><link name=\"a\"><inertial><mass value=\"" + mass + "\"/><inertia " +
         inertia +
         "/></inertial></link><joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/>"
         "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>";
}
const std::string kUnit = R"(ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1")";
}  // namespace

TEST_CASE("read_urdf: cycles, deep XML, unphysical mass properties are InputErrors", "[dyn]") {
  using Catch::Matchers::Contains;
  using Catch::Matchers::StartsWith;
  const std::string joint = R"(<joint name="J" type="revolute"><parent link="P"/><child link="C"/><axis xyz="0 0 1"/>)"
                            R"(<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
  auto j = [&](const std::string& name, const std::string& p, const std::string& c) {
    std::string s = joint;
    s.replace(s.find("\"J\""), 3, "\"" + name + "\"");
    s.replace(s.find("\"P\""), 3, "\"" + p + "\"");
    s.replace(s.find("\"C\""), 3, "\"" + c + "\"");
    return s;
  };
  // base -> a -> b -> a: urdfdom builds the tree, the walk meets link a twice
  const std::string cycle = urdf_file("cycle", "<robot name=\"r\"><link name=\"base\"/><link name=\"a\"/><link name=\"b\"/>" +
                                                   j("j1", "base", "a") + j("j2", "a", "b") + j("j3", "b", "a") + "</robot>");
  CHECK_THAT(urdf_error(cycle), StartsWith(": "));
  // 50,000 nested elements: refused on the text, before the XML parser recurses
  std::string deep = "<robot name=\"r\">";
  for (int i = 0; i < 50000; ++i) deep += "<a x='>/'>";
  CHECK(urdf_error(urdf_file("deep", deep)) == ": expected XML elements nested at most 64 deep, found deeper nesting");
  // fuzz finding (tests/fuzz/regressions/urdf-tinyxml-read-overflow.urdf): a multi-byte sequence cut off by the end
  // of the text made TinyXML read past the buffer; invalid UTF-8 is refused on the text, naming the byte
  std::string cut = one_link("1", kUnit);
  cut.insert(cut.find("<link name=\"a\">"), "<!-- \xc3\xa4 -->");  // a valid two-byte letter in a comment is fine
  CHECK(read_model(urdf_file("utf8", cut)).nv() == 1);
  CHECK(urdf_error(urdf_file("cut_utf8", "<robot name=\"r\"><link name=\"b\xed")) ==
        ": expected UTF-8 text without NUL bytes, found the byte 0xed at byte 29 (line 1)");
  CHECK(urdf_error(urdf_file("overlong", "<robot name=\"\xc0\xaf\"/>")) ==
        ": expected UTF-8 text without NUL bytes, found the byte 0xc0 at byte 13 (line 1)");
  CHECK(urdf_error(urdf_file("surrogate", "<robot>\n<link name=\"\xed\xa0\x80\"/>")) ==
        ": expected UTF-8 text without NUL bytes, found the byte 0xed at byte 20 (line 2)");
  CHECK(urdf_error(urdf_file("nul", std::string("<robot name=\"r\">\0</robot>", 25))) ==
        ": expected UTF-8 text without NUL bytes, found a NUL byte at byte 16 (line 1)");
  CHECK(urdf_error(std::string(POISE_SOURCE_DIR) + "/tests/fuzz/regressions/urdf-tinyxml-read-overflow.urdf") ==
        ": expected UTF-8 text without NUL bytes, found the byte 0x8e at byte 57 (line 2)");
  // comments, CDATA and self-closing elements do not count as nesting
  std::string flat = one_link("1", kUnit);
  flat.insert(flat.find("<link"), "<!-- <a><a><a> --><![CDATA[<b><b>]]>" + std::string(100, ' ') + "<c/><c/>");
  CHECK(read_model(urdf_file("flat", flat)).nv() == 1);
  CHECK(urdf_error(urdf_file("neg_mass", one_link("-1", kUnit))) ==
        ": link a inertial mass: expected a mass >= 0 kg, found -1");
  CHECK_THAT(urdf_error(urdf_file("nan_mass", one_link("nan", kUnit))), Contains("expected a valid URDF, found Inertial: mass [nan] is not a float"));
  // positive diagonal, indefinite: eigenvalues 0.1 ± 0.2 (a diagonal-only check would pass it)
  CHECK_THAT(urdf_error(urdf_file("indefinite", one_link("1", R"(ixx="0.1" ixy="0.2" ixz="0" iyy="0.1" iyz="0" izz="0.1")"))),
             Contains("negative principal moment -0.1"));
  CHECK_THAT(urdf_error(urdf_file("triangle", one_link("1", R"(ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.3")"))),
             Contains("triangle inequality"));
  CHECK_THAT(urdf_error(urdf_file("huge", one_link("1e300", kUnit))), Contains("magnitude at most 1e+09"));
  CHECK_THAT(urdf_error(urdf_file("not_xml", "<robot name=\"r\"><link name=\"a\"></robot>")),
             StartsWith(": expected a valid URDF, found "));
}

TEST_CASE("read_dh_json: finite numbers within the limit, physical inertia, bounded nesting", "[dyn]") {
  using Catch::Matchers::Contains;
  auto error_of = [](const std::string& text) {
    try {
      parse_dh_json(text, "m.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    FAIL("no InputError for " << text);
    return std::string();
  };
  CHECK(error_of(R"({"links": [{"parent": 0, "a": 1e308}]})") ==
        "m.json: links[0].a: expected a finite number of magnitude at most 1e+09, found 1e+308");
  CHECK_THAT(error_of(R"({"links": [{"parent": 0, "mass": 1, "inertia": [0.1, 0.1, 0.1, 0.2, 0, 0]}]})"),
             Contains("links[0].inertia: expected a physical inertia"));
  CHECK_THAT(error_of(R"({"links": [{"parent": 0, "mass": -1}]})"), Contains("links[0].mass: expected a mass >= 0 kg"));
  CHECK_THAT(error_of(R"({"links": [{"parent": 18446744073709551615}]})"), Contains("links[0].parent: expected 0 (base)"));
  CHECK_THAT(error_of(std::string(100000, '[')), Contains("nested at most 64 deep"));
  CHECK_THAT(error_of("{not json"), Contains("m.json: expected valid JSON, found parse error"));
  // fuzzing finding: a number where a name string belongs escaped as a library type_error (exit 3)
  CHECK(error_of(R"({"links": [{"name": 0, "parent": 0}]})") == "m.json: links[0].name: expected a string, found 0");
  CHECK_THAT(error_of(R"({"name": [1], "links": [{"parent": 0}]})"), Contains("m.json: name: expected a string"));
  CHECK_THAT(error_of(R"({"links": [{"parent": 0, "joint_name": {}}]})"), Contains("links[0].joint_name"));
  CHECK_THAT(error_of(R"({"links": [{"parent": 0, "joint": 1}]})"), Contains("links[0].joint: expected a string"));
  CHECK_THAT(error_of(R"({"links": [{"parent": 0, "actuated": "yes"}]})"),
             Contains("links[0].actuated: expected true or false"));
}
