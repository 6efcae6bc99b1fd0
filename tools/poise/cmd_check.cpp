// `poise check SCENE [--cg x,y] [--json]`: the verdict for one CG (scene-format.md "What tools must answer").
// poise-module: io
#include <iostream>

#include "poise/core/check.hpp"
#include "poise/stability/dynamic_realizability.hpp"

#include "command.hpp"
#include "report.hpp"

namespace {

struct CheckOptions {
  std::string scene;
  std::string cg;
  std::string criterion;
  bool json = false;
};

// a short qualifier of the equilibrium verdict for the text output
std::string equilibrium_note(const poise::stability::EquilibriumRegion& region,
                             const poise::stability::EquilibriumVerdict& v) {
  if (!v.equilibrium) {
    return "";
  }
  std::string note;
  if (v.on_boundary && region.kind != poise::stability::EquilibriumRegion::Kind::Line) {
    note += " (on the boundary of the equilibrium region)";
  }
  if (v.friction_saturated) {
    note += " (needs a contact force on a friction-cone edge)";
  }
  return note;
}


void run_check(const CheckOptions& o) {
  poise::io::SceneReadResult in = poise::cli::load_scene(o.scene);
  const auto& scene = in.scene;
  poise::geom::Point2 G = poise::cli::query_cg(in, o.cg, o.scene);
  auto region = poise::stability::equilibrium_region(scene);
  poise::stability::StabilityVerdict sv;
  try {
    sv = poise::stability::stability_at(scene, region, G, poise::cli::criterion_of(o.criterion));
  } catch (const poise::InvalidArgument& e) {
    throw poise::cli::BadInput(o.scene + ": " + e.what());
  }
  // a kinematic `unstable` whose lowering motions cannot start from rest: say so and point to the other one
  std::string hint;
  if (sv.criterion == poise::stability::Criterion::Kinematic && sv.stability == poise::stability::Stability::Unstable &&
      scene.contacts.size() <= poise::stability::max_dynamic_contacts) {
    auto dyn = poise::stability::stability_at(scene, region, G, poise::stability::Criterion::Dynamic);
    if (dyn.stability != poise::stability::Stability::Unstable) {
      hint = "note: no lowering motion here can start from rest (not dynamically realizable); "
             "`--criterion dynamic` calls it " + poise::stability::to_string(dyn.stability);
    }
  }
  const auto& v = sv.equilibrium;
  if (o.json) {
    nlohmann::json j;
    j["scene"] = scene.name;
    j["file"] = o.scene;
    j["cg"] = poise::cli::exact_point(G);
    j["cg_decimal"] = poise::cli::decimal_point(G);
    j["equilibrium"] = v.equilibrium;
    poise::cli::add_verdict_json(j, scene, sv);
    j["equilibrium_reason"] = v.reason;
    j["on_boundary"] = v.on_boundary;
    j["friction_saturated"] = v.friction_saturated;
    if (v.equilibrium) {
      j["contacts"] = poise::cli::witness_json(scene, v);
    }
    j["equilibrium_region"] = poise::cli::region_json(region);
    j["notes"] = in.notes;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "scene: " << scene.name << "\ncg: (" << poise::geom::to_rational_string(G.x()) << ", "
            << poise::geom::to_rational_string(G.y()) << ")\nequilibrium: " << (v.equilibrium ? "yes" : "no")
            << equilibrium_note(region, v) << "\n" << poise::cli::verdict_text(scene, sv) << "\n";
  if (!hint.empty()) {
    std::cout << hint << "\n";
  }
  if (v.equilibrium) {
    for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
      std::cout << "  " << scene.contacts[i].id << ": " << (v.active[i] ? "active" : "unloaded")
                << ", force (" << poise::geom::to_rational_string(v.f_W[i].x()) << ", "
                << poise::geom::to_rational_string(v.f_W[i].y())
                << ") N, nu = " << poise::stability::nu_text(v.nu_squared[i]) << "\n";
    }
  }
  std::cout << poise::cli::region_text(region) << "\n";
  for (const std::string& n : in.notes) {
    std::cout << "note: " << n << "\n";
  }
}

void setup_check(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand("check", "equilibrium and second-order stability verdict for one CG position: stable / unstable / critical / none, the lowering motion, neutral symmetries, motion modes with inflection circles, margins");
  cmd->add_option("SCENE", o->scene, "scene file (poise-scene/1 JSON)")->required();
  cmd->add_option("--cg", o->cg, "CG position x,y in the world frame [m] (exact: 0.1 or 1/3); "
                                 "default: the scene's `cg` field");
  cmd->add_flag("--json", o->json, "print the verdict as JSON (exact rationals as strings)");
  poise::cli::add_criterion_option(cmd, o->criterion);
  cmd->callback([o] { run_check(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("check", setup_check);
