#include "poise/sim/push_scenario.hpp"

#include <algorithm>
#include <cmath>

#include "poise/core/check.hpp"
#include "poise/ctrl/centroidal_momentum.hpp"
#include "poise/sim/plant.hpp"
#include "poise/sim/statics_link.hpp"

namespace poise::sim {

namespace {

int joint_index(const dyn::Model& model, const std::string& name) {
  for (int i = model.num_floating; i < model.nv(); ++i) {
    if (model.links[i].joint_name == name) return i;
  }
  return -1;
}

// lowest sole corner height of a foot [m]
double sole_bottom(const CollisionBox& sole, const dyn::Data& data) {
  double z = 1e300;
  for (const Eigen::Vector3d& c : sole_corners_W(sole, data)) z = std::min(z, c.z());
  return z;
}

}  // namespace

std::string to_string(StanceKind kind) {
  switch (kind) {
    case StanceKind::double_level: return "double";
    case StanceKind::single: return "single";
    case StanceKind::two_planes: return "two_planes";
  }
  return "?";
}


InitialStance initial_stance(const PushScenario& sc) {
  const dyn::Model& model = sc.model;
  POISE_CHECK_ARG(model.num_floating == 6, "a floating-base model");
  POISE_CHECK_ARG(sc.soles.size() == 2 && sc.feet.size() == 2, "two feet");
  dyn::Data data = dyn::make_data(model);
  InitialStance st;
  // joint posture, and for two planes the lifted-leg angles scaled by s so that its sole lands on the box top
  const auto posture = [&](double s) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv());
    for (const auto& [name, angle] : sc.posture) {
      const int j = joint_index(model, name);
      POISE_CHECK_ARG(j >= 0, "posture joint '" + name + "' is not a joint of the model");
      const bool lifted_leg = sc.lifted_foot >= 0 && dyn::is_ancestor(model, j, sc.feet[sc.lifted_foot].link);
      q[j] = lifted_leg ? s * angle : angle;
    }
    return q;
  };
  const bool two = sc.stance == StanceKind::two_planes;
  if (sc.stance != StanceKind::double_level) {
    POISE_CHECK_ARG(sc.lifted_foot == 0 || sc.lifted_foot == 1, "a lifted foot (0 or 1)");
  }
  const auto lift = [&](double s) {
    dyn::forward_kinematics(model, data, posture(s));
    return sole_bottom(sc.soles[sc.lifted_foot], data) - sole_bottom(sc.soles[1 - sc.lifted_foot], data);
  };
  double s = 1.0;
  if (two) {
    POISE_CHECK_ARG(sc.delta_z > 0.0, "box height delta_z > 0");
    double lo = 0.0, hi = 1.0;
    while (lift(hi) < sc.delta_z && hi < 4.0) hi *= 1.5;
    POISE_CHECK_ARG(lift(hi) >= sc.delta_z && lift(lo) <= sc.delta_z,
                    "the lifted-leg posture cannot place the sole at delta_z");
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (lift(mid) < sc.delta_z ? lo : hi) = mid;
    }
    s = 0.5 * (lo + hi);
  }
  st.q = posture(s);
  dyn::forward_kinematics(model, data, st.q);
  // base height: the supporting sole (both in double stance) touches z = 0
  double bottom = 1e300;
  for (int k = 0; k < 2; ++k) {
    if (sc.stance == StanceKind::double_level || k != sc.lifted_foot) {
      bottom = std::min(bottom, sole_bottom(sc.soles[k], data));
    }
  }
  st.q[2] = -bottom;
  dyn::forward_kinematics(model, data, st.q);
  st.base_height = (data.p_WO[5] + data.d_W[5]).z();
  if (two) {
    dyn::forward_kinematics(model, data, st.q);
    const std::vector<Eigen::Vector3d> c = sole_corners_W(sc.soles[sc.lifted_foot], data);
    Eigen::Vector2d lo = c[0].head<2>(), hi = lo;
    for (const auto& p : c) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
    PlaneBox box;
    box.center_W = Eigen::Vector3d(0.5 * (lo + hi).x(), 0.5 * (lo + hi).y(), sc.delta_z);
    box.half_xy = 0.5 * (hi - lo) + Eigen::Vector2d(0.01, 0.01);
    box.friction = sc.box_friction;
    st.box = box;
  }
  return st;
}


PushResult run_push(const PushScenario& sc, bool log, bool stop_at_fall) {
  const dyn::Model& model = sc.model;
  const int nb = model.num_floating, nj = model.nv() - nb;
  POISE_CHECK_ARG(sc.params.control_period > 0.0 && sc.plant_step_max > 0.0, "positive rates");
  POISE_CHECK_ARG(sc.push_start + sc.push_duration <= sc.duration, "the push ends before the end of the run");
  const InitialStance st = initial_stance(sc);

  // plant: floor, box, soles and the other bodies' boxes
  MjcfWorld world;
  const int substeps = static_cast<int>(std::ceil(sc.params.control_period / sc.plant_step_max - 1e-9));
  world.timestep = sc.params.control_period / substeps;
  world.floor_friction = sc.ground_friction;
  world.box = st.box;
  world.soles = sc.soles;
  world.parts = sc.parts;
  Plant plant(model, world);
  plant.reset(st.q, Eigen::VectorXd::Zero(model.nv()));

  std::vector<int> support;
  for (int k = 0; k < 2; ++k) {
    if (sc.stance != StanceKind::single || k != sc.lifted_foot) support.push_back(k);
  }
  ctrl::PushController controller(model, sc.controller, sc.params, sc.feet, st.q.tail(nj), sc.push_start, support);
  dyn::Data data = dyn::make_data(model);
  const double mass = dyn::total_mass(model), g = model.gravity_W.norm();

  PushResult res;
  res.name = sc.name;
  res.controller = ctrl::to_string(sc.controller);
  res.stance = to_string(sc.stance);
  res.mass = mass;
  res.plant_step = world.timestep;
  res.min_vzmp_margin = 1e300;
  const int steps = static_cast<int>(std::llround(sc.duration / sc.params.control_period));
  const double push_end = sc.push_start + sc.push_duration;
  int push_steps = 0;
  double last_above = -1.0;
  Eigen::Vector3d c_start = Eigen::Vector3d::Zero();
  bool have_start = false;
  const int forward = 1;

  for (int k = 0; k <= steps; ++k) {
    const double t = k * sc.params.control_period;
    // sensors
    ctrl::ControllerInput in;
    in.t = t;
    in.q = plant.q();
    in.qd = plant.qd();
    in.feet.assign(sc.feet.size(), {});
    const std::vector<PlantContact> contacts = plant.contacts();
    std::string part_contact;
    for (const PlantContact& c : contacts) {
      if (c.sole >= 0) {
        in.feet[c.sole].push_back({c.p_W, c.f_W});
      } else if (part_contact.empty()) {
        part_contact = c.part >= 0 ? sc.parts[c.part].urdf_link : std::string("robot");
      }
    }
    if (!in.q.allFinite() || !in.qd.allFinite()) {
      res.fall_reason = "simulation";
      res.fall_time = t;
      break;
    }
    const ctrl::ControllerOutput out = controller.step(in);
    const ctrl::CentroidalMomentum& cm = out.momentum;

    // sample: support polygon (VHP polygon when the feet touch different planes), VZMP, margin
    PushSample s;
    s.t = t;
    s.p_WG = cm.p_WG;
    s.v_WG = cm.v_WG;
    s.L_W = cm.L_W;
    s.k_G_W = cm.k_G_W;
    s.tau = out.tau.tail(nj);
    s.v_d = out.v_d;
    s.ankle_a6 = out.ankle_a6;
    s.rank = out.rank;
    s.friction_violation = out.friction_violation;
    dyn::forward_kinematics(model, data, in.q);
    s.base_height = (data.p_WO[5] + data.d_W[5]).z();
    s.tilt = std::acos(std::clamp(data.R_WL[5](2, 2), -1.0, 1.0));
    std::vector<ctrl::ContactForce> all;
    std::vector<StaticsContact> statics;
    bool box_contact = false, floor_contact = false;
    for (const PlantContact& c : contacts) {
      if (c.sole < 0) continue;
      all.push_back({c.p_W, c.f_W});
      s.f_contact_W += c.f_W;
      s.contacts_W.push_back(c.p_W);
      statics.push_back({c.p_W, c.plane == 1 ? sc.box_friction : sc.ground_friction});
      (c.plane == 1 ? box_contact : floor_contact) = true;
    }
    std::vector<Eigen::Vector2d> pts;
    for (const auto& c : all) {
      pts.push_back(box_contact && floor_contact ? ctrl::vhp_projection(cm.p_WG, c.p_WC, 0.0)
                                                 : Eigen::Vector2d(c.p_WC.head<2>()));
    }
    s.support = ctrl::convex_hull_xy(pts);
    if (s.f_contact_W.z() > 0.0 && !s.support.empty()) {
      s.has_vzmp = true;
      s.vzmp_coded = ctrl::vzmp_coded(all);
      s.vzmp = ctrl::vzmp_consistent(all, 0.0);
      s.margin = ctrl::polygon_margin(s.support, s.vzmp);
      res.min_vzmp_margin = std::min(res.min_vzmp_margin, s.margin);
    }
    if (sc.statics && (k % 4 == 0) && !statics.empty()) {
      s.in_strip = com_in_equilibrium_strip(statics, cm.p_WG, mass, g, forward) == CGAL::ON_BOUNDED_SIDE;
      if (!*s.in_strip) {
        ++res.statics_samples_out;
        if (res.statics_left_at < 0.0) res.statics_left_at = t;
      }
    }
    if (out.friction_violation) ++res.friction_violations;
    if (!have_start && t >= sc.push_start) {
      c_start = cm.p_WG;
      have_start = true;
      res.com_height = cm.p_WG.z();
      res.initial_support = s.support;
    }
    if (have_start) {
      res.peak_com_excursion = std::max(res.peak_com_excursion, (cm.p_WG - c_start).head<2>().norm());
    }
    if (t >= push_end && cm.L_W.head<2>().norm() >= sc.recovery_threshold) last_above = t;
    if (log) s.q = in.q;
    if (log) res.samples.push_back(std::move(s));
    res.final_time = t;

    // fall: base height, tilt, or a contact other than the soles
    if (res.fall_reason.empty()) {
      if ((data.p_WO[5] + data.d_W[5]).z() < sc.fall_height_ratio * st.base_height) {
        res.fall_reason = "base height";
      } else if (res.samples.empty() ? false : res.samples.back().tilt > sc.fall_tilt) {
        res.fall_reason = "tilt";
      } else if (!part_contact.empty()) {
        res.fall_reason = "contact of " + part_contact;
      } else if (plant.warnings() > 0) {
        res.fall_reason = "simulation";
      }
      if (!log && res.fall_reason.empty() &&
          std::acos(std::clamp(data.R_WL[5](2, 2), -1.0, 1.0)) > sc.fall_tilt) {
        res.fall_reason = "tilt";
      }
      if (!res.fall_reason.empty()) {
        res.fall_time = t;
        if (stop_at_fall) break;
      }
    }
    if (k == steps) break;

    // plant steps under a zero-order hold of the torques; the push on the base over [start, start + duration)
    for (int i = 0; i < substeps; ++i) {
      const double tp = t + i * world.timestep;
      const bool pushing = tp >= sc.push_start - 1e-9 && tp < push_end - 1e-9;
      if (pushing) ++push_steps;
      if (pushing && sc.push_point == PushScenario::PushPoint::base_origin) {
        dyn::forward_kinematics(model, data, plant.q());
        plant.step(out.tau, sc.f_push_W, data.p_WO[5]);
      } else {
        plant.step(out.tau, pushing ? sc.f_push_W : Eigen::Vector3d::Zero());
      }
    }
  }
  res.impulse = sc.f_push_W.norm() * push_steps * world.timestep;
  res.recovered = res.fall_reason.empty();
  if (res.recovered && res.final_time >= push_end) {
    if (last_above < res.final_time - 1e-12) {
      res.recovery_time = (last_above < 0.0 ? push_end : last_above + sc.params.control_period) - sc.push_start;
    }
  }
  if (res.min_vzmp_margin > 1e299) res.min_vzmp_margin = 0.0;
  return res;
}

}  // namespace poise::sim
