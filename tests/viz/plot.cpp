// The region plotter: every example renders to well-formed SVG that librsvg draws, with the expected layers;
// output is byte-identical across processes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "poise/io/stance_builder.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/viz/plot.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) {
    ++n;
  }
  return n;
}

fs::path out_dir() {
  fs::path d = fs::path(POISE_BINARY_DIR) / "tests" / "viz" / "out";
  fs::create_directories(d);
  return d;
}

int run(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

// a small independent well-formedness check (XML 1.0 subset that Cairo writes): declarations, comments,
// balanced and matching tags, quoted attributes, entities in text and attributes
std::string xml_problem(const std::string& x) {
  std::vector<std::string> open;
  std::size_t i = 0;
  auto entity_ok = [&](std::size_t p) {
    std::size_t semi = x.find(';', p);
    if (semi == std::string::npos || semi - p > 10) {
      return false;
    }
    std::string e = x.substr(p + 1, semi - p - 1);
    return e == "amp" || e == "lt" || e == "gt" || e == "quot" || e == "apos" || (!e.empty() && e[0] == '#');
  };
  bool root_seen = false;
  while (i < x.size()) {
    if (x[i] != '<') {
      if (x[i] == '&' && !entity_ok(i)) {
        return "bad entity at " + std::to_string(i);
      }
      if (open.empty() && !std::isspace(static_cast<unsigned char>(x[i]))) {
        return "text outside the root at " + std::to_string(i);
      }
      ++i;
      continue;
    }
    if (x.compare(i, 4, "<!--") == 0) {
      std::size_t e = x.find("-->", i);
      if (e == std::string::npos) {
        return "unclosed comment";
      }
      i = e + 3;
      continue;
    }
    if (x.compare(i, 2, "<?") == 0) {
      std::size_t e = x.find("?>", i);
      if (e == std::string::npos) {
        return "unclosed declaration";
      }
      i = e + 2;
      continue;
    }
    bool closing = x.compare(i, 2, "</") == 0;
    std::size_t p = i + (closing ? 2 : 1), n0 = p;
    while (p < x.size() && (std::isalnum(static_cast<unsigned char>(x[p])) || x[p] == ':' || x[p] == '-' || x[p] == '_')) {
      ++p;
    }
    std::string name = x.substr(n0, p - n0);
    if (name.empty()) {
      return "tag without a name at " + std::to_string(i);
    }
    // attributes
    while (p < x.size() && x[p] != '>' && x[p] != '/') {
      if (std::isspace(static_cast<unsigned char>(x[p]))) {
        ++p;
        continue;
      }
      std::size_t eq = x.find('=', p);
      if (closing || eq == std::string::npos || eq + 1 >= x.size() || (x[eq + 1] != '"' && x[eq + 1] != '\'')) {
        return "bad attribute in <" + name + "> at " + std::to_string(p);
      }
      char q = x[eq + 1];
      std::size_t end = x.find(q, eq + 2);
      if (end == std::string::npos) {
        return "unclosed attribute value in <" + name + ">";
      }
      for (std::size_t k = eq + 2; k < end; ++k) {
        if (x[k] == '<' || (x[k] == '&' && !entity_ok(k))) {
          return "bad character in an attribute of <" + name + ">";
        }
      }
      p = end + 1;
    }
    if (p >= x.size()) {
      return "unclosed tag <" + name + ">";
    }
    bool self = x[p] == '/';
    if (self && (p + 1 >= x.size() || x[p + 1] != '>')) {
      return "bad self-closing tag <" + name + ">";
    }
    if (closing) {
      if (open.empty() || open.back() != name) {
        return "</" + name + "> does not close " + (open.empty() ? std::string("anything") : "<" + open.back() + ">");
      }
      open.pop_back();
    } else if (!self) {
      if (open.empty() && root_seen) {
        return "a second root element <" + name + ">";
      }
      root_seen = true;
      open.push_back(name);
    }
    i = p + (self ? 2 : 1);
  }
  if (!open.empty()) {
    return "unclosed <" + open.back() + ">";
  }
  return root_seen ? "" : "no root element";
}

poise::io::BuiltScene example(const std::string& name) {
  return poise::io::read_scene_with_builders_file(std::string(POISE_SOURCE_DIR) + "/examples/" + name + ".json");
}

}  // namespace


TEST_CASE("plot_scene: every example renders, is well-formed and has its layers", "[viz]") {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(POISE_SOURCE_DIR) / "examples")) {
    if (e.path().extension() == ".json") {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 10);
  for (const fs::path& f : files) {
    INFO(f.filename().string());
    poise::io::BuiltScene in = poise::io::read_scene_with_builders_file(f.string());
    const auto& scene = in.read.scene;
    poise::viz::PlotOptions o;
    o.p_WG = scene.p_WG;
    std::string svg = (out_dir() / (f.stem().string() + ".svg")).string();
    poise::viz::PlotReport r = poise::viz::plot_scene(scene, in.geometry,
                           poise::viz::analyse_for_plot(scene, o.p_WG), o, {svg, ""});
    std::string text = slurp(svg);
    // XML well-formed (our checker, and xmllint where installed) and drawable by librsvg (its own parser)
    CHECK(xml_problem(text) == "");
    if (run("command -v xmllint") == 0) {
      CHECK(run("xmllint --noout '" + svg + "'") == 0);
    }
    CHECK(run("rsvg-convert -o '" + svg + ".png' '" + svg + "'") == 0);
    CHECK(fs::file_size(svg + ".png") > 1000);
    // layers against the scene: one contact marker and one normal per contact, a cone per frictional contact
    std::size_t frictional = 0;
    for (const auto& c : scene.contacts) {
      frictional += c.is_frictionless() ? 0 : 1;
    }
    CHECK(r.count("contacts") == scene.contacts.size());
    CHECK(r.count("normals") == scene.contacts.size());
    CHECK(r.count("cones") == frictional);
    CHECK((occurrences(text, poise::viz::layer_colour_svg("cones")) > 0) == (frictional > 0));
    CHECK(occurrences(text, poise::viz::layer_colour_svg("contacts")) >= 1);
    CHECK(occurrences(text, poise::viz::layer_colour_svg("normals")) >= 1);
    // the strip is drawn exactly when the equilibrium region is not empty
    auto region = poise::stability::equilibrium_region(scene);
    bool empty = region.kind == poise::stability::EquilibriumRegion::Kind::Empty;
    CHECK(r.has("strip") == !empty);
    if (!empty && region.kind != poise::stability::EquilibriumRegion::Kind::Line) {
      CHECK(occurrences(text, poise::viz::layer_colour_svg("strip")) >= 1);
    }
    CHECK(r.has("terrain"));
    CHECK(r.has("feet"));
    CHECK(r.count("title") == 1);
    CHECK(r.count("axes") >= 4);  // ticks with labels on both axes
    if (scene.p_WG) {
      CHECK(r.count("cg") == 1);
      CHECK(occurrences(text, poise::viz::layer_colour_svg("cg:" + r.cg_verdict)) >= 1);
    }
    // every drawn element is at least one SVG path (Cairo writes one <path> per fill or stroke)
    CHECK(occurrences(text, "<path") >= r.count("contacts") + r.count("cones") + r.count("normals"));
    CHECK(r.warnings.empty());
  }
}


TEST_CASE("plot_scene: V-groove shows the four-bar's pole, inflection circle and J_g (T8)", "[viz]") {
  // statics.md T8: O = (3/2, 2), J_g = (3/2, 9/2), circle through O and the foot centres A1 = (3, 4), A2 = (3/5, 16/5)
  poise::io::BuiltScene in = example("v_groove");
  poise::viz::PlotOptions o;
  o.p_WG = in.read.scene.p_WG;
  std::string svg = (out_dir() / "v_groove_modes.svg").string();
  poise::viz::PlotReport r = poise::viz::plot_scene(in.read.scene, in.geometry,
                         poise::viz::analyse_for_plot(in.read.scene, o.p_WG), o, {svg, ""});
  CHECK(r.count("modes") >= 3);  // circle, pole, J_g
  CHECK(r.has("stability"));
  CHECK(occurrences(slurp(svg), poise::viz::layer_colour_svg("modes")) >= 1);
  // the automatic view holds the contacts, the CG and J_g
  CHECK(r.view.xmin < 0);
  CHECK(r.view.xmax > 3);
  CHECK(r.view.ymax > 4.5);
  bool jg = false;
  for (const auto& l : r.legend) {
    jg = jg || l.find("J_g") != std::string::npos;
  }
  CHECK(jg);
  CHECK(r.cg_verdict == "stable");  // y_G = 4 < 9/2
}


TEST_CASE("xml_problem: the checker itself rejects broken XML", "[viz]") {
  CHECK(xml_problem("<svg a=\"1\"><g><path d=\"M 0 0\"/></g></svg>") == "");
  CHECK(xml_problem("<svg><g></svg>") != "");
  CHECK(xml_problem("<svg a=1></svg>") != "");
  CHECK(xml_problem("<svg>a & b</svg>") != "");
  CHECK(xml_problem("<svg></svg><svg></svg>") != "");
  CHECK(xml_problem("<svg>") != "");
}


TEST_CASE("plot_scene: the view option and bad arguments", "[viz]") {
  poise::io::BuiltScene in = example("stairs");
  poise::viz::PlotOptions o;
  o.view = poise::viz::View{-1, -1, 2, 2};
  std::string svg = (out_dir() / "stairs_view.svg").string();
  poise::viz::PlotReport r = poise::viz::plot_scene(in.read.scene, in.geometry,
                         poise::viz::analyse_for_plot(in.read.scene, o.p_WG), o, {svg, ""});
  CHECK(r.view.xmin == -1);
  CHECK(r.view.ymax == 2);
  CHECK(r.width_px == 1000);
  // equal scales: height of the plot area over its width equals the view's aspect
  CHECK((r.height_px - 46 - 56) / (1000 - 70 - 300) == Approx(1.0));
  CHECK_THROWS(poise::viz::plot_scene(in.read.scene, in.geometry,
                         poise::viz::analyse_for_plot(in.read.scene, o.p_WG), o, {"", ""}));
  CHECK_THROWS(poise::viz::parse_view("0,0,1", "--view"));
  CHECK_THROWS(poise::viz::parse_view("1,0,0,1", "--view"));
  poise::viz::View v = poise::viz::parse_view("-1/2,0,2,1.5", "--view");
  CHECK(v.xmin == -0.5);
  CHECK(v.ymax == 1.5);
}


#ifdef POISE_CLI
TEST_CASE("poise plot: same input gives the same bytes in separate processes", "[viz]") {
  std::string scene = std::string(POISE_SOURCE_DIR) + "/examples/stairs.json";
  std::string a = (out_dir() / "det_a").string(), b = (out_dir() / "det_b").string();
  for (const std::string& stem : {a, b}) {
    REQUIRE(run(std::string(POISE_CLI) + " plot '" + scene + "' -o '" + stem + ".svg' --png '" + stem +
                ".png' --cg 0.5,0.8") == 0);
  }
  std::string sa = slurp(a + ".svg"), sb = slurp(b + ".svg");
  REQUIRE(sa.size() > 1000);
  CHECK(sa == sb);
  CHECK(slurp(a + ".png") == slurp(b + ".png"));
  // the demo command writes both files and prints their paths
  std::string dir = (out_dir() / "demo").string();
  REQUIRE(run(std::string(POISE_CLI) + " demo --out-dir '" + dir + "' --scene '" + scene + "'") == 0);
  CHECK(fs::file_size(dir + "/stairs.svg") > 1000);
  CHECK(fs::file_size(dir + "/stairs.png") > 1000);
  // bad input is exit status 2
  CHECK(WEXITSTATUS(std::system((std::string(POISE_CLI) + " plot /nonexistent.json -o /tmp/x.svg 2>/dev/null").c_str())) == 2);
}
#endif


TEST_CASE("plot_scene: an algebraic region end and the inflection circle of an irrational sigma", "[viz]") {
  // the disc of radius 1 on the (1, 2) slope (|n| = √5): the region is the half-line x = 0 below J_g =
  // (0, 2√5/5) and rolling's inflection circle has centre (√5/10, √5/5), radius 1/2 (by hand, §4.2 with
  // d = ρ_m: the circle on the diameter from the contact to the disc's centre)
  poise::io::BuiltScene in =
      poise::io::read_scene_with_builders_file(std::string(POISE_SOURCE_DIR) + "/tests/tools/data/disc_on_slope_sqrt5.json");
  poise::viz::PlotOptions o;
  o.p_WG = in.read.scene.p_WG;
  std::string svg = (out_dir() / "disc_on_slope_sqrt5.svg").string();
  poise::viz::PlotReport r = poise::viz::plot_scene(in.read.scene, in.geometry,
                                                    poise::viz::analyse_for_plot(in.read.scene, o.p_WG), o, {svg, ""});
  CHECK(r.warnings.empty());
  CHECK(r.has("stability"));
  bool circle = false, jg = false;
  for (const auto& l : r.legend) {
    circle = circle || l == "inflection circle";
    jg = jg || l.find("J_g") != std::string::npos;
  }
  CHECK(circle);
  CHECK(jg);
  // the automatic view holds J_g (0.894 above the contact) and the circle's top (√5/5 + 1/2 ≈ 0.947)
  CHECK(r.view.ymax > 0.95);
  CHECK(xml_problem(slurp(svg)) == "");
}


TEST_CASE("plot_scene: the ladder's dynamic region draws its undecided band in its own colour", "[viz]") {
  poise::io::BuiltScene in = example("ladder/ladder");
  const auto& scene = in.read.scene;
  poise::viz::PlotResults res = poise::viz::analyse_for_plot(scene, std::nullopt, poise::stability::Criterion::Dynamic);
  REQUIRE(res.stability);
  res.dynamic = poise::stability::dynamic_region(scene, *res.stability, poise::stability::default_dynamic_window(scene), 5);
  REQUIRE_FALSE(res.dynamic->undecided.empty());
  REQUIRE_FALSE(res.dynamic->stable.empty());
  poise::viz::PlotOptions o;
  o.criterion = poise::stability::Criterion::Dynamic;
  std::string svg = (out_dir() / "ladder_dynamic_region.svg").string();
  poise::viz::PlotReport r = poise::viz::plot_scene(scene, in.geometry, res, o, {svg, ""});
  const std::string text = slurp(svg);
  const std::string undecided = poise::viz::layer_colour_svg("undecided");
  REQUIRE_FALSE(undecided.empty());
  CHECK(undecided != poise::viz::layer_colour_svg("stability"));
  CHECK(undecided != poise::viz::layer_colour_svg("strip"));
  CHECK(occurrences(text, undecided) >= 2);  // the boxes and the legend swatch
  CHECK(std::find(r.legend.begin(), r.legend.end(), "undecided band") != r.legend.end());
  CHECK(std::find(r.legend.begin(), r.legend.end(), "certified stable boxes") != r.legend.end());
  CHECK(std::find(r.legend.begin(), r.legend.end(), "stability region (hatched)") == r.legend.end());
}
