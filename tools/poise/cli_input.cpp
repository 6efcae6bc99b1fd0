// poise-module: io
#include "cli_input.hpp"

#include <iostream>
#include <utility>
#include <vector>

#include "command.hpp"
#include "poise/geom/exact_input.hpp"

namespace poise::cli {

namespace {

void print_warnings(const io::SceneReadResult& r) {
  for (const std::string& w : r.warnings) {
    std::cerr << "poise: warning: " << w << "\n";
  }
}

}  // namespace

io::SceneReadResult load_scene(const std::string& path) {
  try {
    io::SceneReadResult r = io::read_scene_file(path);
    print_warnings(r);
    return r;
  } catch (const poise::InputError& e) {
    throw BadInput(e.what());
  }
}

io::BuiltScene load_built_scene(const std::string& path) {
  try {
    io::BuiltScene b = io::read_scene_with_builders_file(path);
    print_warnings(b.read);
    return b;
  } catch (const poise::InputError& e) {
    throw BadInput(e.what());
  }
}

geom::Point2 parse_point_option(const std::string& text, const std::string& option) {
  std::vector<std::string> parts = split_commas(text);
  if (parts.size() != 2) {
    throw BadInput(option + ": expected two numbers x,y, found '" + text + "'");
  }
  auto x = geom::parse_exact(parts[0]), y = geom::parse_exact(parts[1]);
  if (!x || !y) {
    throw BadInput(option + ": expected exact numbers (decimal or a/b) x,y, found '" + text + "'");
  }
  return geom::Point2(*x, *y);
}

stability::CgBox parse_box_option(const std::string& text, const std::string& option) {
  std::vector<std::string> parts = split_commas(text);
  if (parts.size() != 4) {
    throw BadInput(option + ": expected four numbers xmin,ymin,xmax,ymax, found '" + text + "'");
  }
  std::vector<geom::FT> v;
  for (const std::string& p : parts) {
    auto x = geom::parse_exact(p);
    if (!x) {
      throw BadInput(option + ": expected exact numbers (decimal or a/b) xmin,ymin,xmax,ymax, found '" + text + "'");
    }
    v.push_back(*x);
  }
  stability::CgBox box{v[0], v[1], v[2], v[3]};
  if (box.x_max < box.x_min || box.y_max < box.y_min) {
    throw BadInput(option + ": expected xmin <= xmax and ymin <= ymax, found '" + text + "'");
  }
  return box;
}

geom::Point2 query_cg(const io::SceneReadResult& scene, const std::string& cg_option, const std::string& file) {
  if (!cg_option.empty()) {
    return parse_point_option(cg_option, "--cg");
  }
  if (scene.scene.p_WG) {
    return *scene.scene.p_WG;
  }
  throw BadInput(file + ": cg: expected a query CG (the scene's `cg` field or --cg x,y), found missing");
}

void ProgressBar::operator()(std::size_t done, std::size_t total) const {
  if (!enabled_) {
    return;
  }
  const std::size_t width = 40;
  const std::size_t filled = total > 0 ? width * done / total : width;
  progress_line("poise " + command_ + " [" + std::string(filled, '#') + std::string(width - filled, '.') + "] " +
                    std::to_string(done) + "/" + std::to_string(total),
                done == total);
}

void add_criterion_option(CLI::App* cmd, std::string& criterion) {
  criterion = "kinematic";
  cmd->add_option("--criterion", criterion,
                  "kinematic: every admissible motion of the scene format (the thesis' criterion); dynamic: a "
                  "motion that lowers the CG at first order counts only if it can start from rest (Newton-Euler "
                  "with admissible contact forces, for the scene's `inertia` or for every positive inertia), "
                  "frictional slips included")
      ->check(CLI::IsMember({"kinematic", "dynamic"}))
      ->capture_default_str();
}


stability::Criterion criterion_of(const std::string& text) {
  return text == "dynamic" ? stability::Criterion::Dynamic : stability::Criterion::Kinematic;
}

}  // namespace poise::cli
