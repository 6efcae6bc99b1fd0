// The nine-link biped of thesis chapter 3 (examples/models/biped9.json, theory/dynamics.md §1.3) walking
// with the LIPM-based trajectory (step length 0.06 m, clearance 0.03 m, step time 1.1 s): joint torques
// and joint-axis reaction forces (JARF) over the gait, like thesis Figs. 3.8-3.9.
//
// Idealization (differs from the thesis' compliant-ground simulation, see figures/dyn/README.md): the
// stance foot is flat and fixed on rigid ground, so the floating base follows from the joint angles; the
// ground wrench on the stance foot is the base-row residual of the floating-base inverse dynamics (single
// support is statically determinate), then joint torques and JARF come from the same DeNOC recursion.
//
//   poise_dyn_gait_figures MODEL.json OUT_DIR      writes biped9_joint_torques.svg, biped9_jarf.svg,
//                                                  biped9_gait.csv and prints the per-joint maxima
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"
#include "poise/dyn/plot/line_plot.hpp"

namespace {

using namespace poise::dyn;
constexpr double kPi = 3.14159265358979323846;

// gait parameters (trajectory.m of the thesis code, theory §1.3)
constexpr double Ts = 1.1;       // step time [s]
constexpr double zc = 0.13;      // LIPM height [m] (sets omega)
constexpr double xi = -0.03;     // hip x at the start of a step, relative to the stance ankle [m]
constexpr double Sl = 0.06;      // step length (stride parameter s_l) [m]
constexpr double hf = 0.03;      // swing-foot clearance [m]
constexpr double g = 9.81;
// leg geometry from the DH table: hip pitch joint -> knee (hip link 0.0358 + thigh 0.108, collinear with
// the hip second axis at 0), knee -> ankle (shank 0.100); torso origin 0.025 above the hip pitch joints
constexpr double l_thigh = 0.0358 + 0.108, l_shank = 0.100, torso_to_hip = 0.025;
// height of the hip pitch joints: the thesis' initial base height 0.18312 m minus 0.025 m
constexpr double h_hip = 0.15812;

struct Planar {
  double x, y;
};

// planar 2-link IK, knee in front (+x): absolute thigh and shank directions (angle from +x toward +y)
void leg_ik(Planar hip, Planar ankle, double& phi_t, double& phi_s) {
  const double dx = ankle.x - hip.x, dy = ankle.y - hip.y, L = std::hypot(dx, dy);
  const double c = (l_thigh * l_thigh + L * L - l_shank * l_shank) / (2 * l_thigh * L);
  phi_t = std::atan2(dy, dx) + std::acos(std::max(-1.0, std::min(1.0, c)));
  const Planar knee{hip.x + l_thigh * std::cos(phi_t), hip.y + l_thigh * std::sin(phi_t)};
  phi_s = std::atan2(ankle.y - knee.y, ankle.x - knee.x);
}

// generalized coordinates (14) at time t; stance = 0 (leg 1, links 2-5) or 1 (leg 2, links 6-9)
Eigen::VectorXd configuration(double t, int step, int& stance, Planar& stance_ankle) {
  const double tau = t - step * Ts;
  const double w = std::sqrt(g / zc);
  const double dxi = xi * w * (1 + std::exp(w * Ts)) / (1 - std::exp(w * Ts));
  const double C1 = 0.5 * (xi + dxi / w), C2 = 0.5 * (xi - dxi / w);
  const double xh = C1 * std::exp(w * tau) + C2 * std::exp(-w * tau);
  const double S = step * Sl;  // stance ankle x
  stance = step % 2;
  stance_ankle = {S, 0.0};
  const Planar hip{S + xh, h_hip};
  const Planar swing{S - Sl * std::cos(kPi * tau / Ts), 0.5 * hf * (1 - std::cos(2 * kPi * tau / Ts))};
  Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
  // floating base: torso origin, ZYX Euler angles (rz = -pi/2 turns the torso x axis downward)
  q[0] = hip.x;
  q[1] = hip.y + torso_to_hip;
  q[3] = -kPi / 2;
  for (int leg = 0; leg < 2; ++leg) {
    double pt, ps;
    leg_ik(hip, leg == stance ? stance_ankle : swing, pt, ps);
    const int k = 6 + 4 * leg;
    q[k] = pt + kPi / 2;  // hip pitch: thigh direction relative to the torso x axis (-pi/2)
    q[k + 1] = 0.0;       // hip second axis held at 0
    q[k + 2] = ps - pt;   // knee
    q[k + 3] = -ps;       // ankle: foot horizontal
  }
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: poise_dyn_gait_figures MODEL.json OUT_DIR\n";
    return 2;
  }
  try {
    const Model model = read_dh_json(argv[1]);
    if (model.nv() != 14 || model.num_floating != 6) throw std::runtime_error("expected the nine-link biped (14 coordinates)");
    Data data = make_data(model);
    const double dt = 0.005, h = 1e-4, t_end = 5 * Ts;
    const int steps = static_cast<int>(std::lround(t_end / dt));
    std::vector<double> time;
    std::vector<std::vector<double>> tau(8), jarf(8);
    std::vector<double> base_residual;
    double axial_max[2] = {0.0, 0.0};  // |force along the thigh| through the hip second axis, per leg
    std::FILE* csv = std::fopen((std::string(argv[2]) + "/biped9_gait.csv").c_str(), "w");
    if (!csv) throw std::runtime_error(std::string("cannot write to ") + argv[2]);
    std::fprintf(csv, "t");
    for (int j = 0; j < 8; ++j) std::fprintf(csv, ",tau_%s", model.links[6 + j].joint_name.c_str());
    for (int j = 0; j < 8; ++j) std::fprintf(csv, ",jarf_%s", model.links[6 + j].joint_name.c_str());
    std::fprintf(csv, "\n");
    for (int s = 0; s <= steps; ++s) {
      const double t = std::min(s * dt, t_end - 1e-9);
      const int step = static_cast<int>(std::floor(t / Ts));
      int stance;
      Planar ankle;
      // rates by central differences of the analytic trajectory within the same step (O(h^2))
      const Eigen::VectorXd q = configuration(t, step, stance, ankle);
      const Eigen::VectorXd qp = configuration(t + h, step, stance, ankle);
      const Eigen::VectorXd qm = configuration(t - h, step, stance, ankle);
      const Eigen::VectorXd qd = (qp - qm) / (2 * h), qdd = (qp - 2 * q + qm) / (h * h);
      // 1) wrench the world must supply to the whole robot (transmitted through the base joints)
      inverse_dynamics(model, data, q, qd, qdd);
      const Eigen::Vector3d f = data.f_W[5], n_torso = data.n_W[5], p_torso = data.p_WO[5];
      // 2) supplied by the ground at the stance foot: the same wrench moved to the ankle
      const int foot = 9 + 4 * stance;
      Matrix6Xd wext = Matrix6Xd::Zero(6, model.nv());
      wext.col(foot).head<3>() = n_torso + (p_torso - data.p_WO[foot]).cross(f);
      wext.col(foot).tail<3>() = f;
      inverse_dynamics(model, data, q, qd, qdd, &wext);
      base_residual.push_back(data.tau.head<6>().cwiseAbs().maxCoeff());
      for (int leg = 0; leg < 2; ++leg) {
        const int thigh = 7 + 4 * leg;
        if (t >= 0.1)
          axial_max[leg] = std::max(axial_max[leg], std::abs(data.f_W[thigh].dot(data.R_WL[thigh].col(0))));
      }
      time.push_back(t);
      std::fprintf(csv, "%.3f", t);
      for (int j = 0; j < 8; ++j) {
        tau[j].push_back(data.tau[6 + j]);
        std::fprintf(csv, ",%.6e", data.tau[6 + j]);
      }
      for (int j = 0; j < 8; ++j) {
        jarf[j].push_back(data.jarf[6 + j]);
        std::fprintf(csv, ",%.6e", data.jarf[6 + j]);
      }
      std::fprintf(csv, "\n");
    }
    std::fclose(csv);
    // figures: leg 1 and leg 2 panels, four joints each
    const double colours[4][3] = {{0.00, 0.35, 0.75}, {0.85, 0.45, 0.00}, {0.80, 0.10, 0.10}, {0.10, 0.55, 0.20}};
    const char* names[4] = {"hip pitch", "hip 2nd axis", "knee", "ankle"};
    auto panels = [&](const std::vector<std::vector<double>>& v, const char* what, const char* unit) {
      std::vector<plot::Panel> ps;
      for (int leg = 0; leg < 2; ++leg) {
        plot::Panel p;
        p.title = std::string("leg ") + std::to_string(leg + 1) + " (links " + (leg ? "6-9" : "2-5") + "): " + what;
        p.x_label = "time t [s]";
        p.y_label = unit;
        for (int j = 0; j < 4; ++j) {
          plot::Series s;
          s.label = names[j];
          s.x = time;
          s.y = v[4 * leg + j];
          s.r = colours[j][0];
          s.g = colours[j][1];
          s.b = colours[j][2];
          s.dashed = j == 1;
          p.series.push_back(s);
        }
        ps.push_back(p);
      }
      return ps;
    };
    const std::string out = argv[2];
    plot::write_svg(out + "/biped9_joint_torques.svg",
                    "Nine-link biped, LIPM gait (S = 0.06 m, h = 0.03 m, T = 1.1 s): joint torques",
                    panels(tau, "joint torque", "torque [N m]"));
    plot::write_svg(out + "/biped9_jarf.svg",
                    "Nine-link biped, LIPM gait: joint-axis reaction forces (JARF)",
                    panels(jarf, "force along the joint axis", "JARF [N]"));
    // per-joint maxima for the README (t >= 0.1 s as the thesis data)
    std::printf("%-14s %12s %12s\n", "joint", "max|tau| N m", "max|JARF| N");
    for (int j = 0; j < 8; ++j) {
      double mt = 0, mj = 0;
      for (std::size_t k = 0; k < time.size(); ++k) {
        if (time[k] < 0.1) continue;
        mt = std::max(mt, std::abs(tau[j][k]));
        mj = std::max(mj, std::abs(jarf[j][k]));
      }
      std::printf("%-14s %12.4g %12.4g\n", model.links[6 + j].joint_name.c_str(), mt, mj);
    }
    double r = 0;
    for (double x : base_residual) r = std::max(r, x);
    std::printf("max |force along the thigh| at the hip second axis: leg 1 %.4g N, leg 2 %.4g N\n", axial_max[0],
                axial_max[1]);
    std::printf("max base-row residual %.3g (should be ~0: ground wrench balances the base)\n", r);
  } catch (const std::exception& e) {
    std::cerr << "poise_dyn_gait_figures: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
