// `poise plot SCENE -o FIG.svg [--png FIG.png] [--cg x,y] [--view xmin,ymin,xmax,ymax]`: the stance with its
// equilibrium strip, stability region, motion modes and the CG coloured by its verdict.
// poise-module: io
// poise-module: viz
#include <iostream>
#include <memory>

#include "command.hpp"
#include "poise/core/check.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/viz/plot.hpp"
#include "cli_input.hpp"

namespace {

struct PlotCliOptions {
  std::string scene, svg, png, cg, view, title, criterion;
  double width = 1000;
};

void run_plot(const PlotCliOptions& o) {
  poise::io::BuiltScene in = poise::cli::load_built_scene(o.scene);
  poise::viz::PlotOptions po;
  po.width_px = o.width;
  po.title = o.title;
  po.criterion = poise::cli::criterion_of(o.criterion);
  if (!o.cg.empty()) {
    po.p_WG = poise::cli::parse_point_option(o.cg, "--cg");
  } else if (in.read.scene.p_WG) {
    po.p_WG = in.read.scene.p_WG;
  }
  if (!o.view.empty()) {
    po.view = poise::viz::parse_view(o.view, "--view");
  }
  poise::viz::PlotResults results = poise::viz::analyse_for_plot(in.read.scene, po.p_WG, po.criterion);
  if (results.stability && po.criterion == poise::stability::Criterion::Dynamic) {
    // the certified boxes of the dynamic region (depth 5 over the default window), drawn instead of the bands
    try {
      results.dynamic = poise::stability::dynamic_region(in.read.scene, *results.stability,
                                                         poise::stability::default_dynamic_window(in.read.scene), 5);
    } catch (const poise::InvalidArgument& e) {
      throw poise::cli::BadInput(o.scene + ": " + e.what());
    }
  }
  poise::viz::PlotReport r = poise::viz::plot_scene(in.read.scene, in.geometry, results, po, {o.svg, o.png});
  for (const std::string& w : r.warnings) {
    std::cerr << "poise: warning: " << w << "\n";
  }
  std::cout << o.svg << "\n";
  if (!o.png.empty()) {
    std::cout << o.png << "\n";
  }
  std::cerr << "poise plot: view " << r.view.xmin << "," << r.view.ymin << "," << r.view.xmax << "," << r.view.ymax
            << " m";
  if (!r.cg_verdict.empty()) {
    std::cerr << ", CG " << r.cg_verdict;
  }
  std::cerr << "\n";
}

void setup_plot(CLI::App& app) {
  auto o = std::make_shared<PlotCliOptions>();
  auto* cmd = app.add_subcommand(
      "plot", "draw the stance with its equilibrium and stability regions (SVG, optionally PNG)");
  cmd->add_option("SCENE", o->scene, "scene file (poise-scene/1 JSON; contacts and/or terrain + feet)")->required();
  cmd->add_option("-o,--output", o->svg, "SVG file to write")->required();
  cmd->add_option("--png", o->png, "also write this PNG file (same picture)");
  cmd->add_option("--cg", o->cg, "CG x,y [m] to mark and classify (exact: 0.1 or 1/3); default: the scene's cg");
  cmd->add_option("--view", o->view,
                  "world window xmin,ymin,xmax,ymax [m]; default: contacts, CG, poles and J_g with a margin");
  cmd->add_option("--title", o->title, "figure title; default: the scene name");
  poise::cli::add_criterion_option(cmd, o->criterion);
  cmd->add_option("--width", o->width, "page width in pixels (400..8000)")->capture_default_str();
  cmd->callback([o] { run_plot(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("plot", setup_plot);
