#pragma once
// Push-recovery controllers of the 12-DoF biped (push-recovery §A3-A7), on poise::dyn only (never MuJoCo's
// dynamics quantities). Sensors: joint and base positions/rates (q, qd) and the measured contact forces of the
// soles (their points and forces in W: force plates / foot F/T sensors).
//
//  - momentum (thesis ch. 6): desired total linear momentum L_d = 0,
//      theta-dot_d = -J_s^+ (b_res - L_d) + kappa(t) v_k                              
//    with v_k the null-space basis vector (SVD, both signs tried) nearest the previous joint rate; the box
//    "QP" of A4 in closed form X* = clip(Y J_s theta-dot, +-clamp) and v_d = theta-dot_d - J_s^+ [X*; 0];
//    the friction check (A4) as a cap: on an axis where |F_a| > mu N, the commanded momentum may change by at
//    most (mu N - margin) per second on that axis; an angular-momentum term in the null space of J_s (a
//    stand-in, Lee & Goswami 2012 form k-dot_d = Gamma (k_d - k) with k_d = 0: the thesis' own is not
//    recoverable); v_d projected onto the joint rates the stance feet allow (a rate reference the closed
//    chain cannot follow only makes the CTC fight the ground); then CTC (A5) holding the posture of the push
//    start, v_d as the rate reference, v_d = 0 after `active_time`.
//    Deviations from A2-A4, both measured (README "Push recovery"): (1) J_s = J_h + A_b B, not the A-2 J_h
//    alone: with feet on the ground the base rates follow from the joint rates (qd_b = B theta-dot), so A-1's b
//    is not independent of theta-dot, and -J_h^+ b asks the joints to cancel base momentum they produce
//    themselves (that controller recovered less than posture hold in 5 of the 6 A8 directions); b_res =
//    L - J_s theta-dot is what the stance kinematics do not explain (a sliding sole); J_s = J_h without stance.
//    (2) kappa = 0 by default (see PushControlParams::kappa).
//  - posture_hold: the same CTC with v_d = 0 (baseline).
//  - capture_point: posture-hold CTC plus ankle torques that move each stance foot's centre of pressure
//    toward the instantaneous capture point xi = c + v_c / omega_0, omega_0 = sqrt(g / c_z) (ankle strategy).
//
// The A6 ankle torque (contact moment as a cross product) is computed and logged for every controller;
// the ankle joints are driven by the CTC (whose stance-wrench term is the model-based counterpart of A6).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/ctrl/centroidal_momentum.hpp"
#include "poise/ctrl/computed_torque.hpp"
#include "poise/ctrl/support_polygon.hpp"
#include "poise/dyn/model.hpp"

namespace poise::ctrl {

enum class ControllerKind { momentum, posture_hold, capture_point };

/// "momentum", "posture_hold", "capture_point".
std::string to_string(ControllerKind kind);
/// Inverse of to_string; false when unknown.
bool parse_controller_kind(const std::string& name, ControllerKind& kind);

/// One step of the kappa schedule: from `t_from` [s after the push start] on, the gain is `kappa` [rad/s].
struct KappaStep {
  double t_from = 0.0;
  double kappa = 3.2;
};

/// Controller configuration (all gains of ch. 6 are configuration, A11).
struct PushControlParams {
  CtcGains ctc;                                     ///< K_p, K_d
  /// null-space gain schedule (A3), increasing t_from. Off by default: the thesis gains (3.2 ... 5.5 rad/s) make a
  /// persistent null-space rate reference that the posture PD balances only at abs(theta - theta_hold) = K_d kappa / K_p
  /// (2.0 rad for kappa = 3.2), which collapses even the unpushed stance.
  std::vector<KappaStep> kappa{{0.0, 0.0}};
  double clamp = 0.2;                               ///< box of the A4 clamp [kg m/s]
  double friction_margin = 0.15;                    ///< margin below mu N (A4) [N]
  double mu = 0.5;                                  ///< friction coefficient the check uses [-]
  double angular_gain = 0.0;                        ///< Gamma * control period: fraction of k_G removed per step [-] (0: off)
  double active_time = 10.0;                        ///< v_d = 0 this long after the push start [s]
  double capture_gain = 1.0;                        ///< capture_point: CoP = c + capture_gain (xi - c) [-]
  double control_period = 1.0 / 240.0;              ///< [s]
};

/// A foot of the robot: the link carrying it, its ankle-pitch and ankle-roll joints (link indices).
struct FootJoints {
  int link = -1;
  Eigen::Vector3d sole_L = Eigen::Vector3d::Zero();  ///< sole centre (bottom face) in the link frame [m]
  int ankle_pitch = -1;
  int ankle_roll = -1;
};

/// What the controller reads at one control instant.
struct ControllerInput {
  double t = 0.0;                               ///< time [s]
  Eigen::VectorXd q, qd;                        ///< nv each (floating base first)
  std::vector<std::vector<ContactForce>> feet;  ///< measured contacts of each foot (same order as the feet)
};

/// What it computed (all in W, SI).
struct ControllerOutput {
  Eigen::VectorXd tau;          ///< nv joint torques (base entries 0) [N m]
  Eigen::VectorXd v_d;          ///< n_j desired joint rates [rad/s]
  CentroidalMomentum momentum;  ///< at the input state
  int rank = 0;                 ///< rank of the stance-consistent J_s (momentum controller while active, else 0)
  double null_residual = 0.0;   ///< max |J_s V| [kg m]
  bool friction_violation = false;  ///< |F_x| or |F_y| > mu N this step
  std::vector<double> ankle_a6;     ///< A6 torque of each stance foot's ankle-pitch joint [N m] (0 in flight)
  std::vector<int> stance;          ///< feet measured in contact (indices into feet)
};

/// Stateful controller (the previous joint rate for the eigenvector choice).
class PushController {
 public:
  /// `q_hold` (n_j): the posture held (the joints at the push start); `push_start` [s]; `support`: the feet
  /// the stance stands on (indices into `feet`), whose wrenches the CTC carries (measured contacts only
  /// decide the friction check and the logged quantities: switching the CTC's contact model on every touch
  /// of a sole edge would inject torque steps).
  PushController(const dyn::Model& model, ControllerKind kind, PushControlParams params,
                 std::vector<FootJoints> feet, Eigen::VectorXd q_hold, double push_start, std::vector<int> support);
  ControllerOutput step(const ControllerInput& in);
  ControllerKind kind() const { return kind_; }

 private:
  const dyn::Model* model_;
  dyn::Data data_;
  ControllerKind kind_;
  PushControlParams params_;
  std::vector<FootJoints> feet_;
  Eigen::VectorXd q_hold_, qd_prev_;
  std::vector<int> support_;
  double push_start_;
};

/// Kappa of the schedule at time t_rel after the push start (0 before it).
double kappa_at(const std::vector<KappaStep>& schedule, double t_rel);

/// A6 ankle torque about the ankle joint axis e_W through a_W for a foot carrying half the weight W/2 of a body
/// with CoM p_WG: tau = -e . sum_k (r_k - a) x f_k + e . ((c - a) x (0, 0, W/2)) [N m] (the contact moment as a
/// cross product, not the released code's dot product).
double ankle_torque_a6(const Eigen::Vector3d& e_W, const Eigen::Vector3d& a_W, const std::vector<ContactForce>& foot,
                       const Eigen::Vector3d& p_WG, double weight);

}  // namespace poise::ctrl
