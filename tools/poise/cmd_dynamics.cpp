// `poise dynamics MODEL`: joint torques and joint-axis reaction forces (JARF) by the recursive DeNOC inverse
// poise-module: dyn
// dynamics, or accelerations by the O(n) forward dynamics, and on request GIM/MCI/VCI/gravity and their
// reaction counterparts, for a URDF or a JSON DH model (lib/poise/dyn/README.md).
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "poise/core/check.hpp"
#include "poise/core/limits.hpp"
#include "poise/dyn/forward_dynamics.hpp"
#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"

namespace {

using poise::cli::BadInput;
namespace dyn = poise::dyn;

struct Options {
  std::string model;
  std::string q, qd, qdd, tau, gravity;
  bool json = false, matrices = false, joints = false, floating = false, unphysical_inertia = false;
};

// "a,b,c" -> n finite doubles, or BadInput naming the option, the expected count (`what`) and what was found
Eigen::VectorXd parse_list(const std::string& text, const std::string& option, int n, const std::string& what) {
  const std::vector<std::string> parts = poise::cli::split_commas(text);
  if (static_cast<int>(parts.size()) != n) {
    throw BadInput("--" + option + ": expected " + std::to_string(n) + " comma-separated numbers (" + what +
                   "), found " + std::to_string(parts.size()) + " in '" + text + "'");
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    v[i] = poise::cli::parse_finite(parts[i], "--" + option + ": entry " + std::to_string(i + 1),
                                    poise::limits::max_model_abs);
  }
  return v;
}

Eigen::VectorXd parse_joint_list(const std::string& text, const std::string& option, int n) {
  return parse_list(text, option, n, "one per joint, in the order of --joints");
}

// results beyond the double range mean the inputs were too large together: say so instead of printing inf
void check_finite(const Eigen::MatrixXd& m, const std::string& what, const std::string& model) {
  if (!m.allFinite()) {
    throw BadInput(model + ": expected " + what + " within the double range, found an overflow (each input is "
                   "limited in magnitude, their products are not: reduce the model's or the options' values)");
  }
}

const char* type_name(const dyn::Link& l) {
  if (l.floating_base) return l.type == dyn::JointType::revolute ? "floating-base revolute" : "floating-base prismatic";
  return l.type == dyn::JointType::revolute ? "revolute" : "prismatic";
}

nlohmann::json to_json(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}
nlohmann::json to_json(const Eigen::MatrixXd& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < m.rows(); ++i) a.push_back(to_json(Eigen::VectorXd(m.row(i).transpose())));
  return a;
}

void print_matrix(const std::string& title, const Eigen::MatrixXd& m) {
  std::cout << title << " (" << m.rows() << " x " << m.cols() << ")\n";
  for (int i = 0; i < m.rows(); ++i) {
    std::cout << " ";
    for (int k = 0; k < m.cols(); ++k) std::cout << " " << std::setw(14) << m(i, k);
    std::cout << "\n";
  }
}

void run(const Options& o) {
  dyn::Model model;
  try {
    model = dyn::read_model(o.model, o.floating,
                            o.unphysical_inertia ? dyn::InertiaPolicy::allow_triangle_violation
                                                 : dyn::InertiaPolicy::physical);
  } catch (const poise::InputError& e) {
    throw BadInput(e.what());
  }
  const int n = model.nv();
  if (!o.gravity.empty()) model.gravity_W = parse_list(o.gravity, "gravity", 3, "gx,gy,gz [m/s^2]");
  if (o.joints) {
    if (o.json) {
      nlohmann::json j = nlohmann::json::array();
      for (int i = 0; i < n; ++i) {
        const dyn::Link& l = model.links[i];
        j.push_back({{"index", i}, {"joint", l.joint_name}, {"link", l.name}, {"type", type_name(l)},
                     {"parent", l.parent < 0 ? "base" : model.links[l.parent].name}, {"actuated", l.actuated}});
      }
      std::cout << nlohmann::json{{"model", model.name}, {"joints", j}}.dump(2) << "\n";
    } else {
      std::cout << model.name << ": " << n << " joints, moving mass " << dyn::total_mass(model) << " kg\n";
      for (int i = 0; i < n; ++i) {
        const dyn::Link& l = model.links[i];
        std::cout << std::setw(3) << i << "  " << std::left << std::setw(24) << l.joint_name << std::setw(24)
                  << type_name(l) << "link " << l.name << std::right << "\n";
      }
    }
    return;
  }
  if (o.q.empty()) throw BadInput("--q: expected the joint positions (" + std::to_string(n) + " numbers), found nothing");
  if (o.qdd.empty() == o.tau.empty())
    throw BadInput("expected exactly one of --qdd (inverse dynamics) or --tau (forward dynamics), found " +
                   std::string(o.qdd.empty() ? "neither" : "both"));
  const Eigen::VectorXd q = parse_joint_list(o.q, "q", n);
  const Eigen::VectorXd qd = o.qd.empty() ? Eigen::VectorXd::Zero(n) : parse_joint_list(o.qd, "qd", n);
  dyn::Data data = dyn::make_data(model);
  Eigen::VectorXd tau, qdd;
  if (!o.qdd.empty()) {
    qdd = parse_joint_list(o.qdd, "qdd", n);
    tau = dyn::inverse_dynamics(model, data, q, qd, qdd);
  } else {
    tau = parse_joint_list(o.tau, "tau", n);
    try {
      qdd = dyn::forward_dynamics(model, data, q, qd, tau);
    } catch (const poise::InvalidArgument& e) {
      throw BadInput(o.model + ": the model has no invertible inertia (" + e.what() + ")");
    }
    dyn::inverse_dynamics(model, data, q, qd, qdd);
  }
  check_finite(o.qdd.empty() ? qdd : tau, o.qdd.empty() ? "accelerations" : "torques", o.model);
  const Eigen::VectorXd jarf = data.joint_reaction;
  check_finite(jarf, "reaction forces", o.model);
  nlohmann::json out{{"model", model.name}, {"gravity", to_json(Eigen::VectorXd(model.gravity_W))}};
  if (!o.qdd.empty()) {
    out["tau"] = to_json(tau);
  } else {
    out["qdd"] = to_json(qdd);
  }
  out["jarf"] = to_json(jarf);
  Eigen::MatrixXd gim, rim, mci, rmci;
  Eigen::VectorXd vci, rvci, grav, grav_r;
  if (o.matrices) {
    gim = dyn::generalized_inertia(model, data, q);
    rim = data.reaction_inertia_matrix;
    mci = dyn::convective_inertia(model, data, q, qd);
    rmci = data.reaction_convective_inertia_matrix;
    vci = dyn::convective_torque(model, data, q, qd);
    rvci = data.joint_reaction;
    grav = dyn::gravity_torque(model, data, q);
    grav_r = data.joint_reaction;
    for (const Eigen::MatrixXd* m : {&gim, &rim, &mci, &rmci}) check_finite(*m, "matrices", o.model);
    for (const Eigen::VectorXd* v : {&vci, &rvci, &grav, &grav_r}) check_finite(*v, "matrices", o.model);
    out["gim"] = to_json(gim);
    out["mci"] = to_json(mci);
    out["vci"] = to_json(vci);
    out["gravity_torque"] = to_json(grav);
    out["rim"] = to_json(rim);
    out["rmci"] = to_json(rmci);
    out["rvci"] = to_json(rvci);
    out["gravity_jarf"] = to_json(grav_r);
  }
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << model.name << ": " << (o.qdd.empty() ? "forward" : "inverse") << " dynamics, gravity ("
            << model.gravity_W.x() << ", " << model.gravity_W.y() << ", " << model.gravity_W.z() << ") m/s^2\n";
  std::cout << std::setprecision(10);
  std::cout << std::setw(3) << "#" << "  " << std::left << std::setw(22) << "joint" << std::right << std::setw(18)
            << (o.qdd.empty() ? "qdd [rad/s^2|m/s^2]" : "tau [N m | N]") << std::setw(20) << "JARF [N | N m]" << "\n";
  for (int i = 0; i < n; ++i) {
    std::cout << std::setw(3) << i << "  " << std::left << std::setw(22) << model.links[i].joint_name << std::right
              << std::setw(18) << (o.qdd.empty() ? qdd[i] : tau[i]) << std::setw(20) << jarf[i] << "\n";
  }
  if (o.matrices) {
    print_matrix("GIM I [kg m^2 | kg m | kg]", gim);
    print_matrix("MCI C (Saha's COM form)", mci);
    print_matrix("VCI h = C qd", vci);
    print_matrix("gravity vector", grav);
    print_matrix("RIM I_r", rim);
    print_matrix("RMCI C_r", rmci);
    print_matrix("RVCI h_r", rvci);
    print_matrix("gravity part of the JARF", grav_r);
  }
}

void setup_dynamics(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "dynamics",
      "joint torques and joint-axis reaction forces (JARF) by DeNOC inverse dynamics (--qdd), or accelerations by "
      "O(n) forward dynamics (--tau), for a URDF or JSON DH model; GIM/MCI/VCI with --matrices");
  cmd->add_option("MODEL", opt->model, "model file: .urdf (fixed joints merged) or .json (DH table, see lib/poise/dyn/README.md)")
      ->required();
  cmd->add_option("--q", opt->q, "joint positions q1,q2,... [rad | m], one per joint in the order of --joints");
  cmd->add_option("--qd", opt->qd, "joint velocities [rad/s | m/s] (default 0)");
  cmd->add_option("--qdd", opt->qdd, "joint accelerations [rad/s^2 | m/s^2]: inverse dynamics, prints tau and JARF");
  cmd->add_option("--tau", opt->tau, "joint torques/forces [N m | N]: forward dynamics, prints qdd and JARF");
  cmd->add_option("--gravity", opt->gravity,
                  "gravity gx,gy,gz in the base frame [m/s^2] (default: the model's; URDF (0,0,-9.81))");
  cmd->add_flag("--json", opt->json, "JSON output: keys tau|qdd, jarf, gravity and with --matrices gim, mci, vci, "
                                     "gravity_torque, rim, rmci, rvci, gravity_jarf (arrays in joint order)");
  cmd->add_flag("--matrices", opt->matrices, "also print GIM, MCI, VCI, gravity vector and the reaction "
                                             "counterparts RIM, RMCI, RVCI at (q, qd)");
  cmd->add_flag("--joints", opt->joints, "list the joints (generalized coordinates) of MODEL in order and exit");
  cmd->add_flag("--floating-base", opt->floating,
                "URDF only: put a 6-dof floating base (x, y, z, ZYX Euler angles) under the root link");
  cmd->add_flag("--allow-unphysical-inertia", opt->unphysical_inertia,
                "URDF only: accept inertias whose principal moments violate the triangle inequality I1 + I2 >= I3 "
                "(frequent in CAD exports); positive semi-definiteness and masses >= 0 are still required");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace

POISE_REGISTER_COMMAND("dynamics", setup_dynamics);
