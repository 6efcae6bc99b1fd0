#pragma once
// A push experiment: a standing biped in MuJoCo (the plant), a push on the base, a controller from
// poise::ctrl at its own rate (zero-order hold over the plant steps), the statics link, a log of every
// quantity the figures need and the outcome (recovered or fell, recovery time, peak CoM excursion, minimum
// VZMP margin, friction violations).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/ctrl/push_controller.hpp"
#include "poise/dyn/model.hpp"
#include "poise/sim/collision_box.hpp"
#include "poise/sim/mjcf.hpp"

namespace poise::sim {

enum class StanceKind { double_level, single, two_planes };
/// "double", "single", "two_planes".
std::string to_string(StanceKind kind);

/// Everything a run needs (the spec format poise-push/1 fills it; lib/poise/sim/README.md).
struct PushScenario {
  std::string name;
  dyn::Model model;                            ///< floating-base model
  std::vector<CollisionBox> soles;             ///< one per foot, order of `feet`
  std::vector<CollisionBox> parts;             ///< the other bodies' boxes (fall detection)
  std::vector<ctrl::FootJoints> feet;          ///< foot links and ankle joints
  StanceKind stance = StanceKind::double_level;
  std::map<std::string, double> posture;       ///< joint name -> angle [rad] (others 0)
  int lifted_foot = -1;                        ///< single/two_planes: index of the lifted (or box) foot
  double delta_z = 0.05;                       ///< two_planes: box top height [m]
  double ground_friction = 0.5, box_friction = 0.7;  ///< [-]
  Eigen::Vector3d f_push_W = Eigen::Vector3d::Zero();  ///< push force on the base CoM [N]
  double push_start = 1.0, push_duration = 0.1;         ///< [s]
  /// Where the push acts: the base body's CoM, or the origin of the base link frame (where PyBullet's
  /// applyExternalForce in LINK_FRAME at position 0 puts it; in biped12 that origin is at sole height).
  enum class PushPoint { base_com, base_origin } push_point = PushPoint::base_com;
  ctrl::ControllerKind controller = ctrl::ControllerKind::momentum;
  ctrl::PushControlParams params;              ///< gains, schedule (params.control_period = 1 / rate)
  double duration = 3.0;                       ///< simulated time [s]
  double plant_step_max = 0.002;               ///< plant step bound [s]; the step is period / ceil(period / bound)
  double fall_height_ratio = 0.6;              ///< fell: base-body CoM below this fraction of its initial height
  double fall_tilt = 0.785398163397448;        ///< fell: base tilt above this [rad]
  double recovery_threshold = 0.02;            ///< recovered momentum: |L_xy| below this [kg m/s]
  bool statics = true;                         ///< evaluate the exact equilibrium strip (statics link)
};

/// One logged control instant (W, SI).
struct PushSample {
  double t = 0.0;
  Eigen::Vector3d p_WG, v_WG, L_W, k_G_W;      ///< CoM, its velocity, linear and angular momentum
  Eigen::VectorXd q;                           ///< nv (stick figures)
  Eigen::VectorXd tau;                         ///< n_j joint torques [N m]
  Eigen::VectorXd v_d;                         ///< n_j desired joint rates [rad/s]
  std::vector<double> ankle_a6;                ///< A6 torque per foot [N m]
  Eigen::Vector2d vzmp_coded = Eigen::Vector2d::Zero(), vzmp = Eigen::Vector2d::Zero();  ///< [m] (W xy)
  std::vector<Eigen::Vector2d> support;        ///< support polygon (VHP polygon with two planes) [m]
  double margin = 0.0;                         ///< signed distance of vzmp to `support` [m] (> 0 inside)
  bool has_vzmp = false;                       ///< some normal force
  double base_height = 0.0, tilt = 0.0;        ///< base-body CoM height [m], base tilt [rad]
  Eigen::Vector3d f_contact_W = Eigen::Vector3d::Zero();  ///< total contact force [N]
  bool friction_violation = false;
  int rank = 0;
  std::optional<bool> in_strip;                ///< statics link: CoM strictly inside the exact strip
  std::vector<Eigen::Vector3d> contacts_W;     ///< sole contact points [m]
};

/// Outcome of a run.
struct PushResult {
  std::string name, controller, stance;
  bool recovered = false;
  std::string fall_reason;        ///< "", "base height", "tilt", "contact of <part>" or "simulation"
  double fall_time = -1.0;        ///< [s]
  double recovery_time = -1.0;    ///< first time after the push end from which |L_xy| stays below threshold [s after push start]
  double peak_com_excursion = 0.0;  ///< max horizontal distance of the CoM from its position at the push start [m]
  double min_vzmp_margin = 0.0;     ///< min over samples with a VZMP of the margin [m]
  int friction_violations = 0;      ///< control steps with |F_x| or |F_y| > mu N
  double statics_left_at = -1.0;    ///< first time the CoM left the exact strip [s] (-1: never)
  int statics_samples_out = 0;      ///< samples with the CoM not strictly inside
  double impulse = 0.0;             ///< |F| duration [N s]
  double mass = 0.0;                ///< [kg]
  double com_height = 0.0;          ///< CoM height at the push start [m]
  double plant_step = 0.0;          ///< [s]
  double final_time = 0.0;          ///< [s]
  std::vector<PushSample> samples;  ///< one per control step (when logging)
  std::vector<Eigen::Vector2d> initial_support;  ///< support polygon at the push start
};

/// Initial standing state of the scenario (q, qd = 0), the box when two_planes, the held posture.
struct InitialStance {
  Eigen::VectorXd q;                 ///< nv
  std::optional<PlaneBox> box;
  double base_height = 0.0;          ///< height of the base body's CoM [m]
};
InitialStance initial_stance(const PushScenario& scenario);

/// Runs the scenario. `log`: keep every control sample. `stop_at_fall`: end the run at a fall.
PushResult run_push(const PushScenario& scenario, bool log = true, bool stop_at_fall = true);

}  // namespace poise::sim
