// `poise region SCENE [--json]`: the exact equilibrium region, the stability region and the inflection
// circles of the motion modes used.
// poise-module: io
#include <iostream>

#include "poise/core/check.hpp"

#include "command.hpp"
#include "report.hpp"

namespace {

struct RegionOptions {
  std::string scene;
  std::string criterion;
  bool json = false;
};

void run_region(const RegionOptions& o) {
  poise::io::SceneReadResult in = poise::cli::load_scene(o.scene);
  const auto& scene = in.scene;
  auto region = poise::stability::equilibrium_region(scene);
  poise::stability::StabilityRegion sr;
  try {
    sr = poise::stability::stability_region(scene, poise::cli::criterion_of(o.criterion));
  } catch (const poise::InvalidArgument& e) {
    throw poise::cli::BadInput(o.scene + ": " + e.what());
  }
  if (o.json) {
    nlohmann::json j;
    j["scene"] = scene.name;
    j["file"] = o.scene;
    j["weight"] = poise::cli::exact(scene.weight());
    j["criterion"] = poise::stability::to_string(sr.criterion);
    j["equilibrium_region"] = poise::cli::region_json(region);
    j["stability_region"] = poise::cli::stability_region_json(scene, sr);
    j["notes"] = in.notes;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "scene: " << scene.name << " (" << o.scene << "), " << scene.contacts.size()
            << " contact(s), weight " << poise::geom::to_decimal_string(scene.weight()) << " N, criterion "
            << poise::stability::to_string(sr.criterion) << "\n"
            << poise::cli::region_text(region) << "\n"
            << poise::cli::stability_region_text(scene, sr) << "\n";
  for (const std::string& n : in.notes) {
    std::cout << "note: " << n << "\n";
  }
}

void setup_region(CLI::App& app) {
  auto o = std::make_shared<RegionOptions>();
  auto* cmd = app.add_subcommand("region", "exact equilibrium region and stability region of a scene (pieces with exact ends), with the inflection circles of the motion modes");
  cmd->add_option("SCENE", o->scene, "scene file (poise-scene/1 JSON)")->required();
  cmd->add_flag("--json", o->json, "print JSON: exact rationals as strings, decimals beside them");
  poise::cli::add_criterion_option(cmd, o->criterion);
  cmd->callback([o] { run_region(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("region", setup_region);
