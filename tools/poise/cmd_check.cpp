// `poise check SCENE [--cg x,y] [--json]`: the verdict for one CG (scene-format.md "What tools must answer").
// poise-module: io
#include <iostream>

#include "poise/core/check.hpp"

#include "command.hpp"
#include "cli_input.hpp"
#include "poise/io/result_json.hpp"
#include "poise/io/result_text.hpp"

namespace {

struct CheckOptions {
  std::string scene;
  std::string cg;
  bool json = false;
  bool exact = false;
};

void run_check(const CheckOptions& o) {
  const poise::io::SceneReadResult in = poise::cli::load_scene(o.scene);
  const poise::geom::Point2 G = poise::cli::query_cg(in, o.cg, o.scene);
  const auto region = poise::stability::equilibrium_region(in.scene);
  poise::stability::StabilityVerdict sv;
  try {
    sv = poise::stability::stability_at(in.scene, region, G);
  } catch (const poise::InvalidArgument& e) {
    throw poise::cli::BadInput(o.scene + ": " + e.what());
  }
  if (o.json) {
    std::cout << poise::io::check_json(in, o.scene, G, region, sv).dump(2) << "\n";
  } else {
    std::cout << poise::io::check_text(in, G, region, sv, {o.exact});
  }
}

void setup_check(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand("check", "equilibrium and second-order stability verdict for one CG position: stable / unstable / critical / none, the lowering motion, neutral symmetries, motion modes with inflection circles, margins");
  cmd->add_option("SCENE", o->scene, "scene file (poise-scene/1 JSON)")->required();
  cmd->add_option("--cg", o->cg, "CG position x,y in the world frame [m] (exact: 0.1 or 1/3); "
                                 "default: the scene's `cg` field");
  cmd->add_flag("--json", o->json, "print the verdict as JSON (exact rationals as strings, decimals beside them)");
  cmd->add_flag("--exact", o->exact, "text output: print the exact rationals after the decimals");
  cmd->callback([o] { run_check(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("check", setup_check);
