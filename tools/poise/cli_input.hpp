#pragma once
// The CLI's input side in one place: scene loaders (bad input → BadInput, exit 2; warnings to stderr), the
// option parsers ("x,y" points, "xmin,ymin,xmax,ymax" boxes; "a:b:n" grids are viz::parse_grid_axis) and the
// progress bar of long runs (sweep, gains).

#include <cstddef>
#include <utility>
#include <string>

#include "poise/io/scene_reader.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/stability/certify.hpp"

namespace poise::cli {

/// Reads a scene; SceneError becomes BadInput, warnings go to stderr.
io::SceneReadResult load_scene(const std::string& path);

/// Reads a scene with its terrain/feet builders (the drawing geometry too); errors and warnings as load_scene.
io::BuiltScene load_built_scene(const std::string& path);

/// Parses "x,y" (exact text per component, decimal or a/b) or throws BadInput naming the option.
geom::Point2 parse_point_option(const std::string& text, const std::string& option);

/// Parses the closed box "xmin,ymin,xmax,ymax" (exact numbers, xmin <= xmax, ymin <= ymax) or throws BadInput.
stability::CgBox parse_box_option(const std::string& text, const std::string& option);

/// The CG to examine: --cg if given, else the scene's `cg`, else BadInput naming the file.
geom::Point2 query_cg(const io::SceneReadResult& scene, const std::string& cg_option, const std::string& file);

/// "\rpoise <command> [#####.....] done/total" on stderr, a newline when done == total; silent when disabled.
class ProgressBar {
 public:
  ProgressBar(std::string command, bool enabled) : command_(std::move(command)), enabled_(enabled) {}
  void operator()(std::size_t done, std::size_t total) const;

 private:
  std::string command_;
  bool enabled_;
};

}  // namespace poise::cli
