#pragma once
// ODE integration with event location: Boost.Odeint runge_kutta_dopri5 with dense output; events are
// located by root finding (TOMS 748) on the dense-output interpolant to a time tolerance (1e-10 s default).

#include <array>
#include <functional>
#include <vector>

namespace poise::gait {

/// Largest state of any walker phase (kneed phase 1: 6 states + 4 work integrals).
constexpr int kMaxState = 10;
using OdeState = std::array<double, kMaxState>;

/// dx/dt = f(x, t); unused trailing entries must get derivative 0.
using OdeRhs = std::function<void(const OdeState& x, OdeState& dxdt, double t)>;

/// Direction of a zero crossing of an event function.
enum class Crossing { Up, Down, Any };

/// Event g(t, x) = 0 crossed in the given direction.
struct OdeEvent {
  std::function<double(double t, const OdeState& x)> g;
  Crossing direction = Crossing::Any;
  /// optional filter: a located crossing whose state fails it is ignored (e.g. foot scuffing)
  std::function<bool(double t, const OdeState& x)> accept;
};

/// Tolerances and limits.
struct OdeOptions {
  double abs_tol = 1e-10;    ///< absolute error per step
  double rel_tol = 1e-10;    ///< relative error per step
  double max_dt = 0.01;      ///< largest step, so that no double crossing is missed [s]
  double event_tol = 1e-10;  ///< width of the bracket of a located event [s]
  double t_max = 3.0;        ///< give up after this time (measured from t0) [s]
};

/// Outcome of integrate_until_event.
struct OdeResult {
  int event = -1;       ///< index of the event that fired; −1 time limit; −2 aborted by the predicate
  double t = 0;         ///< time of the event (right end of the root bracket), or of the stop
  OdeState x{};         ///< state at t (dense-output interpolant at events)
  long steps = 0;       ///< accepted integrator steps
};

/// Integrates from (t0, x0) until the first event (earliest crossing), the time limit, or `abort_if` holds
/// at the end of an accepted step. `on_step(t_old, t_new, interp)` is called after each accepted step with
/// an interpolation function (for sampling trajectories and extrema); it may be empty.
OdeResult integrate_until_event(
    const OdeRhs& rhs, double t0, const OdeState& x0, const std::vector<OdeEvent>& events,
    const OdeOptions& opt, const std::function<bool(double t, const OdeState& x)>& abort_if,
    const std::function<void(double t_old, double t_new,
                             const std::function<void(double, OdeState&)>& interp)>& on_step);

}  // namespace poise::gait
