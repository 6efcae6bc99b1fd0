#pragma once
// Multibody model (immutable description) and data (per-call workspace) for tree-type systems with
// revolute and prismatic joints, a fixed or floating base (theory/dynamics.md §2). Model/Data split as in
// STYLE.md: algorithms are free functions f(model, data, ...).
//
// Conventions: every link i has one joint; its link frame has the joint axis through its origin O_i (the
// DeNOC reference point, theory §2.1 choice (b)). All Data quantities are in the world frame W, SI units.
// Generalized coordinates: one per link in link order (parents before children).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace poise::dyn {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

enum class JointType { revolute, prismatic };

/// One link of the tree with the joint that connects it to its parent.
struct Link {
  std::string name;        ///< link name
  std::string joint_name;  ///< joint name (used for MJCF and --joints)
  int parent = -1;         ///< parent link index, -1 = the base (world or fixed base)
  JointType type = JointType::revolute;
  /// Placement of the link frame relative to the parent link frame at q = 0 (rotation, origin [m]).
  Eigen::Matrix3d R_PL = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_PL = Eigen::Vector3d::Zero();
  /// Unit joint axis in the link frame; it passes through the link-frame origin.
  Eigen::Vector3d axis_L = Eigen::Vector3d::UnitZ();
  double mass = 0.0;                                          ///< [kg]
  Eigen::Vector3d com_L = Eigen::Vector3d::Zero();            ///< centre of mass in the link frame [m]
  Eigen::Matrix3d inertia_C_L = Eigen::Matrix3d::Zero();      ///< inertia about the COM, link axes [kg m^2]
  bool actuated = true;        ///< false for passive joints (informative only)
  bool floating_base = false;  ///< one of the 6 joints of a floating base (x, y, z, rz, ry, rx)
};

/// Immutable tree model. Build it with add_link / add_floating_base, then call finalize().
struct Model {
  std::string name;
  std::vector<Link> links;                             ///< parents before children
  std::vector<std::vector<int>> children;              ///< filled by finalize()
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};          ///< gravity acceleration in W [m/s^2]
  int num_floating = 0;                                ///< 6 with a floating base, else 0

  int nv() const { return static_cast<int>(links.size()); }
};

/// What is unphysical about a rotational inertia about the COM [kg m^2] — not finite, not symmetric, a
/// negative principal moment (not positive semi-definite), or principal moments violating the triangle
/// inequalities I1 + I2 >= I3 — or "" when it is physical (tolerance 1e-9 of the largest moment).
/// `triangle` = false skips the triangle inequalities (positive semi-definiteness is always required).
std::string inertia_problem(const Eigen::Matrix3d& I_C, bool triangle = true);

/// Appends a link; its parent must already exist (parent < index). Returns the index. Throws
/// poise::InvalidArgument on a bad parent, a non-unit axis, a negative or non-finite mass, an inertia that is
/// not positive semi-definite (inertia_problem without the triangle inequalities: readers check those with
/// their policy) or a non-finite placement.
int add_link(Model& model, Link link);

/// Appends a 6-dof floating base (prismatic x, y, z along W, then revolute z, y', x'' — intrinsic ZYX Euler
/// angles) whose last joint carries `body` (its mass, COM, inertia and name). The base must be added first,
/// before any other link. Returns the index of the body link (5).
int add_floating_base(Model& model, Link body);

/// Checks the model and fills Model::children. Throws poise::InvalidArgument when inconsistent.
void finalize(Model& model);

/// Total mass [kg].
double total_mass(const Model& model);

/// Per-call workspace and results. Sizes are set by make_data(model).
struct Data {
  // placements (forward_kinematics)
  std::vector<Eigen::Matrix3d> R_WL;   ///< link-frame orientation in W
  std::vector<Eigen::Vector3d> p_WO;   ///< link origin O_i in W [m]
  std::vector<Eigen::Vector3d> e_W;    ///< joint axis in W (unit)
  std::vector<Eigen::Vector3d> d_W;    ///< COM offset C_i - O_i in W [m]
  std::vector<Eigen::Matrix3d> I_C_W;  ///< inertia about the COM in W axes [kg m^2]
  // motion (recursions)
  std::vector<Eigen::Vector3d> w_W, v_W, wd_W, a_W;  ///< omega, v_O, omega-dot, a_O (classical) in W
  std::vector<Eigen::Vector3d> n_W, f_W;  ///< wrench transmitted through joint i onto link i, about O_i
  // composite bodies (generalized_inertia)
  std::vector<Eigen::Matrix3d> composite_inertia_W;       ///< J_c: composite inertia about the W origin [kg m^2]
  std::vector<Eigen::Vector3d> composite_first_moment_W;  ///< s_c = sum(m c) of the subtree in W [kg m]
  std::vector<double> composite_mass;                     ///< m_c: mass of the subtree [kg]
  // articulated bodies (forward_dynamics, the U D U^T recursion)
  std::vector<Matrix6d> articulated_inertia;       ///< M_a: articulated inertia about O_i
  std::vector<Vector6d> articulated_axis_wrench;   ///< psi_i = M_a p_i
  std::vector<Vector6d> articulated_bias_wrench;   ///< eta_i: reduced wrenches of the subtree about O_i
  std::vector<Vector6d> joint_rate_twist;          ///< mu_i = p_i qdd_i + A mu_parent (twist rate from qdd)
  Eigen::VectorXd articulated_joint_inertia;       ///< mhat_i = p_i^T psi_i: the diagonal D of I = U D U^T
  Eigen::VectorXd reduced_joint_force;             ///< phihat_i = phi_i - p_i^T eta_i
  // results (nv): filled by the algorithm named in the comment
  Eigen::VectorXd tau;             ///< inverse_dynamics: joint torques/forces [N m or N]
  Eigen::VectorXd joint_reaction;  ///< inverse_dynamics: JARF, joint-axis reaction [N] (moment [N m] if prismatic)
  Eigen::VectorXd qdd;             ///< forward dynamics: accelerations [rad/s^2 or m/s^2]
  Eigen::MatrixXd mass_matrix;     ///< generalized_inertia: GIM I (nv x nv, symmetric)
  Eigen::MatrixXd reaction_inertia_matrix;             ///< generalized_inertia: RIM I_r (nv x nv)
  Eigen::MatrixXd convective_inertia_matrix;           ///< convective_inertia: MCI C (Saha's COM form)
  Eigen::MatrixXd reaction_convective_inertia_matrix;  ///< convective_inertia: RMCI C_r
  Eigen::VectorXd scratch;
};

/// Workspace sized for `model`.
Data make_data(const Model& model);

/// Placements of all links at configuration q (nv). Fills R_WL, p_WO, e_W, d_W, I_C_W.
void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q);

/// Velocities (omega, v_O) of all links; needs forward_kinematics first.
void forward_velocities(const Model& model, Data& data, const Eigen::VectorXd& qd);

/// True when link `a` is an ancestor of (or equal to) link `b`.
bool is_ancestor(const Model& model, int a, int b);

}  // namespace poise::dyn
