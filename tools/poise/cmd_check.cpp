// `poise check SCENE [--cg x,y] [--json]`: the verdict for one CG (scene-format.md "What tools must answer").
// poise-module: io
#include <iostream>

#include "poise/core/check.hpp"
#include "poise/stability/dynamic_realizability.hpp"

#include "command.hpp"
#include "cli_input.hpp"
#include "poise/io/result_json.hpp"
#include "poise/io/result_text.hpp"

namespace {

struct CheckOptions {
  std::string scene;
  std::string cg;
  std::string criterion;
  bool json = false;
  bool exact = false;
};

void run_check(const CheckOptions& o) {
  const poise::io::SceneReadResult in = poise::cli::load_scene(o.scene);
  const poise::geom::Point2 G = poise::cli::query_cg(in, o.cg, o.scene);
  const auto region = poise::stability::equilibrium_region(in.scene);
  poise::stability::StabilityVerdict sv;
  try {
    sv = poise::stability::stability_at(in.scene, region, G, poise::cli::criterion_of(o.criterion));
  } catch (const poise::InvalidArgument& e) {
    throw poise::cli::BadInput(o.scene + ": " + e.what());
  }
  if (o.json) {
    std::cout << poise::io::check_json(in, o.scene, G, region, sv).dump(2) << "\n";
    return;
  }
  std::cout << poise::io::check_text(in, G, region, sv, {o.exact});
  // a kinematic `unstable` whose lowering motions cannot start from rest: say so and point to the other one
  if (sv.criterion == poise::stability::Criterion::Kinematic && sv.stability == poise::stability::Stability::Unstable &&
      in.scene.contacts.size() <= poise::stability::max_dynamic_hint_contacts) {
    auto dyn = poise::stability::stability_at(in.scene, region, G, poise::stability::Criterion::Dynamic);
    if (dyn.stability != poise::stability::Stability::Unstable) {
      std::cout << "note: no lowering motion here can start from rest (not dynamically realizable); "
                   "`--criterion dynamic` calls it "
                << poise::stability::to_string(dyn.stability) << "\n";
    }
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
  poise::cli::add_criterion_option(cmd, o->criterion);
  cmd->callback([o] { run_check(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("check", setup_check);
