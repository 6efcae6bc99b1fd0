// `poise certify SCENE... --cg-box xmin,ymin,xmax,ymax [--json]`: decides exactly whether every CG in the box
// is stable in every scene (stability/certify.hpp). Exit 0 certified, 1 not certified (counterexample
// printed), 2 bad input.
// poise-module: io
#include <iostream>
#include <memory>

#include "command.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/stability/certify.hpp"
#include "report.hpp"

namespace {

using poise::geom::to_rational_string;

struct CertifyOptions {
  std::vector<std::string> scenes;
  std::string box;
  std::string criterion;
  bool json = false;
};

poise::stability::CgBox parse_box(const std::string& text) {
  std::vector<std::string> parts = poise::cli::split_commas(text);
  if (parts.size() != 4) {
    throw poise::cli::BadInput("--cg-box: expected four numbers xmin,ymin,xmax,ymax, found '" + text + "'");
  }
  std::vector<poise::geom::FT> v;
  for (const std::string& p : parts) {
    auto x = poise::geom::parse_exact(p);
    if (!x) {
      throw poise::cli::BadInput("--cg-box: expected exact numbers (decimal or a/b) xmin,ymin,xmax,ymax, found '" +
                                 text + "'");
    }
    v.push_back(*x);
  }
  poise::stability::CgBox box{v[0], v[1], v[2], v[3]};
  if (box.x_max < box.x_min || box.y_max < box.y_min) {
    throw poise::cli::BadInput("--cg-box: expected xmin <= xmax and ymin <= ymax, found '" + text + "'");
  }
  return box;
}

void run_certify(const CertifyOptions& o) {
  const poise::stability::CgBox box = parse_box(o.box);
  std::vector<poise::io::SceneReadResult> inputs;
  std::vector<poise::stability::Scene> scenes;
  for (const std::string& f : o.scenes) {
    inputs.push_back(poise::cli::load_scene(f));  // BadInput (exit 2) names the file and JSON path
    scenes.push_back(inputs.back().scene);
  }
  const poise::stability::Certificate c =
      poise::stability::certify(scenes, box, poise::cli::criterion_of(o.criterion));
  const std::string& failing_file = o.scenes[c.scene_index];

  if (o.json) {
    nlohmann::json j;
    j["certified"] = c.certified;
    j["criterion"] = o.criterion;
    j["cg_box"] = {poise::cli::exact(box.x_min), poise::cli::exact(box.y_min), poise::cli::exact(box.x_max),
                   poise::cli::exact(box.y_max)};
    j["cg_box_decimal"] = {poise::cli::decimal(box.x_min), poise::cli::decimal(box.y_min),
                           poise::cli::decimal(box.x_max), poise::cli::decimal(box.y_max)};
    j["files"] = o.scenes;
    j["explanation"] = c.explanation;
    if (!c.certified) {
      j["failing_file"] = failing_file;
      j["failing_scene"] = scenes[c.scene_index].name;
      if (c.counterexample) {
        const auto& v = *c.counterexample;
        j["counterexample"] = {{"cg", poise::cli::exact_point(v.p_WG)},
                               {"cg_decimal", poise::cli::decimal_point(v.p_WG)},
                               {"equilibrium", v.equilibrium.equilibrium},
                               {"stability", poise::stability::to_string(v.stability)},
                               {"reason", v.reason}};
      }
    }
    nlohmann::json notes = nlohmann::json::array();
    for (const auto& in : inputs) {
      for (const std::string& n : in.notes) notes.push_back(n);
    }
    j["notes"] = notes;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "cg box: [" << to_rational_string(box.x_min) << ", " << to_rational_string(box.x_max) << "] x ["
              << to_rational_string(box.y_min) << ", " << to_rational_string(box.y_max) << "] m\n";
    std::cout << (c.certified ? "certified" : "NOT certified") << ": " << c.explanation << "\n";
    if (!c.certified) {
      std::cout << "failing scene: " << failing_file << " (" << scenes[c.scene_index].name << ")\n";
      if (c.counterexample) {
        const auto& v = *c.counterexample;
        std::cout << "counterexample cg: (" << to_rational_string(v.p_WG.x()) << ", "
                  << to_rational_string(v.p_WG.y()) << ") = (" << poise::geom::to_decimal_string(v.p_WG.x())
                  << ", " << poise::geom::to_decimal_string(v.p_WG.y()) << ")\n"
                  << "stability there: " << poise::stability::to_string(v.stability) << "\nreason: " << v.reason
                  << "\n";
      }
    }
    for (const auto& in : inputs) {
      for (const std::string& n : in.notes) std::cout << "note: " << n << "\n";
    }
  }
  if (!c.certified) {
    throw poise::cli::ExitStatus{1};
  }
}

void setup_certify(CLI::App& app) {
  auto o = std::make_shared<CertifyOptions>();
  auto* cmd = app.add_subcommand(
      "certify",
      "decide exactly whether every CG in a box is stable in every scene (exit 0 certified, 1 not certified "
      "with a counterexample CG, 2 bad input)");
  cmd->add_option("SCENE", o->scenes, "one or more scene files (poise-scene/1 JSON), e.g. terrain variants; "
                                      "all must hold")
      ->required();
  cmd->add_option("--cg-box", o->box,
                  "closed CG box xmin,ymin,xmax,ymax in the world frame [m], exact numbers (0.1 or 1/3), "
                  "e.g. --cg-box -0.1,0.7,0.1,0.9")
      ->required();
  cmd->add_flag("--json", o->json, "print the certificate as JSON (exact rationals as strings)");
  poise::cli::add_criterion_option(cmd, o->criterion);
  cmd->callback([o] { run_certify(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("certify", setup_certify);
