// Python bindings, push recovery: a poise-push/1 experiment of the biped (MuJoCo plant, poise::ctrl
// controller), as `poise push` runs it; the logged samples come back as NumPy arrays. Frame W, SI units.
#include "bindings.hpp"

#include <limits>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "poise/core/check.hpp"
#include "poise/sim/push_scenario.hpp"
#include "poise/sim/push_spec.hpp"

namespace py = pybind11;

namespace poise::python {

void bind_push(py::module_& m) {
  m.def("_push", [](const std::string& spec_text, bool is_path, const std::string& base_dir,
                    const std::string& controller) {
    sim::PushResult r;
    {
      py::gil_scoped_release nogil;
      sim::PushSpec spec = is_path ? sim::read_push_spec_file(spec_text)
                                   : sim::read_push_spec_string(spec_text, "<string>", base_dir);
      if (!controller.empty() && !ctrl::parse_controller_kind(controller, spec.scenario.controller)) {
        throw InvalidArgument("controller: expected momentum, posture_hold or capture_point, found '" + controller +
                              "'");
      }
      r = sim::run_push(spec.scenario, true, true);
    }
    py::dict d;
    d["name"] = r.name;
    d["controller"] = r.controller;
    d["stance"] = r.stance;
    d["recovered"] = r.recovered;
    d["fall_reason"] = r.fall_reason;
    d["fall_time"] = r.fall_time < 0 ? py::object(py::none()) : py::object(py::float_(r.fall_time));
    d["recovery_time"] = r.recovery_time < 0 ? py::object(py::none()) : py::object(py::float_(r.recovery_time));
    d["peak_com_excursion"] = r.peak_com_excursion;
    d["min_vzmp_margin"] = r.min_vzmp_margin;
    d["friction_violations"] = r.friction_violations;
    d["statics_left_at"] = r.statics_left_at < 0 ? py::object(py::none()) : py::object(py::float_(r.statics_left_at));
    d["statics_samples_out"] = r.statics_samples_out;
    d["impulse"] = r.impulse;
    d["mass"] = r.mass;
    d["com_height"] = r.com_height;
    d["plant_step"] = r.plant_step;
    d["final_time"] = r.final_time;
    const auto n = static_cast<Eigen::Index>(r.samples.size());
    Eigen::VectorXd t(n), margin(n);
    Eigen::MatrixXd p_WG(n, 3), v_WG(n, 3), L_W(n, 3), vzmp(n, 2), f_W(n, 3);
    Eigen::MatrixXd tau(n, n > 0 ? r.samples[0].tau.size() : 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& s = r.samples[static_cast<std::size_t>(i)];
      t(i) = s.t;
      margin(i) = s.has_vzmp ? s.margin : std::numeric_limits<double>::quiet_NaN();
      p_WG.row(i) = s.p_WG;
      v_WG.row(i) = s.v_WG;
      L_W.row(i) = s.L_W;
      vzmp.row(i) = s.vzmp;
      f_W.row(i) = s.f_contact_W;
      if (s.tau.size() == tau.cols()) tau.row(i) = s.tau;
    }
    d["t"] = t;
    d["p_WG"] = p_WG;
    d["v_WG"] = v_WG;
    d["L_W"] = L_W;
    d["vzmp"] = vzmp;
    d["vzmp_margin"] = margin;
    d["f_contact_W"] = f_W;
    d["tau"] = tau;
    return d;
  });
}

}  // namespace poise::python
