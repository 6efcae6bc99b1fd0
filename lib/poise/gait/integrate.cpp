#include "poise/gait/integrate.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint.hpp>

#include "poise/core/check.hpp"
#include "poise/core/interrupt.hpp"
#include "poise/core/limits.hpp"

namespace poise::gait {

namespace odeint = boost::numeric::odeint;

namespace {
bool crosses(double g0, double g1, Crossing dir) {
  const bool up = g0 < 0 && g1 >= 0;
  const bool down = g0 > 0 && g1 <= 0;
  switch (dir) {
    case Crossing::Up:
      return up;
    case Crossing::Down:
      return down;
    case Crossing::Any:
      return up || down;
  }
  return false;
}
}  // namespace


OdeResult integrate_until_event(
    const OdeRhs& rhs, double t0, const OdeState& x0, const std::vector<OdeEvent>& events,
    const OdeOptions& opt, const std::function<bool(double t, const OdeState& x)>& abort_if,
    const std::function<void(double t_old, double t_new,
                             const std::function<void(double, OdeState&)>& interp)>& on_step) {
  using Stepper = odeint::runge_kutta_dopri5<OdeState>;
  auto dense = odeint::make_dense_output(opt.abs_tol, opt.rel_tol, opt.max_dt, Stepper());
  auto system = [&rhs](const OdeState& x, OdeState& dxdt, double t) { rhs(x, dxdt, t); };
  dense.initialize(x0, t0, std::min(1e-4, opt.max_dt));

  OdeResult res;
  std::vector<double> g_prev(events.size());
  for (std::size_t k = 0; k < events.size(); ++k) {
    g_prev[k] = events[k].g(t0, x0);
  }
  const std::function<void(double, OdeState&)> interp = [&dense](double t, OdeState& x) {
    dense.calc_state(t, x);
  };

  while (true) {
    const auto [t_old, t_new] = dense.do_step(system);
    ++res.steps;
    check_interrupt();  // one relaxed atomic load per step
    // the adaptive step may shrink far below max_dt where the tolerances cannot be met
    POISE_CHECK_ARG(res.steps <= limits::max_ode_steps,
                    "integrator: more than " + std::to_string(static_cast<long long>(limits::max_ode_steps)) +
                        " steps in one phase (tolerances abs_tol/rel_tol too tight for this motion)");
    const OdeState& x_new = dense.current_state();

    // earliest event in this step, located on the interpolant
    int fired = -1;
    double t_fired = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < events.size(); ++k) {
      const double g_new = events[k].g(t_new, x_new);
      if (crosses(g_prev[k], g_new, events[k].direction)) {
        const auto& ev = events[k];
        auto f = [&](double t) {
          OdeState x;
          dense.calc_state(t, x);
          return ev.g(t, x);
        };
        std::uintmax_t iters = 200;
        const double tol_t = opt.event_tol;
        auto tol = [tol_t](double a, double b) { return std::abs(b - a) <= tol_t; };
        const auto bracket = boost::math::tools::toms748_solve(f, t_old, t_new, g_prev[k], g_new, tol, iters);
        bool ok = true;
        if (ev.accept) {
          OdeState x_root;
          dense.calc_state(bracket.second, x_root);
          ok = ev.accept(bracket.second, x_root);
        }
        if (ok && bracket.second < t_fired) {
          t_fired = bracket.second;
          fired = static_cast<int>(k);
        }
      }
      g_prev[k] = g_new;
    }
    if (fired >= 0) {
      if (on_step) {
        on_step(t_old, t_fired, interp);
      }
      res.event = fired;
      res.t = t_fired;
      dense.calc_state(t_fired, res.x);
      return res;
    }
    if (on_step) {
      on_step(t_old, t_new, interp);
    }
    if (abort_if && abort_if(t_new, x_new)) {
      res.event = -2;
      res.t = t_new;
      res.x = x_new;
      return res;
    }
    if (t_new - t0 >= opt.t_max) {
      res.event = -1;
      res.t = t_new;
      res.x = x_new;
      return res;
    }
  }
}

}  // namespace poise::gait
