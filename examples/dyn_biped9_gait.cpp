// The nine-link biped of thesis chapter 3 (examples/models/biped9.json, theory/dynamics.md §1.3) walking
// with the LIPM-based trajectory (step length 0.06 m, clearance 0.03 m, step time 1.1 s): joint torques
// and joint-axis reaction forces (JARF) over the gait, like thesis Figs. 3.8-3.9.
//
// Two routes (figures/README.md, dynamics section):
//  * compliant ground, as the thesis code (ReDySim): the joint angles follow the thesis trajectory
//    formulas (trajectory.m: LIPM hip, cosine swing foot, planar IK with thigh 0.108 m and shank 0.100 m),
//    the 6 base coordinates are integrated (RK4) under gravity and the ground model of fcalc.m (spring
//    K = 1000 N/m, one-sided damping, atan friction) applied at two points of every link (inputs.m: the
//    link origin and tip, for the feet a heel and a toe point 0.045 m behind and ahead of the ankle);
//    torques and JARF come from floating_base_inverse_dynamics with those contact wrenches.
//  * rigid ground (an idealization): the stance foot is flat and fixed, the base follows from the joint
//    angles, and the ground wrench on the stance foot is the base-row residual of the floating-base inverse
//    dynamics (single support is statically determinate).
//
//   poise_dyn_gait_figures MODEL.json OUT_DIR   writes biped9_{joint_torques,jarf,base}.svg (compliant),
//                                               biped9_rigid_{joint_torques,jarf}.svg, biped9_gait.csv,
//                                               and prints the per-joint maxima
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/core/constants.hpp"
#include "poise/dyn/model_io.hpp"
#include "poise/viz/chart.hpp"

namespace {

using namespace poise::dyn;
namespace viz = poise::viz;
using poise::kPi;

// gait parameters (trajectory.m of the thesis code, theory §1.3)
constexpr double Ts = 1.1;       // step time [s]
constexpr double zc = 0.13;      // LIPM height [m] (sets omega)
constexpr double xi = -0.03;     // hip x at the start of a step, relative to the stance ankle [m]
constexpr double Sl = 0.06;      // step length (stride parameter s_l) [m]
constexpr double hf = 0.03;      // swing-foot clearance [m]
constexpr double g = 9.81;
struct Series {
  std::vector<double> time;
  std::vector<std::vector<double>> tau = std::vector<std::vector<double>>(8), jarf = std::vector<std::vector<double>>(8);
  std::vector<std::vector<double>> base = std::vector<std::vector<double>>(3);  // torso x, y [m], pitch [rad]
  double axial_max[2] = {0.0, 0.0};  // |force along the thigh| through the hip second axis, per leg
  double base_residual = 0.0;
  double out_of_plane = 0.0;  // max |z|, |ry|, |rx| of the base [m, rad]
  std::vector<double> peak_tau = std::vector<double>(8, 0.0), peak_jarf = std::vector<double>(8, 0.0);  // every step
  void record(double t, const Model& model, const Data& data, const Eigen::VectorXd& q) {
    time.push_back(t);
    for (int j = 0; j < 8; ++j) {
      tau[j].push_back(data.tau[6 + j]);
      jarf[j].push_back(data.joint_reaction[6 + j]);
    }
    base[0].push_back(q[0]);
    base[1].push_back(q[1]);
    base[2].push_back(q[3]);
    out_of_plane = std::max({out_of_plane, std::abs(q[2]), std::abs(q[4]), std::abs(q[5])});
    for (int leg = 0; leg < 2; ++leg) {
      const int thigh = 7 + 4 * leg;
      if (t >= 0.1) axial_max[leg] = std::max(axial_max[leg], std::abs(data.f_W[thigh].dot(data.R_WL[thigh].col(0))));
    }
    base_residual = std::max(base_residual, data.tau.head<6>().cwiseAbs().maxCoeff());
    (void)model;
  }
};

// joint angles of trajectory.m (8 joints: links 2..9) at time t; theta of links 3 and 7 held at 0
// (step k: local time t - k Ts, leg 1 in stance for even k; the formulas extend smoothly past the step ends)
Eigen::Matrix<double, 8, 1> thesis_joint_angles(double t, int step) {
  const double tl = 0.108, sl = 0.100;
  const double tau = t - step * Ts;
  const double w = std::sqrt(g / zc), wf = kPi / Ts;
  const double dxi = xi * w * (1 + std::exp(w * Ts)) / (1 - std::exp(w * Ts));
  const double C1 = 0.5 * (xi + dxi / w), C2 = 0.5 * (xi - dxi / w);
  const double xh = C1 * std::exp(w * tau) + C2 * std::exp(-w * tau), zh = zc;
  const double xs = -Sl * std::cos(wf * tau), zs = 0.5 * hf * (1 - std::cos(2 * wf * tau));
  // one leg from the hip point (xh, zh) to a foot point (xf, zf): hip pitch, knee, ankle
  auto leg = [&](double xf, double zf, double out[3]) {
    const double lo = std::hypot(xh - xf, zh - zf);
    const double alp = std::acos((lo * lo - tl * tl - sl * sl) / (2 * sl * tl));
    const double gam = std::asin(tl * std::sin(alp) / lo);
    const double bet = std::asin((xh - xf) / lo);
    out[0] = alp - (gam + bet);
    out[1] = -alp;
    out[2] = kPi / 2 + bet + gam;
  };
  double st[3], sw[3];
  leg(0.0, 0.0, st);
  leg(xs, zs, sw);
  const bool leg1_stance = step % 2 == 0;
  const double* a = leg1_stance ? st : sw;
  const double* b = leg1_stance ? sw : st;
  Eigen::Matrix<double, 8, 1> th;
  th << a[0], 0.0, a[1], a[2], b[0], 0.0, b[1], b[2];
  return th;
}

// ---- rigid ground: stance foot fixed, base from kinematics ----
// generalized coordinates at time t for step `step`: thesis joint angles, base placed so that the stance
// ankle sits at (step * Sl, 0) with the foot flat (the angles of trajectory.m keep it horizontal)
Eigen::VectorXd rigid_configuration(const Model& model, Data& data, double t, int step) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
  q.tail<8>() = thesis_joint_angles(t, step);
  q[3] = -kPi / 2;
  forward_kinematics(model, data, q);
  const int foot = 9 + 4 * (step % 2);
  q[0] = step * Sl - data.p_WO[foot].x();
  q[1] = -data.p_WO[foot].y();
  return q;
}

Series rigid_ground(const Model& model, double t_end, double dt) {
  Data data = make_data(model);
  Series out;
  const double h = 1e-5;
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int s = 0; s <= steps; ++s) {
    const double t = std::min(s * dt, t_end - 1e-9);
    const int step = static_cast<int>(std::floor(t / Ts));
    const int stance = step % 2;
    // rates by central differences of the formulas of this step (O(h^2))
    const Eigen::VectorXd q = rigid_configuration(model, data, t, step);
    const Eigen::VectorXd qp = rigid_configuration(model, data, t + h, step);
    const Eigen::VectorXd qm = rigid_configuration(model, data, t - h, step);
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
    out.record(t, model, data, q);
  }
  return out;
}

// ---- compliant ground, thesis-style ----
struct GroundModel {
  double K = 1000.0, Cy = 0.0, vmax = 8.0, mu = 0.3, Ch = 1500.0, zl = 0.0, a3 = 0.0, a4 = 0.0;
  explicit GroundModel(double total_mass) {
    Cy = 100.0 * 2.0 * std::sqrt(K * total_mass);
    zl = 1.2 * vmax * Cy / K;
    a3 = 3.0 * Cy / (zl * zl);  // damping cubic: C(zl) = Cy, C'(zl) = 0
    a4 = -2.0 * Cy / (zl * zl * zl);
  }
  // force on a point at height p.y() (ground y = 0, normal +y) moving with v
  Eigen::Vector3d force(const Eigen::Vector3d& p, const Eigen::Vector3d& v) const {
    const double pen = -p.y();
    if (pen < 1e-5) return Eigen::Vector3d::Zero();
    const double c = (v.y() > 0 && pen <= zl) ? a4 * pen * pen * pen + a3 * pen * pen : Cy;
    const double fn = K * pen - c * v.y();
    const double pcf = 2.0 / kPi * mu * std::abs(fn);
    return {-pcf * std::atan(Ch * v.x() / pcf), fn, -pcf * std::atan(Ch * v.z() / pcf)};
  }
};

Series compliant_ground(const Model& model, double t_end, double dt_out, double dt) {
  Data data = make_data(model);
  Series out;
  const GroundModel ground(total_mass(model));
  // contact points of the thesis code (inputs.m: link length al, origin-to-tip distance alt): for every link
  // the points O + (alt - al) x and O + alt x; the feet (al 0.09, alt 0.045) get a heel and a toe point
  // 0.045 m behind and ahead of the ankle, the torso two points 0.025 m from its origin
  const double al[9] = {0.05, 0.0358, 0.108, 0.100, 0.09, 0.0358, 0.108, 0.100, 0.09};
  const double alt[9] = {0.025, 0.0358, 0.108, 0.100, 0.045, 0.0358, 0.108, 0.100, 0.045};
  const double h = 1e-5;
  auto joints = [&](double t, Eigen::Matrix<double, 8, 1>& q, Eigen::Matrix<double, 8, 1>& qd,
                    Eigen::Matrix<double, 8, 1>& qdd) {
    // central differences of the formulas of the current step (O(h^2))
    // step k on (k Ts, (k+1) Ts] as trajectory.m (t = k Ts still belongs to step k-1)
    const int step = std::max(0, static_cast<int>(std::ceil(t / Ts - 1e-9)) - 1);
    q = thesis_joint_angles(t, step);
    const auto qp = thesis_joint_angles(t + h, step), qm = thesis_joint_angles(t - h, step);
    qd = (qp - qm) / (2 * h);
    qdd = (qp - 2 * q + qm) / (h * h);
  };
  Eigen::VectorXd q(14), qd(14), qdd(14);
  Matrix6Xd wext(6, 14);
  // base accelerations (and torques in data) for base state y = (q_b, qd_b) at time t
  auto evaluate = [&](double t, const Eigen::Matrix<double, 12, 1>& y) {
    Eigen::Matrix<double, 8, 1> qj, qdj, qddj;
    joints(t, qj, qdj, qddj);
    q << y.head<6>(), qj;
    qd << y.tail<6>(), qdj;
    qdd << Eigen::Matrix<double, 6, 1>::Zero(), qddj;
    forward_kinematics(model, data, q);
    forward_velocities(model, data, qd);
    wext.setZero();
    for (int i = 5; i < 14; ++i) {
      const Eigen::Vector3d x = data.R_WL[i].col(0);
      const Eigen::Vector3d heel = data.p_WO[i] + (alt[i - 5] - al[i - 5]) * x, tip = data.p_WO[i] + alt[i - 5] * x;
      for (const Eigen::Vector3d& p : {heel, tip}) {
        const Eigen::Vector3d v = data.v_W[i] + data.w_W[i].cross(p - data.p_WO[i]);
        const Eigen::Vector3d F = ground.force(p, v);
        wext.col(i).head<3>() += (p - data.p_WO[i]).cross(F);
        wext.col(i).tail<3>() += F;
      }
    }
    floating_base_inverse_dynamics(model, data, q, qd, qdd, &wext);
    Eigen::Matrix<double, 12, 1> dy;
    dy << y.tail<6>(), data.qdd.head<6>();
    return dy;
  };
  // initial base state of initials.m: hip LIPM position and velocity, torso height 0.18312 m, rz = -pi/2
  const double w = std::sqrt(g / zc);
  const double dxi = xi * w * (1 + std::exp(w * Ts)) / (1 - std::exp(w * Ts));
  Eigen::Matrix<double, 12, 1> y = Eigen::Matrix<double, 12, 1>::Zero();
  y[0] = xi;
  y[1] = zc + 0.25 - 0.23988 + 0.043;
  y[3] = -kPi / 2;
  y[6] = dxi;
  const int n_out = static_cast<int>(std::lround(t_end / dt_out));
  const int sub = static_cast<int>(std::lround(dt_out / dt));
  for (int k = 0; k <= n_out; ++k) {
    const double t0 = k * dt_out;
    evaluate(t0, y);  // torques and JARF at the sample time
    out.record(t0, model, data, q);
    if (std::getenv("POISE_GAIT_DEBUG") && k % 20 == 0) {
      std::fprintf(stderr, "t=%.3f base x=%.5f y=%.5f rz=%.5f | ankle1 (%.4f,%.4f) ankle2 (%.4f,%.4f) tau_knee1 %.3f\n", t0, y[0], y[1], y[3],
                   data.p_WO[9].x(), data.p_WO[9].y(), data.p_WO[13].x(), data.p_WO[13].y(), data.tau[8]);
    }
    if (k == n_out) break;
    for (int s = 0; s < sub; ++s) {
      const double t = t0 + s * dt;
      const auto k1 = evaluate(t, y);
      if (t >= 0.1) {
        for (int j = 0; j < 8; ++j) {
          out.peak_tau[j] = std::max(out.peak_tau[j], std::abs(data.tau[6 + j]));
          out.peak_jarf[j] = std::max(out.peak_jarf[j], std::abs(data.joint_reaction[6 + j]));
        }
      }
      const auto k2 = evaluate(t + dt / 2, y + dt / 2 * k1);
      const auto k3 = evaluate(t + dt / 2, y + dt / 2 * k2);
      const auto k4 = evaluate(t + dt, y + dt * k3);
      y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    if (!y.allFinite()) throw std::runtime_error("compliant-ground simulation diverged");
  }
  return out;
}

// y range holding the central 98 % of the samples of four series (impact spikes of the stiff ground model
// would otherwise flatten every curve), widened by 15 %; returns false when nothing needs clipping
bool robust_range(const std::vector<std::vector<double>>& v, int first, double& lo, double& hi) {
  std::vector<double> all;
  for (int j = first; j < first + 4; ++j) all.insert(all.end(), v[j].begin(), v[j].end());
  std::sort(all.begin(), all.end());
  const double p1 = all[all.size() / 100], p99 = all[all.size() - 1 - all.size() / 100];
  const double pad = 0.15 * std::max(p99 - p1, 1e-9);
  lo = p1 - pad;
  hi = p99 + pad;
  return all.front() < lo || all.back() > hi;
}

void figures(const Series& S, const std::string& prefix, const std::string& what, bool clip) {
  const double colours[4][3] = {{0.00, 0.35, 0.75}, {0.85, 0.45, 0.00}, {0.80, 0.10, 0.10}, {0.10, 0.55, 0.20}};
  const char* names[4] = {"hip pitch", "hip 2nd axis", "knee", "ankle"};
  auto panels = [&](const std::vector<std::vector<double>>& v, const char* quantity, const char* unit) {
    std::vector<viz::Chart> ps;
    for (int leg = 0; leg < 2; ++leg) {
      viz::Chart p;
      p.title = std::string("leg ") + std::to_string(leg + 1) + " (links " + (leg ? "6-9" : "2-5") + "): " + quantity;
      p.x_label = "time t [s]";
      p.y_label = unit;
      for (int j = 0; j < 4; ++j) {
        viz::Series s;
        s.label = names[j];
        s.x = S.time;
        s.y = v[4 * leg + j];
        s.colour = {colours[j][0], colours[j][1], colours[j][2]};
        s.dashed = j == 1;
        p.series.push_back(s);
      }
      if (clip) {
        // the 1..99 % band of the curves (the rest is impact peaks), noted when something is cut
        double lo = 0, hi = 0;
        if (robust_range(v, 4 * leg, lo, hi)) p.note = "foot-impact peaks off-scale (see README)";
        p.y_range = viz::Range{lo, hi};
      }
      ps.push_back(p);
    }
    return ps;
  };
  viz::write_panels(prefix + "joint_torques.svg", "Nine-link biped, LIPM gait, " + what + ": joint torques",
                  panels(S.tau, "joint torque", "torque [N m]"));
  viz::write_panels(prefix + "jarf.svg", "Nine-link biped, LIPM gait, " + what + ": JARF",
                  panels(S.jarf, "force along the joint axis (JARF)", "JARF [N]"));
}

void print_maxima(const Model& model, const Series& S, const char* what, std::size_t thesis_stride) {
  std::printf("%s, t >= 0.1 s: max over samples every 0.05 s (as the thesis' tor.dat / constraintforce.dat), over all "
              "%.4g s samples, and peak over every integration step\n",
              what, S.time[1] - S.time[0]);
  std::printf("%-13s %11s %11s %11s | %11s %11s %11s\n", "joint", "tau 0.05s", "tau all", "tau peak", "JARF 0.05s",
              "JARF all", "JARF peak");
  for (int j = 0; j < 8; ++j) {
    double mt = 0, mj = 0, at = 0, aj = 0;
    for (std::size_t k = 0; k < S.time.size(); ++k) {
      if (S.time[k] < 0.1 - 1e-9) continue;
      at = std::max(at, std::abs(S.tau[j][k]));
      aj = std::max(aj, std::abs(S.jarf[j][k]));
      if (k % thesis_stride != 0) continue;
      mt = std::max(mt, std::abs(S.tau[j][k]));
      mj = std::max(mj, std::abs(S.jarf[j][k]));
    }
    std::printf("%-13s %11.4g %11.4g %11.4g | %11.4g %11.4g %11.4g\n", model.links[6 + j].joint_name.c_str(), mt, at,
                std::max(at, S.peak_tau[j]), mj, aj, std::max(aj, S.peak_jarf[j]));
  }
  std::printf("max |force along the thigh| at the hip second axis: leg 1 %.4g N, leg 2 %.4g N\n", S.axial_max[0],
              S.axial_max[1]);
  std::printf("max base-row residual %.3g N or N m (0 = the base is balanced)\n", S.base_residual);
  std::printf("max out-of-plane base motion |z|, |ry|, |rx|: %.3g\n\n", S.out_of_plane);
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
    const std::string out = argv[2];
    // compliant ground: 0-5.6 s sampled every 0.05 s as the thesis' result files; rigid: five steps
    const char* dt_env = std::getenv("POISE_GAIT_DT");
    const double dt = dt_env ? std::atof(dt_env) : 2.5e-5;
    const Series C = compliant_ground(model, 5.6, 0.0025, dt);
    const Series R = rigid_ground(model, 5.5, 0.005);
    figures(C, out + "/biped9_", "compliant ground (thesis model)", true);
    figures(R, out + "/biped9_rigid_", "rigid ground, stance foot fixed", false);
    // base motion of the compliant-ground run
    viz::Chart pb;
    pb.title = "torso (floating base) of the compliant-ground run";
    pb.x_label = "time t [s]";
    pb.y_label = "position [m] / angle [rad]";
    const char* bl[3] = {"x [m]", "y (height) [m]", "pitch rz+pi/2 [rad]"};
    const double bc[3][3] = {{0.0, 0.35, 0.75}, {0.8, 0.1, 0.1}, {0.1, 0.55, 0.2}};
    for (int k = 0; k < 3; ++k) {
      viz::Series s;
      s.label = bl[k];
      s.x = C.time;
      s.y = C.base[k];
      if (k == 2)
        for (double& v : s.y) v += kPi / 2;
      s.colour = {bc[k][0], bc[k][1], bc[k][2]};
      pb.series.push_back(s);
    }
    viz::write_panels(out + "/biped9_base.svg", "", {pb});
    // data tables
    for (const auto& [S, name] : {std::pair<const Series*, const char*>{&C, "biped9_gait.csv"},
                                  std::pair<const Series*, const char*>{&R, "biped9_rigid_gait.csv"}}) {
      std::FILE* csv = std::fopen((out + "/" + name).c_str(), "w");
      if (!csv) throw std::runtime_error("cannot write to " + out);
      std::fprintf(csv, "t");
      for (int j = 0; j < 8; ++j) std::fprintf(csv, ",tau_%s", model.links[6 + j].joint_name.c_str());
      for (int j = 0; j < 8; ++j) std::fprintf(csv, ",jarf_%s", model.links[6 + j].joint_name.c_str());
      std::fprintf(csv, ",base_x,base_y,base_rz\n");
      const std::size_t stride = S == &C ? 20 : 10;  // every 50 ms as the thesis' result files
      for (std::size_t k = 0; k < S->time.size(); k += stride) {
        std::fprintf(csv, "%.3f", S->time[k]);
        for (int j = 0; j < 8; ++j) std::fprintf(csv, ",%.5e", S->tau[j][k]);
        for (int j = 0; j < 8; ++j) std::fprintf(csv, ",%.5e", S->jarf[j][k]);
        std::fprintf(csv, ",%.6f,%.6f,%.6f\n", S->base[0][k], S->base[1][k], S->base[2][k]);
      }
      std::fclose(csv);
    }
    print_maxima(model, C, "compliant ground (thesis model)", 20);
    print_maxima(model, R, "rigid ground, stance foot fixed", 10);
    // base trajectory next to the authors' base.dat (their ode15s run): the first second
    std::printf("compliant-ground base (torso) state: t, x [m], y [m], rz [rad]\n");
    for (std::size_t k = 0; k < C.time.size(); k += 100)
      if (C.time[k] <= 1.2) std::printf("%.2f %.6f %.6f %.6f\n", C.time[k], C.base[0][k], C.base[1][k], C.base[2][k]);
  } catch (const std::exception& e) {
    std::cerr << "poise_dyn_gait_figures: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
