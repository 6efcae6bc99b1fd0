// `poise region SCENE [--json]`: the exact equilibrium region (and, with the stability core, the stability
// poise-module: io
// region and the inflection circles of the motion modes used).
#include <iostream>

#include "command.hpp"
#include "report.hpp"

namespace {

struct RegionOptions {
  std::string scene;
  bool json = false;
};

void run_region(const RegionOptions& o) {
  poise::io::SceneReadResult in = poise::cli::load_scene(o.scene);
  const auto& scene = in.scene;
  auto region = poise::stability::equilibrium_region(scene);
  if (o.json) {
    nlohmann::json j;
    j["scene"] = scene.name;
    j["file"] = o.scene;
    j["weight"] = poise::cli::exact(scene.weight());
    j["equilibrium_region"] = poise::cli::region_json(region);
    j["notes"] = in.notes;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "scene: " << scene.name << " (" << o.scene << "), " << scene.contacts.size()
            << " contact(s), weight " << poise::geom::to_decimal_string(scene.weight()) << " N\n"
            << poise::cli::region_text(region) << "\n";
  for (const std::string& n : in.notes) {
    std::cout << "note: " << n << "\n";
  }
}

void setup_region(CLI::App& app) {
  auto o = std::make_shared<RegionOptions>();
  auto* cmd = app.add_subcommand("region", "exact equilibrium region of a scene (and its stability region)");
  cmd->add_option("SCENE", o->scene, "scene file (poise-scene/1 JSON)")->required();
  cmd->add_flag("--json", o->json, "print JSON: exact rationals as strings, decimals beside them");
  cmd->callback([o] { run_region(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("region", setup_region);
