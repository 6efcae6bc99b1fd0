// `poise region SCENE [--json]`: the exact equilibrium region, the stability region and the inflection
// circles of the motion modes used.
// poise-module: io
#include <iostream>
#include <optional>

#include "poise/core/check.hpp"

#include "command.hpp"
#include "cli_input.hpp"
#include "poise/io/result_json.hpp"
#include "poise/io/result_text.hpp"
#include "poise/stability/dynamic_region.hpp"

namespace {

struct RegionOptions {
  std::string scene;
  std::string criterion;
  bool json = false;
  bool exact = false;
  bool quiet = false;
  std::string window;
  int depth = 5;
};

// the certified boxes of the dynamic region (dynamic_region.hpp), as JSON and as text
nlohmann::json rect_json(const poise::stability::CgRect& b) {
  using poise::io::exact_json;
  return {{"x_lo", exact_json(b.x_lo)}, {"y_lo", exact_json(b.y_lo)}, {"x_hi", exact_json(b.x_hi)},
          {"y_hi", exact_json(b.y_hi)}};
}

nlohmann::json dynamic_region_json(const poise::stability::DynamicRegion& r) {
  nlohmann::json j;
  j["method"] = "quadtree of exact box certificates (dual multipliers / bilinear witnesses, Bernstein coefficients)";
  j["inertia_basis"] = r.inertia_basis;
  j["window"] = rect_json(r.window);
  j["depth"] = r.depth;
  j["band_width"] = poise::io::exact_json(r.band_width);
  j["boxes_examined"] = r.boxes_examined;
  auto boxes = [](const std::vector<poise::stability::DynamicBox>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& b : v) {
      nlohmann::json e = rect_json(b.box);
      e["verdict"] = poise::stability::to_string(b.verdict);
      e["reason"] = b.reason;
      a.push_back(e);
    }
    return a;
  };
  j["stable"] = boxes(r.stable);
  j["not_stable"] = boxes(r.not_stable);
  j["undecided"] = nlohmann::json::array();
  for (const auto& b : r.undecided) {
    j["undecided"].push_back(rect_json(b));
  }
  return j;
}

std::string dynamic_region_text(const poise::stability::DynamicRegion& r) {
  using poise::geom::to_decimal_string;
  auto rect = [](const poise::stability::CgRect& b) {
    return "[" + to_decimal_string(b.x_lo) + ", " + to_decimal_string(b.x_hi) + "] x [" + to_decimal_string(b.y_lo) +
           ", " + to_decimal_string(b.y_hi) + "]";
  };
  std::string out = "dynamic region (certified boxes, " + r.inertia_basis + "): window " + rect(r.window) +
                    ", depth " + std::to_string(r.depth) + "\n";
  out += "  stable boxes: " + std::to_string(r.stable.size()) + ", not stable: " + std::to_string(r.not_stable.size()) +
         ", undecided: " + std::to_string(r.undecided.size()) + " (band of boxes of side <= " +
         to_decimal_string(r.band_width) + " m)\n";
  // the first stable boxes
  std::size_t shown = 0;
  for (const auto& b : r.stable) {
    if (shown++ == 12) {
      out += "  ... (--json lists every box)\n";
      break;
    }
    out += "  stable " + rect(b.box) + "\n";
  }
  return out;
}

void run_region(const RegionOptions& o) {
  const poise::io::SceneReadResult in = poise::cli::load_scene(o.scene);
  const auto region = poise::stability::equilibrium_region(in.scene);
  poise::stability::StabilityRegion sr;
  try {
    sr = poise::stability::stability_region(in.scene, poise::cli::criterion_of(o.criterion));
  } catch (const poise::InvalidArgument& e) {
    throw poise::cli::BadInput(o.scene + ": " + e.what());
  }
  std::optional<poise::stability::DynamicRegion> dyn;
  if (sr.criterion == poise::stability::Criterion::Dynamic) {
    const poise::stability::CgRect w = [&] {
      if (o.window.empty()) {
        return poise::stability::default_dynamic_window(in.scene);
      }
      const poise::stability::CgBox b = poise::cli::parse_box_option(o.window, "--window");
      if (!(b.x_min < b.x_max && b.y_min < b.y_max)) {
        throw poise::cli::BadInput("--window: expected xmin < xmax and ymin < ymax, found '" + o.window + "'");
      }
      return poise::stability::CgRect{b.x_min, b.y_min, b.x_max, b.y_max};
    }();
    if (o.depth < 0 || o.depth > poise::stability::max_dynamic_region_depth) {
      throw poise::cli::BadInput("--depth: expected 0 … " + std::to_string(poise::stability::max_dynamic_region_depth) +
                                 ", found " + std::to_string(o.depth));
    }
    const poise::cli::ProgressBar progress("region", !o.quiet && !o.json && o.depth >= 6);
    try {
      dyn = poise::stability::dynamic_region(in.scene, sr, w, o.depth, progress);
    } catch (const poise::InvalidArgument& e) {
      throw poise::cli::BadInput(o.scene + ": " + e.what());
    }
  }
  if (o.json) {
    nlohmann::json j = poise::io::region_json(in, o.scene, region, sr);
    if (dyn) {
      j["dynamic_region"] = dynamic_region_json(*dyn);
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << poise::io::region_text(in, o.scene, region, sr, {o.exact});
    if (dyn) {
      std::cout << dynamic_region_text(*dyn);
    }
  }
}

void setup_region(CLI::App& app) {
  auto o = std::make_shared<RegionOptions>();
  auto* cmd = app.add_subcommand("region", "exact equilibrium region and stability region of a scene (pieces with exact ends), with the inflection circles of the motion modes");
  cmd->add_option("SCENE", o->scene, "scene file (poise-scene/1 JSON)")->required();
  cmd->add_flag("--json", o->json, "print JSON: exact rationals as strings, decimals beside them");
  cmd->add_flag("--exact", o->exact, "text output: print the exact rationals after the decimals");
  poise::cli::add_criterion_option(cmd, o->criterion);
  cmd->add_option("--window", o->window,
                  "dynamic criterion: the window xmin,ymin,xmax,ymax [m] subdivided into certified boxes (default: the "
                  "contacts' bounding box enlarged by its size, at least 1 m, on every side)");
  cmd->add_option("--depth", o->depth, "dynamic criterion: quadtree depth limit, 0 … 10 (default 5)");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress bar on stderr");
  cmd->callback([o] { run_region(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("region", setup_region);
