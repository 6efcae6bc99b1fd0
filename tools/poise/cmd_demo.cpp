// `poise demo [--out-dir DIR]`: the region plotter on the bundled stairs example; prints the figure's paths.
// poise-module: io
// poise-module: viz
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_input.hpp"
#include "command.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/viz/plot.hpp"

namespace {

struct DemoOptions {
  std::string out_dir = "build/demo";
  std::string scene;
};

void run_demo(const DemoOptions& o) {
  // run from the source tree (./build.sh demo does)
  std::string scene = o.scene.empty() ? "examples/stairs.json" : o.scene;
  const poise::io::BuiltScene in = poise::cli::load_built_scene(scene);
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    throw poise::cli::BadInput("--out-dir: cannot create " + o.out_dir + ": " + ec.message());
  }
  std::string stem = std::filesystem::path(scene).stem().string();
  std::string svg = o.out_dir + "/" + stem + ".svg", png = o.out_dir + "/" + stem + ".png";
  poise::viz::PlotOptions po;
  po.p_WG = in.read.scene.p_WG;
  poise::viz::plot_scene(in.read.scene, in.geometry, po, {svg, png});
  std::cout << svg << "\n" << png << "\n";
}

void setup_demo(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  auto* cmd = app.add_subcommand("demo", "draw the bundled stairs example (SVG + PNG) and print the paths");
  cmd->add_option("--out-dir", o->out_dir, "directory for the figures")->capture_default_str();
  cmd->add_option("--scene", o->scene, "scene to draw instead of examples/stairs.json (relative to the working directory)");
  cmd->callback([o] { run_demo(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("demo", setup_demo);
