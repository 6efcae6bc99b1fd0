// `poise sweep SCENE --x a:b:n --y c:d:m -o MAP.svg [--csv MAP.csv]`: classifies a grid of CG positions
// (stable / critical / unstable / none), in parallel, and draws the map under the stance picture.
// poise-module: io
// poise-module: viz
#include <fstream>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "command.hpp"
#include "poise/core/check.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/viz/plot.hpp"
#include "poise/viz/sweep.hpp"
#include "cli_input.hpp"

namespace {

struct SweepOptions {
  std::string scene, x, y, svg, png, csv, view, cg;
  unsigned threads = 0;
  bool quiet = false;
};

void run_sweep(const SweepOptions& o) {
  poise::io::BuiltScene in = poise::cli::load_built_scene(o.scene);
  poise::viz::GridAxis gx = poise::viz::parse_grid_axis(o.x, "--x");
  poise::viz::GridAxis gy = poise::viz::parse_grid_axis(o.y, "--y");
  std::size_t total = gx.n * gy.n;
  // a progress bar for runs long enough to need one
  const poise::cli::ProgressBar progress("sweep", !o.quiet && total >= 2000);
  poise::viz::SweepResult r = poise::viz::sweep_cg(in.read.scene, gx, gy, o.threads, progress);
  if (!o.csv.empty()) {
    std::ofstream f(o.csv, std::ios::binary);
    f << "x,y,class\n";
    for (std::size_t j = 0; j < gy.n; ++j) {
      for (std::size_t i = 0; i < gx.n; ++i) {
        f << poise::geom::to_rational_string(gx.at(i)) << "," << poise::geom::to_rational_string(gy.at(j)) << ","
          << poise::viz::to_string(r.at(i, j)) << "\n";
      }
    }
    if (!f) {
      throw poise::cli::BadInput("--csv: cannot write " + o.csv);
    }
  }
  poise::viz::PlotOptions po;
  po.sweep = &r;
  if (!o.view.empty()) {
    po.view = poise::viz::parse_view(o.view, "--view");
  } else {
    // the grid plus a small margin
    double x0 = poise::geom::to_double(gx.a), x1 = poise::geom::to_double(gx.b);
    double y0 = poise::geom::to_double(gy.a), y1 = poise::geom::to_double(gy.b);
    double mx = 0.05 * (x1 - x0 > 0 ? x1 - x0 : 1), my = 0.05 * (y1 - y0 > 0 ? y1 - y0 : 1);
    po.view = poise::viz::View{x0 - mx, y0 - my, x1 + mx, y1 + my};
  }
  if (!o.cg.empty()) {
    po.p_WG = poise::cli::parse_point_option(o.cg, "--cg");
  }
  po.title = in.read.scene.name + " — CG map";
  poise::viz::plot_scene(in.read.scene, in.geometry, po, {o.svg, o.png});
  std::cout << o.svg << "\n";
  for (auto c : {poise::viz::CgClass::Stable, poise::viz::CgClass::Critical, poise::viz::CgClass::Unstable,
                 poise::viz::CgClass::None, poise::viz::CgClass::Equilibrium}) {
    if (r.count(c) || c != poise::viz::CgClass::Equilibrium) {
      std::cout << poise::viz::to_string(c) << ": " << r.count(c) << "\n";
    }
  }
}

void setup_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand("sweep", "classify a grid of CG positions and draw the map under the stance");
  cmd->add_option("SCENE", o->scene, "scene file (poise-scene/1 JSON; contacts and/or terrain + feet)")->required();
  cmd->add_option("--x", o->x, "x samples a:b:n [m] (n exact points from a to b)")->required();
  cmd->add_option("--y", o->y, "y samples c:d:m [m]")->required();
  cmd->add_option("-o,--output", o->svg, "SVG map to write")->required();
  cmd->add_option("--png", o->png, "also write the map as PNG");
  cmd->add_option("--csv", o->csv, "write x,y,class per grid point (exact rationals)");
  cmd->add_option("--view", o->view, "world window xmin,ymin,xmax,ymax [m]; default: the grid");
  cmd->add_option("--cg", o->cg, "also mark this CG x,y [m]");
  cmd->add_option("-j,--threads", o->threads, "worker threads (0: one per core)")->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "no progress bar on stderr");
  cmd->callback([o] { run_sweep(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("sweep", setup_sweep);
