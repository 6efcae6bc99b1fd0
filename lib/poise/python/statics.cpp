// Python bindings, statics half: scenes (file, text), the CLI's JSON results (exact rationals as strings,
// turned into fractions.Fraction by poise/__init__.py) and the NumPy CG classifier. Every computation runs
// with the GIL released under one lock: CGAL's lazy numbers are not thread-safe, so two Python threads never
// touch them at once. Frame W, metres, newtons.
#include "bindings.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "poise/core/check.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/io/result_json.hpp"
#include "poise/io/scene_writer.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/stability/analysis.hpp"
#include "poise/stability/certify.hpp"

namespace py = pybind11;

namespace poise::python {

std::mutex& engine_mutex() {
  static std::mutex m;
  return m;
}

namespace {

/// A scene as read (contacts given and derived, builder geometry, warnings, notes), with its analysis
/// computed on first use.
struct PyScene {
  io::BuiltScene built;
  std::string source;  // the file name, or the source name given with the text
  std::optional<stability::EquilibriumRegion> equilibrium;
  std::shared_ptr<const stability::SceneAnalysis> analysis;

  // both called with engine_mutex() held
  const stability::EquilibriumRegion& equilibrium_region() {
    if (!equilibrium) {
      equilibrium = stability::equilibrium_region(built.read.scene);
    }
    return *equilibrium;
  }
  const stability::SceneAnalysis& analysed() {
    if (!analysis) {
      analysis = std::make_shared<const stability::SceneAnalysis>(stability::analyse(built.read.scene));
    }
    return *analysis;
  }
};

geom::FT exact_arg(const std::string& text, const char* what) {
  auto x = geom::parse_exact(text);
  if (!x) {
    throw InvalidArgument(std::string(what) + ": expected an exact number (decimal or a/b), found '" + text + "'");
  }
  return *x;
}

std::string dump(const nlohmann::json& j) { return j.dump(); }

/// Verdict codes of the NumPy classifier (poise.Verdict in Python).
std::int8_t code(stability::Stability s) {
  switch (s) {
    case stability::Stability::None: return 0;
    case stability::Stability::Unstable: return 1;
    case stability::Stability::Critical: return 2;
    case stability::Stability::Stable: return 3;
  }
  return 0;
}

}  // namespace

void bind_statics(py::module_& m) {
  py::class_<PyScene, std::shared_ptr<PyScene>>(m, "_Scene")
      .def_property_readonly("name", [](const PyScene& s) { return s.built.read.scene.name; })
      .def_property_readonly("source", [](const PyScene& s) { return s.source; })
      .def_property_readonly("warnings", [](const PyScene& s) { return s.built.read.warnings; })
      .def_property_readonly("notes", [](const PyScene& s) { return s.built.read.notes; })
      .def_property_readonly("num_contacts", [](const PyScene& s) { return s.built.read.scene.contacts.size(); })
      .def("low_level_json",
           [](PyScene& s) {
             py::gil_scoped_release nogil;
             std::lock_guard<std::mutex> lock(engine_mutex());
             return io::scene_to_json(s.built.read.scene);
           })
      .def("equilibrium_region_json",
           [](PyScene& s) {
             py::gil_scoped_release nogil;
             std::lock_guard<std::mutex> lock(engine_mutex());
             return dump(io::equilibrium_region_json(s.equilibrium_region()));
           })
      .def("region_json",
           [](PyScene& s) {
             py::gil_scoped_release nogil;
             std::lock_guard<std::mutex> lock(engine_mutex());
             const auto& a = s.analysed();
             return dump(io::region_json(s.built.read, s.source, a.region.equilibrium, a.region));
           })
      .def("has_cg", [](const PyScene& s) { return s.built.read.scene.p_WG.has_value(); })
      .def("check_json",
           [](PyScene& s, std::optional<std::string> x, std::optional<std::string> y) {
             py::gil_scoped_release nogil;
             std::lock_guard<std::mutex> lock(engine_mutex());
             geom::Point2 G;
             if (x && y) {
               G = geom::Point2(exact_arg(*x, "cg[0]"), exact_arg(*y, "cg[1]"));
             } else if (s.built.read.scene.p_WG) {
               G = *s.built.read.scene.p_WG;
             } else {
               throw InvalidArgument(s.source + ": cg: expected a query CG (the scene's `cg` field or the cg "
                                                "argument), found missing");
             }
             const auto& region = s.equilibrium_region();
             const auto v = stability::stability_at(s.built.read.scene, region, G);
             return dump(io::check_json(s.built.read, s.source, G, region, v));
           })
      .def("classify",
           [](PyScene& s, py::array_t<double, py::array::c_style | py::array::forcecast> cgs) {
             if (cgs.ndim() != 2 || cgs.shape(1) != 2) {
               throw py::value_error("cgs: expected an array of shape (N, 2) of CG positions x, y [m, W], found ndim " +
                                     std::to_string(cgs.ndim()) +
                                     (cgs.ndim() == 2 ? ", shape[1] " + std::to_string(cgs.shape(1)) : ""));
             }
             const py::ssize_t n = cgs.shape(0);
             py::array_t<std::int8_t> out(n);
             const double* in = cgs.data();
             std::int8_t* res = out.mutable_data();
             {
               py::gil_scoped_release nogil;
               for (py::ssize_t i = 0; i < 2 * n; ++i) {
                 if (!std::isfinite(in[i])) {
                   throw InvalidArgument("cgs[" + std::to_string(i / 2) + "][" + std::to_string(i % 2) +
                                         "]: expected a finite number, found " + std::to_string(in[i]));
                 }
               }
               std::lock_guard<std::mutex> lock(engine_mutex());
               const stability::SceneAnalysis& a = s.analysed();
               for (py::ssize_t i = 0; i < n; ++i) {
                 // a double is the exact rational it holds: FT(double) is exact
                 const geom::Point2 G{geom::FT{in[2 * i]}, geom::FT{in[2 * i + 1]}};
                 res[i] = code(a.classify(G));
               }
             }
             return out;
           })
      .def("classify_exact",
           [](PyScene& s, const std::string& x, const std::string& y) {
             py::gil_scoped_release nogil;
             std::lock_guard<std::mutex> lock(engine_mutex());
             const geom::Point2 G(exact_arg(x, "cg[0]"), exact_arg(y, "cg[1]"));
             return code(s.analysed().classify(G));
           });

  m.def("_read_scene_file", [](const std::string& path) {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(engine_mutex());
    auto s = std::make_shared<PyScene>();
    s->built = io::read_scene_with_builders_file(path);
    s->source = path;
    return s;
  });
  m.def("_read_scene_string", [](const std::string& text, const std::string& source) {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(engine_mutex());
    auto s = std::make_shared<PyScene>();
    s->built = io::read_scene_with_builders_string(text, source);
    s->source = source;
    return s;
  });
  m.def("_certify_json", [](const std::vector<std::shared_ptr<PyScene>>& scenes, const std::vector<std::string>& box) {
    if (scenes.empty()) {
      throw InvalidArgument("scenes: expected at least one scene, found none");
    }
    if (box.size() != 4) {
      throw py::value_error("box: expected four numbers (x_min, y_min, x_max, y_max), found " +
                            std::to_string(box.size()));
    }
    for (const auto& s : scenes) {
      if (!s) throw py::value_error("scenes: expected poise.Scene objects, found None");
    }
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(engine_mutex());
    stability::CgBox b{exact_arg(box[0], "box[0]"), exact_arg(box[1], "box[1]"), exact_arg(box[2], "box[2]"),
                       exact_arg(box[3], "box[3]")};
    if (b.x_max < b.x_min || b.y_max < b.y_min) {
      throw InvalidArgument("box: expected x_min <= x_max and y_min <= y_max, found (" + box[0] + ", " + box[1] +
                            ", " + box[2] + ", " + box[3] + ")");
    }
    std::vector<io::SceneReadResult> reads;
    std::vector<stability::Scene> list;
    std::vector<std::string> files;
    for (const auto& s : scenes) {
      reads.push_back(s->built.read);
      list.push_back(s->built.read.scene);
      files.push_back(s->source);
    }
    const stability::Certificate c = stability::certify(list, b);
    return dump(io::certificate_json(reads, files, b, c));
  });
  // C++ baselines of bench/python (the same library calls as check_json/classify, timed inside C++)
  m.def("_cpp_check_seconds", [](PyScene& s, const std::string& x, const std::string& y, int n) {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(engine_mutex());
    const geom::Point2 G(exact_arg(x, "cg[0]"), exact_arg(y, "cg[1]"));
    const auto& region = s.equilibrium_region();
    std::size_t bytes = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      const auto v = stability::stability_at(s.built.read.scene, region, G);
      bytes += io::check_json(s.built.read, s.source, G, region, v).dump().size();
    }
    const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
    return bytes > 0 ? dt.count() : -1.0;
  });
  m.def("_cpp_classify_seconds", [](PyScene& s, py::array_t<double, py::array::c_style | py::array::forcecast> cgs) {
    const py::ssize_t n = cgs.shape(0);
    const double* in = cgs.data();
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(engine_mutex());
    const stability::SceneAnalysis& a = s.analysed();
    std::vector<stability::Stability> out(static_cast<std::size_t>(n));
    const auto t0 = std::chrono::steady_clock::now();
    for (py::ssize_t i = 0; i < n; ++i) {
      out[static_cast<std::size_t>(i)] = a.classify(geom::Point2{geom::FT{in[2 * i]}, geom::FT{in[2 * i + 1]}});
    }
    const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
    return dt.count();
  });
  m.def("_parse_exact", [](const std::string& text) -> std::optional<std::string> {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(engine_mutex());
    auto x = geom::parse_exact(text);
    if (!x) return std::nullopt;
    return geom::to_rational_string(*x);
  });
}

}  // namespace poise::python
