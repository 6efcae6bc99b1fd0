#pragma once
// The second-order stability verdict of scene-format.md for one CG (statics.md §3, §4.5, §6.3).
//
// Motion modes are enumerated by their geometry, not by subsets of contacts: a first-order motion keeps a
// persisting set S whose constraint rows (normal row for every contact of S, plus the tangent row of a
// frictional one, which rolls) are independent and leave a nonzero twist space. Rows live in ℝ³, so S is
//   • one frictional contact (the pole fixed at its point),
//   • one frictionless contact (a line constraint: a two-parameter family of twists), or
//   • two frictionless contacts with distinct normal lines (the pole at their intersection, or a
//     translation when the lines are parallel);
// every larger independent set immobilises the body. Contacts whose constraints coincide along the motion
// (same pole, tight at first order) are merged into the mode's persisting set and reported once (ModeKey).
// With k_f frictional and k_0 frictionless contacts (k = k_f + k_0) that is at most k + k_0(k_0 − 1)/2
// persisting sets, each evaluated in O(k) (first order, non-penetration of the others) plus one exact
// 2-variable LP over the contacts tight along the motion (expected linear): O(k² + k_0² k) per CG.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "poise/stability/dynamic_criterion.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/second_order.hpp"

namespace poise::stability {

/// The verdicts of scene-format.md ("What tools must answer").
enum class Stability { Stable, Unstable, Critical, None };

/// "stable", "unstable", "critical", "none".
std::string to_string(Stability s);

/// Identity of a motion mode (what its name says, as data).
struct ModeKey {
  enum class Family {
    Single,          ///< one motion direction (up to a positive factor)
    TwoParameter,    ///< the two-parameter family of one frictionless contact (poles on its normal)
    CriticalMember,  ///< the spin about the body curve's centre of curvature in that family
  };
  Family family = Family::Single;
  std::vector<std::size_t> persisting;  ///< contacts kept (rolling or sliding), ascending
  std::vector<std::size_t> lifting;     ///< contacts separating at first order, ascending
  std::vector<std::size_t> grazing;     ///< frictional contacts tight at first order but slipping, ascending
  std::optional<Point2> pole_W;         ///< the velocity pole; nullopt for a translation or a family
  /// the pole when it is irrational (scene with irrational contact points or normals); then pole_W is nullopt
  std::optional<geom::RootPoint> pole_root;
};
bool operator==(const ModeKey& a, const ModeKey& b);
bool operator<(const ModeKey& a, const ModeKey& b);

/// One admissible motion mode that the verdict examined (a rolling contact, a four-bar, a pivot-and-lift, ...).
struct MotionMode {
  ModeKey key;                           ///< identity (modes are matched by key, never by name)
  std::string name;                      ///< for people, e.g. "roll on c1", "four-bar c1-c2", "pivot about c2 lifting c1"
  std::vector<std::size_t> persisting;   ///< indices of the contacts that persist in this mode
  std::optional<Point2> pole_W;          ///< velocity pole O in W [m]; nullopt when at infinity (translation)
  std::optional<Point2> inflection_pole_W;  ///< O + J, the inflection pole, in W [m], when the circle exists
  std::optional<geom::Circle2> inflection_circle_W;  ///< circle on diameter O(O+J), exact centre, squared radius
  std::optional<Point2> J_g_W;           ///< second intersection of the CG's load line with the circle [m]
  /// On a scene with irrational curvature terms (kinematic_disturbance.hpp scene_field) the same data
  /// exactly there: the inflection pole, the circle's centre and squared radius, J_g, and the pole of the
  /// critical member (the body's centre of curvature). The rational fields above are then set only where
  /// the value is rational.
  std::optional<geom::RootPoint> inflection_pole_root, inflection_centre_root, J_g_root, pole_root;
  std::optional<geom::Root> inflection_radius_squared_root;
};

/// Full verdict for one CG (all exact).
struct StabilityVerdict {
  Point2 p_WG;                  ///< the CG examined, in W [m]
  EquilibriumVerdict equilibrium;
  Stability stability = Stability::None;
  std::string reason;           ///< which admissible motion lowers the CG, or why no equilibrium / why critical
  std::vector<std::string> neutral;  ///< exact symmetries (e.g. "slide along c1-c2 (horizontal flat ground)")
  std::vector<MotionMode> modes;     ///< the motion modes used, with their inflection circles
  /// margins (statics.md §6.1), when defined: distance to the strip ends [m] (exact squared distance stored),
  /// s_lim − s [m] along the load line, smallest eigenvalue of the second-order form (may be irrational:
  /// given as a double for people, never used for the verdict)
  std::optional<FT> strip_margin_squared;
  /// the same exactly when a strip bound is irrational (then strip_margin_squared is set only if it is
  /// rational)
  std::optional<geom::Root> strip_margin_squared_root;
  std::optional<FT> s_lim_minus_s;
  std::optional<geom::Root> s_lim_minus_s_root;  ///< s_lim − s exactly (scene with irrational curvature)
  std::optional<double> min_eigenvalue;

  /// Which direction of which persisting set a second-order sample belongs to; it does not depend on the
  /// CG's position along its load line.
  struct SampleKey {
    enum class Direction {
      Plus,            ///< +basis of a one-dimensional twist space
      Minus,           ///< −basis
      FirstOrder,      ///< a direction lowering the CG at first order
      ZeroPlus,        ///< +perp(g) in a twist plane: the first order vanishes
      ZeroMinus,       ///< −perp(g)
      Conforming,      ///< a family with a conforming contact
      Sector,          ///< a sector (piece) of a two-parameter family
      SectorEdgeU,     ///< its first edge
      SectorEdgeW,     ///< its second edge
      SectorDoubleRoot,  ///< the double root of its form
    };
    std::vector<std::size_t> persisting;  ///< the persisting set enumerated, ascending
    Direction direction = Direction::Plus;
    std::size_t piece = 0;                ///< sector index for the Sector* directions
  };
  /// Second-order data of every admissible direction on which the first order vanishes, for region
  /// computations and tests. dim 1: `value` = V̈/W along the direction (twist normalised as in `basis`);
  /// dim 2: `form` = (A, B, C) of V̈/W = A a² + 2B ab + C b² on a sector of the mode's twist plane.
  struct SecondOrderSample {
    SampleKey key;
    int dim = 1;
    FT value = FT(0);
    std::array<FT, 3> form{};
    /// value/form exactly on a scene with irrational curvature terms (value/form then hold 0)
    std::optional<geom::Root> value_root;
    std::optional<std::array<geom::Root, 3>> form_root;
  };
  std::vector<SecondOrderSample> second_order;
  /// Index into `modes` of the motion named in `reason` (lowering, or limiting at second order).
  std::optional<std::size_t> deciding_mode;
  /// The criterion that decided the verdict.
  Criterion criterion = Criterion::Kinematic;
  /// Dynamic criterion: for which inertia it decided ("every positive mass and rotational inertia", or the
  /// scene's I_G); empty for the kinematic criterion.
  std::string inertia_basis;
};

/// Second-order stability verdict at the CG p_WG [m, W] (scene.p_WG is ignored).
/// \param[in] scene  contacts, loads (gravity, applied forces) in W.
/// \param[in] p_WG   the CG in W [m].
/// \return  the verdict of scene-format.md: admissible motions (at least one contact persists; persisting
///          frictional contacts roll, frictionless ones may slide; the others separate; none penetrates)
///          are enumerated by their persisting set S; on each, the first order V̇ = g·ξ and, where it
///          vanishes, the second order V̈ = min over the second-order contact conditions (an exact LP in the
///          twist rate) are decided exactly (statics.md §3, §4.5, §6.3).
/// \throws poise::InvalidArgument for interpenetrating curves, corner/corner or line/line contacts, or more
///          than limits::max_contacts contacts.
/// \note    exact (in the scene's field of square roots, scene_field, when arcs of rational radius sit on
///          normals of irrational length, of any number of square classes, or contact points or normal
///          directions are irrational: Contact::p_root, Contact::n_root, then the poles and inflection data
///          are in the *_root fields; certified numbers never read p_WC / n_W of such contacts);
///          min_eigenvalue is a double for people only.
StabilityVerdict stability_at(const Scene& scene, const Point2& p_WG);

/// Same, with a precomputed equilibrium region of the scene.
StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG);

/// The verdict under the chosen criterion (Kinematic: the overloads above). Dynamic: `unstable` when some
/// start from rest is realizable (dynamic_realizability.hpp; for the scene's `inertia`, or for some positive
/// inertia when it has none); otherwise the second-order test of the first-order neutral motions whose
/// separating contacts can be unloaded (the kept contacts alone hold the body), the first-order lowering
/// motions being unable to start.
/// \throws poise::InvalidArgument as above; Dynamic also for more than max_dynamic_contacts contacts.
StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG,
                              Criterion criterion);

/// Same, with the equilibrium verdict already known: equilibrium_at(scene, region, G') for any G' on the
/// same load line s(G') = s(p_WG) (the equilibrium verdict and its witness depend on the CG only through s).
/// The stability region uses it to compute one witness per line instead of one per sampled CG.
StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG,
                              Criterion criterion, const EquilibriumVerdict& equilibrium);

/// The part of the verdict computation that does not depend on the CG, computed once per scene: the twist
/// rows and curvature terms of the contacts, the persisting sets and their twist spaces. For verdicts at
/// many CGs of one scene (the stability region); not thread-safe (one per thread). Keeps a reference to
/// the scene, which must outlive it.
class VerdictContext {
 public:
  /// \throws poise::InvalidArgument as stability_at.
  explicit VerdictContext(const Scene& scene);
  ~VerdictContext();
  VerdictContext(VerdictContext&&) noexcept;
  VerdictContext& operator=(VerdictContext&&) noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  friend StabilityVerdict stability_at(VerdictContext&, const EquilibriumRegion&, const Point2&, Criterion,
                                       const EquilibriumVerdict&);
};

/// The verdict at p_WG from a prepared context of the scene (equal to stability_at(scene, region, p_WG,
/// criterion) with `equilibrium` = equilibrium_at on the same load line).
StabilityVerdict stability_at(VerdictContext& context, const EquilibriumRegion& region, const Point2& p_WG,
                              Criterion criterion, const EquilibriumVerdict& equilibrium);

bool operator<(const StabilityVerdict::SampleKey& a, const StabilityVerdict::SampleKey& b);
bool operator==(const StabilityVerdict::SampleKey& a, const StabilityVerdict::SampleKey& b);

/// Values of s(G) = L × G [N m] at which the first-order part of some motion mode changes sign or
/// vanishes identically (candidate boundaries of the stability region inside the equilibrium region; the
/// gradient of V in twist coordinates is affine in s alone). Unsorted, may contain duplicates and values
/// outside the equilibrium region.
/// \throws poise::InvalidArgument on irrational contact points or normals (use first_order_breakpoints_root).
std::vector<FT> first_order_breakpoints(const Scene& scene);

/// The same for any scene, exactly: irrational on irrational contact points or normals (in scene_field),
/// [N m].
std::vector<geom::Root> first_order_breakpoints_root(const Scene& scene);

}  // namespace poise::stability
