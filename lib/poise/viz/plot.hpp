#pragma once
// The stance plotter: a picture of the stance (terrain, feet, contacts with ids, normals, friction cones) with
// the exact equilibrium strip, the stability region and the motion modes (pole O, inflection circle, J_g) on
// it, the CG coloured by its verdict, and optionally a CG sweep map underneath. Cairo, SVG or PNG, axes in
// metres. Doubles only from here on: every exact value passes through geom::to_double.
//
// Output is deterministic: the same input gives the same bytes (drawing order is fixed, no clocks, no
// randomness; the page renumbers Cairo's SVG ids).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "poise/io/stance_builder.hpp"
#include "poise/stability/dynamic_region.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/scene.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/stability_region.hpp"
#include "poise/viz/sweep.hpp"
#include "poise/viz/view.hpp"

namespace poise::viz {

/// What the figure shows, computed by the caller: the plotter draws results, it does not analyse.
struct PlotResults {
  stability::EquilibriumRegion equilibrium;
  /// The stability region; absent when it could not be computed (`stability_missing` says why, and the
  /// report carries it as a warning): the equilibrium picture is still drawn.
  std::optional<stability::StabilityRegion> stability;
  std::string stability_missing;
  /// The verdict at PlotOptions::p_WG (required when a CG is marked).
  std::optional<stability::StabilityVerdict> cg;
  /// Dynamic criterion: the certified boxes (drawn instead of the sampled bands).
  std::optional<stability::DynamicRegion> dynamic;
};

/// The analysis plot_scene shows: the equilibrium region, the stability region (an InvalidArgument from it is
/// kept in `stability_missing`) and the verdict at p_WG when given. Callers that already have these (a sweep,
/// a SceneAnalysis) fill PlotResults themselves.
PlotResults analyse_for_plot(const stability::Scene& scene, const std::optional<geom::Point2>& p_WG,
                             stability::Criterion criterion = stability::Criterion::Kinematic);

/// What to draw besides the scene itself.
struct PlotOptions {
  std::optional<View> view;              ///< world window [m]; default: automatic (contacts, CG, poles, J_g)
  std::optional<geom::Point2> p_WG;      ///< the CG to mark and classify, in W [m]; default: none
  std::string title;                     ///< default: the scene name
  const SweepResult* sweep = nullptr;    ///< a CG map to draw under the stance (not owned)
  double width_px = 1000;                ///< page width [px] (SVG user units / PNG pixels)
  stability::Criterion criterion = stability::Criterion::Kinematic;  ///< of the region and the CG's verdict
};

/// One drawn layer and how many elements (paths, markers, labels) it holds.
struct PlotLayer {
  std::string name;
  std::size_t elements = 0;
};

/// What was drawn: the view used, the page size and the layers in drawing order.
struct PlotReport {
  View view;
  double width_px = 0, height_px = 0;
  std::vector<PlotLayer> layers;
  std::vector<std::string> legend;  ///< legend entries, top to bottom
  std::string cg_verdict;           ///< the CG's class ("stable", ..., "equilibrium") when a CG was given
  std::vector<std::string> warnings;  ///< e.g. why the stability region could not be computed
  /// Elements in the layer `name` (0 when absent).
  std::size_t count(const std::string& name) const;
  bool has(const std::string& name) const { return count(name) > 0; }
};

/// Output files; an empty path is not written.
struct PlotFiles {
  std::string svg;
  std::string png;
};

/// The SVG colour text ("rgb(55%,75%,95%)", as Cairo writes it) that identifies a layer's main paint, for
/// structure checks of the SVG: "strip", "stability", "terrain", "feet", "cones", "normals", "applied",
/// "contacts", "modes", "undecided" (the dynamic criterion's undecided boxes), and "cg:<class>" for the CG
/// marker of each class; "" for other names.
std::string layer_colour_svg(const std::string& layer);

/// Draws the scene (with its builder geometry, possibly empty) and `results` to the SVG and/or PNG files.
/// Layers: "sweep", "grid", "strip", "stability", "terrain", "feet", "body", "cones", "normals", "applied",
/// "contacts", "modes", "cg", "axes", "legend", "title".
/// \throws poise::InvalidArgument when no file is asked for, a file cannot be written, or a CG is marked
///         without its verdict.
PlotReport plot_scene(const stability::Scene& scene, const io::StanceGeometry& geometry, const PlotResults& results,
                      const PlotOptions& options, const PlotFiles& files);

}  // namespace poise::viz
