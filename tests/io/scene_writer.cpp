#include "poise/io/scene_writer.hpp"

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "poise/core/check.hpp"
#include "poise/core/input_error.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/stability/kinematic_disturbance.hpp"

using poise::geom::FT;
using poise::io::read_scene_file;
using poise::io::read_scene_string;
using poise::io::scene_to_json;
using poise::stability::Curve;
using poise::stability::Scene;

namespace {

bool same_curve(const Curve& a, const Curve& b) {
  return a.shape == b.shape && (!a.is_arc() || a.rho == b.rho);
}

// field-by-field comparison (the normal's origin flag is compared separately: the writer states the vector)
void check_same_scene(const Scene& a, const Scene& b) {
  CHECK(a.name == b.name);
  CHECK(a.mass == b.mass);
  CHECK(a.gravity == b.gravity);
  REQUIRE(a.contacts.size() == b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    INFO("contact " << i);
    const auto &ca = a.contacts[i], &cb = b.contacts[i];
    CHECK(ca.id == cb.id);
    CHECK(ca.p_WC == cb.p_WC);
    CHECK(ca.n_W == cb.n_W);
    CHECK(ca.mu == cb.mu);
    CHECK(same_curve(ca.body, cb.body));
    CHECK(same_curve(ca.ground, cb.ground));
  }
  REQUIRE(a.applied.size() == b.applied.size());
  for (std::size_t i = 0; i < a.applied.size(); ++i) {
    CHECK(a.applied[i].f_W == b.applied[i].f_W);
    CHECK(a.applied[i].at_cg == b.applied[i].at_cg);
    if (!a.applied[i].at_cg) {
      CHECK(a.applied[i].p_WP == b.applied[i].p_WP);
    }
  }
  REQUIRE(a.p_WG.has_value() == b.p_WG.has_value());
  if (a.p_WG) {
    CHECK(*a.p_WG == *b.p_WG);
  }
}

}  // namespace

TEST_CASE("scene_to_json: read(write(read(x))) equals read(x) field by field", "[io]") {
  // every curve sign combination, kappa input, rationals, both kinds of applied force, a cg, a normal_deg
  const std::string text = R"({"format": "poise-scene/1", "name": "all \"features\" é", "mass": "1/3",
    "gravity": 9.81, "cg": ["-2/7", 0.625],
    "contacts": [
      {"id": "a", "point": [0.1, "1/3"], "normal": [-3, 4], "friction": 0.4,
       "body": {"shape": "arc", "radius": 0.2, "side": "convex"}, "ground": {"shape": "arc", "radius": 1, "side": "convex"}},
      {"point": [1, 0], "normal": [0, 1],
       "body": {"shape": "arc", "radius": 1, "side": "convex"}, "ground": {"shape": "arc", "radius": 3, "side": "concave"}},
      {"point": [2, 0], "normal_deg": 100, "friction": "1/7",
       "body": {"shape": "arc", "radius": 2, "side": "concave"}, "ground": {"shape": "arc", "radius": 1, "side": "convex"}},
      {"point": [3, 0], "normal": [0, 1], "kappa_m": 0, "kappa_f": "-1/3"},
      {"point": [4, 0], "normal": [0, 1], "body": {"shape": "line"}, "ground": {"shape": "corner"}},
      {"point": [5, 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}}],
    "applied": [{"force": ["981/500", 0], "at": [0, 0.1]}, {"force": [0, -1], "at": "cg"}]})";
  auto first = read_scene_string(text, "t.json");
  const std::string written = scene_to_json(first.scene);
  auto second = read_scene_string(written, "written.json");
  CHECK(second.warnings.empty());
  CHECK(second.notes.empty());  // the rational normal is written out: nothing approximated any more
  check_same_scene(first.scene, second.scene);
  CHECK(first.scene.contacts[2].normal_from_deg);
  CHECK_FALSE(second.scene.contacts[2].normal_from_deg);
  // the writer is a fixed point after one round
  CHECK(scene_to_json(second.scene) == written);
}

namespace {

// a scene read, written and read back: the exact data of every contact are the same in both reads
struct RoundTrip {
  poise::io::SceneReadResult first, second;
  std::string written;
};
RoundTrip round_trip(const std::string& text, std::size_t contacts, const std::vector<std::string>& written_has) {
  RoundTrip rt;
  rt.first = read_scene_string(text, "t.json");
  rt.written = scene_to_json(rt.first.scene);
  for (const std::string& w : written_has) CHECK(rt.written.find(w) != std::string::npos);
  rt.second = read_scene_string(rt.written, "written.json");
  CHECK(rt.second.warnings.empty());  // "derived" is known to the reader
  REQUIRE(rt.second.scene.contacts.size() == contacts);
  for (std::size_t i = 0; i < contacts; ++i) {
    const auto& a = rt.first.scene.contacts[i];
    const auto& b = rt.second.scene.contacts[i];
    CHECK(a.point_root().x == b.point_root().x);
    CHECK(a.point_root().y == b.point_root().y);
    CHECK(a.p_root.has_value() == b.p_root.has_value());
    CHECK(a.normal_root().x == b.normal_root().x);
    CHECK(a.normal_root().y == b.normal_root().y);
    CHECK(a.n_root.has_value() == b.n_root.has_value());
    CHECK(a.p_WC == b.p_WC);
    CHECK(a.n_W == b.n_W);
    CHECK(a.mu == b.mu);
    if (a.body.is_arc()) CHECK(poise::stability::arc_sigma_root(a, a.body) == poise::stability::arc_sigma_root(b, b.body));
  }
  return rt;
}

}  // namespace

TEST_CASE("scene_to_json: algebraic points are written exactly and read back identical", "[io]") {
  // an algebraic point with a radius-form arc on an irrational |n| (its derived centre from the exact point),
  // one with an algebraic centre (σ = √5/50 in centre form), and a rational centre on an irrational |n|
  const std::string text = R"J({"format": "poise-scene/1", "contacts": [
      {"id": "a", "point": ["1/2 + 1/5*sqrt(5)", "1/3"], "normal": [1, 2], "friction": 0.5,
       "body": {"shape": "arc", "radius": 0.2, "side": "convex"}, "ground": {"shape": "line"}},
      {"id": "b", "point": ["sqrt(2)", "-sqrt(3)"], "normal": [0, 1],
       "body": {"shape": "arc", "centre": ["sqrt(2)", "-sqrt(3) + 1/50*sqrt(5)"]}, "ground": {"shape": "line"}},
      {"id": "c", "point": ["sqrt(2)", 0], "normal": [1, 1],
       "body": {"shape": "arc", "centre": ["1/4 + sqrt(2)", "1/4"]}, "ground": {"shape": "line"}}]})J";
  const RoundTrip rt = round_trip(text, 3, {"\"1/2 + 1/5*sqrt(5)\"", "\"point_decimal\""});
  for (const auto& k : rt.first.scene.contacts) CHECK(k.p_root);
  const auto& second = rt.second;
  // contact b's σ by hand: (C − P)·n/(n·n) = √5/50; contact c's: (1/4, 1/4)·(1, 1)/2 = 1/4
  CHECK(*second.scene.contacts[1].body.sigma_root == poise::geom::sqrt_root(FT(5)) / FT(50));
  CHECK(*second.scene.contacts[2].body.sigma == FT(1) / FT(4));
  CHECK(scene_to_json(second.scene) == rt.written);
}

TEST_CASE("scene_to_json: algebraic normals are written exactly and read back identical", "[io]") {
  // a unit normal in Q(√2, √3) with a radius arc (centre form σ = ρ on |n| = 1), one of n·n = 3 with an
  // algebraic point and a radius arc (σ = (ρ/3)·√3, written as an algebraic centre), and a centre-form arc
  const std::string text = R"J({"format": "poise-scene/1", "contacts": [
      {"id": "a", "point": [0, 0], "normal": ["1/3*sqrt(6)", "1/3*sqrt(3)"], "friction": 0.5,
       "body": {"shape": "arc", "radius": 0.2, "side": "convex"}, "ground": {"shape": "line"}},
      {"id": "b", "point": ["sqrt(5)", 1], "normal": [1, "sqrt(2)"],
       "body": {"shape": "arc", "radius": 0.3, "side": "convex"}, "ground": {"shape": "arc", "radius": 2, "side": "concave"}},
      {"id": "c", "point": [1, 0], "normal": ["1/3*sqrt(6)", "1/3*sqrt(3)"],
       "body": {"shape": "arc", "centre": ["1 + 1/6*sqrt(6)", "1/6*sqrt(3)"]}, "ground": {"shape": "line"}}]})J";
  const RoundTrip rt = round_trip(text, 3, {"\"1/3*sqrt(6)\"", "\"normal_decimal\""});
  for (const auto& k : rt.first.scene.contacts) CHECK(k.n_root);
  const auto& second = rt.second;
  // by hand: a's σ = ρ/|n| = 1/5; b's σ_m = (3/10)/√3 = √3/10, σ_f = 2/√3 = 2√3/3 (concave ground: ρ = +2);
  // c's σ = (C − P)·u = 1/2
  CHECK(*second.scene.contacts[0].body.sigma == FT(1) / FT(5));
  CHECK(*second.scene.contacts[1].body.sigma_root == poise::geom::sqrt_root(FT(3)) / FT(10));
  CHECK(poise::stability::arc_sigma_root(second.scene.contacts[1], second.scene.contacts[1].ground) ==
        FT(2) * poise::geom::sqrt_root(FT(3)) / FT(3));
  CHECK(*second.scene.contacts[2].body.sigma == FT(1) / FT(2));
  CHECK(scene_to_json(second.scene) == rt.written);
}

TEST_CASE("scene_to_json: a radius on an algebraic normal with a large square factor is a fixed point (fuzz finding)",
          "[io]") {
  // tests/fuzz/regressions/scene-normal-large-square-factor.json: n = (0, K√6) with K = 1333...3/3 (110
  // digits), n·n = 6K²: σ = ρ/|n| must be (ρ/(6K²))·K√6 in the normal's field, not √(6K²) on a radicand whose
  // square factor K² a factorisation would not find (then the re-read σ, from the centre, printed otherwise)
  const std::string file = std::string(POISE_SOURCE_DIR) + "/tests/fuzz/regressions/scene-normal-large-square-factor.json";
  const std::string once = scene_to_json(read_scene_file(file).scene);
  CHECK(scene_to_json(read_scene_string(once, "once.json").scene) == once);
  CHECK(once.find("*sqrt(6)\"") != std::string::npos);
}

TEST_CASE("scene_to_json: every example survives a round trip", "[io]") {
  // every scene file shipped (builders included: the derived low-level scene is what is written)
  std::vector<std::string> files;
  for (const char* dir : {"/examples", "/examples/theory", "/examples/consumer"}) {
    for (const auto& e : std::filesystem::directory_iterator(std::string(POISE_SOURCE_DIR) + dir)) {
      if (e.path().extension() == ".json") {
        files.push_back(e.path().string());
      }
    }
  }
  REQUIRE(files.size() >= 50);
  for (const std::string& f : files) {
    INFO(f);
    const Scene first = poise::io::read_scene_with_builders_file(f).read.scene;
    const std::string written = scene_to_json(first);
    auto second = read_scene_string(written, "written.json");
    CHECK(second.warnings.empty());
    check_same_scene(first, second.scene);
    CHECK(scene_to_json(second.scene) == written);
  }
}

namespace {

// random scene text in every number spelling the reader accepts; many are invalid (conforming curves, zero
// normals, ...) and are skipped by the caller
class RandomSceneText {
 public:
  explicit RandomSceneText(unsigned seed) : rng_(seed) {}

  std::string operator()() {
    std::string t = R"({"format": "poise-scene/1")";
    if (coin()) t += R"(, "mass": )" + positive();
    if (coin()) t += R"(, "gravity": )" + positive();
    if (coin()) t += R"(, "cg": [)" + number() + ", " + number() + "]";
    t += R"(, "contacts": [)";
    const int n = pick(0, 6);
    for (int i = 0; i < n; ++i) {
      t += (i ? ", " : "") + contact();
    }
    t += "]";
    if (coin()) {
      t += R"(, "applied": [{"force": [)" + number() + ", " + number() + R"(], "at": )" +
           (coin() ? std::string(R"("cg")") : "[" + number() + ", " + number() + "]") + "}]";
    }
    return t + "}";
  }

 private:
  std::mt19937 rng_;
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool coin() { return pick(0, 1) == 1; }

  // an integer, a decimal, an exponent form, a rational string, or a magnitude beyond the double range
  std::string number() {
    const int sign = coin() ? -1 : 1;
    switch (pick(0, 5)) {
      case 0:
        return std::to_string(sign * pick(0, 50));
      case 1:
        return (sign < 0 ? "-" : "") + std::to_string(pick(0, 9)) + "." + std::to_string(pick(0, 999));
      case 2:
        return (sign < 0 ? "-" : "") + std::to_string(pick(1, 99)) + "e" + std::to_string(pick(-5, 2));
      case 3:
        return "\"" + std::to_string(sign * pick(0, 99)) + "/" + std::to_string(pick(1, 99)) + "\"";
      case 4:
        return (sign < 0 ? "-" : "") + std::to_string(pick(1, 9)) + "e" + std::to_string(pick(309, 400));
      default:
        return (sign < 0 ? "-" : "") + std::to_string(pick(1, 9)) + "e-" + std::to_string(pick(309, 400));
    }
  }
  std::string positive() {
    std::string x = number();
    return x[0] == '-' ? x.substr(1) : (x.rfind("\"-", 0) == 0 ? "\"" + x.substr(2) : x);
  }
  std::string curve() {
    switch (pick(0, 2)) {
      case 0:
        return R"({"shape": "corner"})";
      case 1:
        return R"({"shape": "line"})";
      default:
        return R"({"shape": "arc", "radius": )" + positive() + R"(, "side": ")" + (coin() ? "convex" : "concave") +
               "\"}";
    }
  }
  std::string contact() {
    std::string c = R"({"point": [)" + number() + ", " + number() + "]";
    c += coin() ? R"(, "normal": [)" + number() + ", " + number() + "]" : R"(, "normal_deg": )" + number();
    if (coin()) c += R"(, "friction": )" + positive();
    if (coin()) {
      c += R"(, "kappa_m": )" + number() + R"(, "kappa_f": )" + number();
    } else {
      c += R"(, "body": )" + curve() + R"(, "ground": )" + curve();
    }
    return c + "}";
  }
};

}  // namespace

TEST_CASE("scene_to_json: random scenes survive a round trip exactly", "[io]") {
  // POISE_ROUNDTRIP_SCENES raises the count for a long run (CI: 300 texts)
  const char* env = std::getenv("POISE_ROUNDTRIP_SCENES");
  const int n = env ? std::atoi(env) : 300;
  RandomSceneText gen(20261216);
  int valid = 0;
  for (int i = 0; i < n; ++i) {
    const std::string text = gen();
    poise::io::SceneReadResult first;
    try {
      first = read_scene_string(text, "random.json");
    } catch (const poise::InputError&) {
      continue;  // an invalid random scene: the reader's business, tested elsewhere
    }
    ++valid;
    INFO(text);
    const std::string written = scene_to_json(first.scene);
    const auto second = read_scene_string(written, "random.json");
    check_same_scene(first.scene, second.scene);
    CHECK(scene_to_json(second.scene) == written);
  }
  // the generator must exercise the writer, not only the reader's errors
  CHECK(valid >= n / 5);
}

TEST_CASE("scene_to_json: numbers are exact rational strings", "[io]") {
  Scene s;
  s.name = "n";
  s.mass = FT(1) / FT(3);
  std::string t = scene_to_json(s);
  // the expected text is the spec's layout filled in by hand
  CHECK(t ==
        "{\n"
        "  \"format\": \"poise-scene/1\",\n"
        "  \"name\": \"n\",\n"
        "  \"mass\": \"1/3\",\n"
        "  \"gravity\": \"981/100\",\n"
        "  \"contacts\": [],\n"
        "  \"applied\": []\n"
        "}\n");
  s.contacts.push_back({});
  s.contacts[0].body = Curve::arc(FT(0));  // no reader produces this
  CHECK_THROWS_AS(scene_to_json(s), poise::InvalidArgument);
}

TEST_CASE("scene_to_json: a force at an irrational point (a translated scene) is refused, not rounded",
          "[io]") {
  // AppliedForce::p_root is engine-internal (translated_scene): writing its stand-in p_WP would change the
  // scene, so the writer refuses it naming the exact point
  Scene s;
  s.name = "pushed";
  poise::stability::AppliedForce a;
  a.f_W = poise::geom::Vector2(1, 0);
  a.p_WP = poise::geom::Point2(FT(14142) / FT(10000), 0);
  s.applied.push_back(a);
  CHECK_NOTHROW(scene_to_json(s));
  s.applied[0].p_root = poise::geom::RootPoint{poise::geom::sqrt_root(FT(2)), poise::geom::Root(0)};
  CHECK_THROWS_WITH(scene_to_json(s), Catch::Contains("irrational point (sqrt(2), 0)"));
  s.applied[0].at_cg = true;  // a force at the CG has no point to write
  CHECK_NOTHROW(scene_to_json(s));
}
