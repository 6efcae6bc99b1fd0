// `poise certify SCENE... --cg-box xmin,ymin,xmax,ymax [--json]`: decides exactly whether every CG in the box
// is stable in every scene (stability/certify.hpp). Exit 0 certified, 1 not certified (counterexample
// printed), 2 bad input.
// poise-module: io
#include <iostream>
#include <memory>

#include "command.hpp"
#include "poise/stability/certify.hpp"
#include "cli_input.hpp"
#include "poise/io/result_json.hpp"
#include "poise/io/result_text.hpp"

namespace {

struct CertifyOptions {
  std::vector<std::string> scenes;
  std::string box;
  std::string criterion;
  bool json = false;
  bool exact = false;
};

void run_certify(const CertifyOptions& o) {
  const poise::stability::CgBox box = poise::cli::parse_box_option(o.box, "--cg-box");
  std::vector<poise::io::SceneReadResult> inputs;
  std::vector<poise::stability::Scene> scenes;
  for (const std::string& f : o.scenes) {
    inputs.push_back(poise::cli::load_scene(f));  // BadInput (exit 2) names the file and JSON path
    scenes.push_back(inputs.back().scene);
  }
  const poise::stability::Criterion criterion = poise::cli::criterion_of(o.criterion);
  const poise::stability::Certificate c = poise::stability::certify(scenes, box, criterion);
  if (o.json) {
    std::cout << poise::io::certificate_json(inputs, o.scenes, box, c, criterion).dump(2) << "\n";
  } else {
    std::cout << poise::io::certificate_text(inputs, o.scenes, box, c, {o.exact});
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
  cmd->add_flag("--json", o->json, "print the certificate as JSON (exact rationals as strings, decimals beside them)");
  cmd->add_flag("--exact", o->exact, "text output: print the exact rationals after the decimals");
  poise::cli::add_criterion_option(cmd, o->criterion);
  cmd->callback([o] { run_certify(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("certify", setup_certify);
