// Python bindings, dynamics half: the DeNOC model (URDF / JSON DH), inverse dynamics with the joint-axis
// reaction forces (JARF), forward dynamics, the generalized inertia matrix, and the walkers (walk, limit
// cycle). Arrays are NumPy float64; frames and units as in lib/poise/dyn and lib/poise/gait (W, SI).
#include "bindings.hpp"

#include <cmath>
#include <complex>
#include <tuple>
#include <string>
#include <vector>

#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "poise/core/check.hpp"
#include "poise/dyn/forward_dynamics.hpp"
#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"
#include "poise/gait/limit_cycle.hpp"
#include "poise/gait/walker_spec.hpp"

namespace py = pybind11;

namespace poise::python {

namespace {

void check_size(const Eigen::VectorXd& v, const dyn::Model& m, const char* what) {
  if (v.size() != m.nv()) {
    throw InvalidArgument(std::string(what) + ": expected " + std::to_string(m.nv()) + " values (model nv), found " +
                          std::to_string(v.size()));
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      throw InvalidArgument(std::string(what) + "[" + std::to_string(i) + "]: expected a finite number, found " +
                            std::to_string(v(i)));
    }
  }
}

Eigen::VectorXd vec(const gait::VecN& v) { return Eigen::VectorXd(v); }

py::dict step_dict(const gait::StepRecord& s) {
  py::dict d;
  d["time"] = s.time;
  d["knee_strike"] = std::isnan(s.knee_strike) ? py::object(py::none()) : py::object(py::float_(s.knee_strike));
  d["length"] = s.length;
  d["clearance"] = s.clearance;
  d["min_foot_height"] = s.min_foot_height;
  d["hip_vx_min"] = s.hip_vx_min;
  d["hip_vx_max"] = s.hip_vx_max;
  d["work_repo"] = s.work_repo;
  d["work_hip_abs"] = s.work_hip_abs;
  d["work_hip"] = s.work_hip;
  d["work_damping"] = s.work_damping;
  d["contact"] = Eigen::Vector2d(s.p_WS_next);
  d["theta_minus"] = vec(s.theta_minus);
  d["theta_dot_minus"] = vec(s.theta_dot_minus);
  d["theta_plus"] = vec(s.theta_plus);
  d["theta_dot_plus"] = vec(s.theta_dot_plus);
  d["heel_impulse"] = Eigen::Vector2d(s.heel_impulse);
  return d;
}

gait::WalkerSpec load_spec(const std::string& text, bool is_path) {
  return is_path ? gait::read_walker_spec_file(text) : gait::read_walker_spec_string(text, "<string>");
}

}  // namespace

void bind_dynamics(py::module_& m) {
  py::class_<dyn::Model>(m, "_Model")
      .def_property_readonly("name", [](const dyn::Model& md) { return md.name; })
      .def_property_readonly("nv", &dyn::Model::nv)
      .def_property_readonly("num_floating", [](const dyn::Model& md) { return md.num_floating; })
      .def_property_readonly("gravity_W", [](const dyn::Model& md) { return Eigen::Vector3d(md.gravity_W); })
      .def_property_readonly("total_mass", [](const dyn::Model& md) { return dyn::total_mass(md); })
      .def_property_readonly("link_names",
                             [](const dyn::Model& md) {
                               std::vector<std::string> v;
                               for (const auto& l : md.links) v.push_back(l.name);
                               return v;
                             })
      .def_property_readonly("joint_names",
                             [](const dyn::Model& md) {
                               std::vector<std::string> v;
                               for (const auto& l : md.links) v.push_back(l.joint_name);
                               return v;
                             })
      .def_property_readonly("parents", [](const dyn::Model& md) {
        std::vector<int> v;
        for (const auto& l : md.links) v.push_back(l.parent);
        return v;
      });

  // allow_unphysical: accept inertias that break the triangle inequalities (poise dynamics
  // --allow-unphysical-inertia); masses >= 0 and positive semi-definite inertias are always required
  auto policy = [](bool allow_unphysical) {
    return allow_unphysical ? dyn::InertiaPolicy::allow_triangle_violation : dyn::InertiaPolicy::physical;
  };
  m.def("_read_model", [policy](const std::string& path, bool floating_base, bool allow_unphysical) {
    py::gil_scoped_release nogil;
    return dyn::read_model(path, floating_base, policy(allow_unphysical));
  });
  m.def("_read_urdf", [policy](const std::string& path, bool floating_base, bool allow_unphysical) {
    py::gil_scoped_release nogil;
    return dyn::read_urdf(path, floating_base, policy(allow_unphysical));
  });
  m.def("_parse_dh_json", [](const std::string& text, const std::string& source) {
    py::gil_scoped_release nogil;
    return dyn::parse_dh_json(text, source);
  });
  m.def("_inverse_dynamics", [](const dyn::Model& md, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, bool floating) {
    check_size(q, md, "q");
    check_size(qd, md, "qd");
    check_size(qdd, md, "qdd");
    if (floating && md.num_floating != 6) {
      throw InvalidArgument("floating_base: expected a model with a floating base, found num_floating " +
                            std::to_string(md.num_floating));
    }
    py::gil_scoped_release nogil;
    dyn::Data d = dyn::make_data(md);
    Eigen::VectorXd tau = floating ? dyn::floating_base_inverse_dynamics(md, d, q, qd, qdd)
                                   : dyn::inverse_dynamics(md, d, q, qd, qdd);
    Eigen::VectorXd acc = floating ? d.qdd : qdd;
    return std::make_tuple(tau, Eigen::VectorXd(d.joint_reaction), acc);  // converted after the GIL is back
  });
  m.def("_gravity_torque", [](const dyn::Model& md, const Eigen::VectorXd& q) {
    check_size(q, md, "q");
    py::gil_scoped_release nogil;
    dyn::Data d = dyn::make_data(md);
    Eigen::VectorXd g = dyn::gravity_torque(md, d, q);
    return std::make_pair(g, Eigen::VectorXd(d.joint_reaction));
  });
  m.def("_forward_dynamics", [](const dyn::Model& md, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& tau) {
    check_size(q, md, "q");
    check_size(qd, md, "qd");
    check_size(tau, md, "tau");
    py::gil_scoped_release nogil;
    dyn::Data d = dyn::make_data(md);
    return Eigen::VectorXd(dyn::forward_dynamics(md, d, q, qd, tau));
  });
  m.def("_generalized_inertia", [](const dyn::Model& md, const Eigen::VectorXd& q) {
    check_size(q, md, "q");
    py::gil_scoped_release nogil;
    dyn::Data d = dyn::make_data(md);
    Eigen::MatrixXd I = dyn::generalized_inertia(md, d, q);
    return std::make_pair(I, Eigen::MatrixXd(d.reaction_inertia_matrix));
  });

  m.def("_walk", [](const std::string& spec_text, bool is_path, int steps) {
    py::dict out;
    gait::WalkerSpec spec;
    gait::WalkResult w;
    {
      py::gil_scoped_release nogil;
      spec = load_spec(spec_text, is_path);
      if (steps < 0) steps = spec.steps;
      if (steps > 100000) {
        throw InvalidArgument("steps: expected at most 100000, found " + std::to_string(steps));
      }
      w = gait::walk(spec.walker, gait::initial_state(spec), steps, spec.options);
    }
    out["name"] = spec.name;
    out["model"] = gait::to_string(spec.walker.model);
    out["units"] = spec.walker.model == gait::ModelType::Simplest ? "nondimensional (g = l = 1)" : "SI";
    out["warnings"] = spec.warnings;
    py::list st;
    for (const auto& s : w.steps) st.append(step_dict(s));
    out["steps"] = st;
    out["fell"] = w.fell;
    out["fall_reason"] = gait::to_string(w.fall);
    out["fall_step"] = w.fall_step;
    out["total_time"] = w.total_time;
    Eigen::MatrixXd contacts(static_cast<Eigen::Index>(w.contacts.size()), 2);
    for (std::size_t i = 0; i < w.contacts.size(); ++i) contacts.row(static_cast<Eigen::Index>(i)) = w.contacts[i];
    out["contacts"] = contacts;
    py::list starts;
    for (const auto& s : w.starts) starts.append(py::make_tuple(vec(s.theta), vec(s.theta_dot)));
    out["starts"] = starts;
    out["power_repo"] = w.power_repo;
    out["power_hip"] = w.power_hip;
    return out;
  });
  m.def("_limit_cycle", [](const std::string& spec_text, bool is_path, int period, int warmup) {
    if (period < 1 || period > 16) {
      throw InvalidArgument("period: expected 1..16 steps per cycle, found " + std::to_string(period));
    }
    gait::LimitCycle lc;
    {
      py::gil_scoped_release nogil;
      gait::WalkerSpec spec = load_spec(spec_text, is_path);
      gait::LimitCycleOptions lo;
      lo.step = spec.options;
      lo.warmup_steps = warmup;
      lo.period = period;
      lc = gait::find_limit_cycle(spec.walker, gait::initial_state(spec), lo);
    }
    py::dict out;
    out["applicable"] = lc.applicable;
    out["converged"] = lc.converged;
    out["message"] = lc.message;
    out["theta"] = vec(lc.state.theta);
    out["theta_dot"] = vec(lc.state.theta_dot);
    out["x"] = lc.x;
    out["residual"] = lc.residual;
    out["iterations"] = lc.iterations;
    py::list st;
    for (const auto& s : lc.steps) st.append(step_dict(s));
    out["steps"] = st;
    out["period"] = lc.period;
    out["jacobian"] = lc.jacobian;
    out["floquet"] = lc.floquet;
    out["max_abs"] = lc.max_abs;
    out["stable"] = lc.stable;
    return out;
  });
}

}  // namespace poise::python
