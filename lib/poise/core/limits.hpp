#pragma once
// Documented limits on every input dimension, checked before any heavy work (README "Limits and hardening").
// One place, so that readers, builders, engines and the CLI agree and the README can list them.

#include <cstddef>

namespace poise::limits {

/// Contacts of one scene (given plus derived from terrain + feet). The stability engine is O(k²) per CG
/// for frictional contacts (O(k³) when all are frictionless); at k = 1024 one verdict takes about a minute
/// on one core and a few megabytes (bench/stability/RESULTS.md).
inline constexpr std::size_t max_contacts = 1024;

/// Size of any input file (scene, walker spec, model) [bytes], checked before it is read.
inline constexpr std::size_t max_input_bytes = 16u << 20;

/// Nesting depth of JSON arrays/objects (deeper input is an error, never a stack overflow).
inline constexpr std::size_t max_json_depth = 64;

/// Significant digits of one exact number in a scene (integer + fraction digits of a decimal, or of each
/// side of "a/b").
inline constexpr std::size_t max_number_digits = 1000;

/// |decimal exponent| of an exact number after moving the point to the end of its digits (1e400 and 1e-400
/// are accepted, 1e401 is not).
inline constexpr long max_decimal_exponent = 400;

/// Terms of one exact algebraic number (geom::Root: a rational plus one rational multiple per product of
/// square roots of the scene's square classes): a value combining more is refused, never a blow-up.
inline constexpr std::size_t max_algebraic_terms = 1024;

/// Element nesting depth of a URDF (XML) file, checked on the text before the XML parser sees it.
inline constexpr std::size_t max_xml_depth = 64;

/// Links (URDF <link> elements, DH table rows) of one model.
inline constexpr std::size_t max_model_links = 1024;

/// |x| of every number of a model file and of the dynamics options (q, qd, qdd, tau, gravity), so that the
/// recursions cannot overflow a double (products of a few such numbers stay below 1e308).
inline constexpr double max_model_abs = 1e9;

/// Steps of one walk (spec "steps", --steps).
inline constexpr int max_walk_steps = 100000;

/// Smallest integrator tolerances abs_tol, rel_tol and event_tol (below, double rounding makes the
/// adaptive step shrink without end).
inline constexpr double min_ode_tolerance = 1e-14;

/// Smallest integrator step cap max_dt [s].
inline constexpr double min_ode_max_dt = 1e-6;

/// Largest time limit t_max of one walking phase [s].
inline constexpr double max_ode_t_max = 1000.0;

/// Trajectory samples of one recorded walk (--svg): steps × 2 phases × t_max / sample_dt must not exceed it.
inline constexpr double max_walk_samples = 1e6;

/// Integrator steps of one walking phase (t_max / max_dt must not exceed it, and the adaptive integrator
/// gives up there).
inline constexpr double max_ode_steps = 1e7;

/// Cells of one gains search (kp values × kd values × hip rates).
inline constexpr double max_gains_cells = 1e6;

/// Coefficients of a polynomial curve (terrain piece or sole) minus one.
inline constexpr std::size_t max_polynomial_degree = 32;

/// Points of a cubic spline (terrain piece or sole), inline or from a CSV file.
inline constexpr std::size_t max_spline_points = 2000;

/// Size of a CSV profile file (x,y rows) read by the spline builder [bytes].
inline constexpr std::size_t max_csv_bytes = 1 << 20;

/// An exact algebraic number written as text ("1/2 - 3/5*sqrt(5)", geom/algebraic_parse.hpp): its
/// characters, its terms, and the digits of each radicand (numerator and denominator together, as the
/// rational is printed "p/q").
inline constexpr std::size_t max_algebraic_chars = 4096;
inline constexpr std::size_t max_algebraic_text_terms = 64;
inline constexpr std::size_t max_radicand_digits = 200;

/// Push experiments (spec poise-push/1, `poise push`):
/// simulated time of one run, and the push's start and duration [s];
inline constexpr double max_push_sim_duration = 60.0;
/// plant steps of one run (duration / plant step);
inline constexpr double max_push_plant_steps = 1e6;
/// each component and the norm of the push force [N];
inline constexpr double max_push_force = 1000.0;
/// controller rate [Hz] (at most this many control steps per simulated second) and its lower bound;
inline constexpr double max_push_control_rate = 10000.0;
inline constexpr double min_push_control_rate = 10.0;
/// steps of the kappa schedule, joints of the stance posture, characters of a string field;
inline constexpr std::size_t max_push_kappa_steps = 100;
inline constexpr std::size_t max_push_posture_joints = 64;
inline constexpr std::size_t max_push_text = 4096;
/// horizontal directions and worker threads of one --capacity run (each run there is cut to at most 1.6 s
/// simulated, so a capacity run is bounded by directions x 3 controllers x (bisection + bracketing) runs).
inline constexpr int max_push_directions = 360;
inline constexpr unsigned max_push_threads = 64;

}  // namespace poise::limits
