// `poise region SCENE [--json]`: the exact equilibrium region, the stability region and the inflection
// circles of the motion modes used.
// poise-module: io
#include <iostream>

#include "poise/core/check.hpp"

#include "command.hpp"
#include "cli_input.hpp"
#include "poise/io/result_json.hpp"
#include "poise/io/result_text.hpp"

namespace {

struct RegionOptions {
  std::string scene;
  bool json = false;
  bool exact = false;
};

void run_region(const RegionOptions& o) {
  const poise::io::SceneReadResult in = poise::cli::load_scene(o.scene);
  const auto region = poise::stability::equilibrium_region(in.scene);
  poise::stability::StabilityRegion sr;
  try {
    sr = poise::stability::stability_region(in.scene);
  } catch (const poise::InvalidArgument& e) {
    throw poise::cli::BadInput(o.scene + ": " + e.what());
  }
  if (o.json) {
    std::cout << poise::io::region_json(in, o.scene, region, sr).dump(2) << "\n";
  } else {
    std::cout << poise::io::region_text(in, o.scene, region, sr, {o.exact});
  }
}

void setup_region(CLI::App& app) {
  auto o = std::make_shared<RegionOptions>();
  auto* cmd = app.add_subcommand("region", "exact equilibrium region and stability region of a scene (pieces with exact ends), with the inflection circles of the motion modes");
  cmd->add_option("SCENE", o->scene, "scene file (poise-scene/1 JSON)")->required();
  cmd->add_flag("--json", o->json, "print JSON: exact rationals as strings, decimals beside them");
  cmd->add_flag("--exact", o->exact, "text output: print the exact rationals after the decimals");
  cmd->callback([o] { run_region(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("region", setup_region);
