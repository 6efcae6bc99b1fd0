// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's EigenSolver (Hessenberg reduction); clang has no
// such warning (and warns about the unknown group)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "poise/gait/limit_cycle.hpp"

#include <algorithm>
#include <cmath>

#include "poise/core/check.hpp"

namespace poise::gait {

bool step_map(const Walker& walker, const Eigen::VectorXd& x, const StepOptions& opt, int k,
              Eigen::VectorXd& x_next, std::vector<StepRecord>& records) {
  StepOptions o = opt;
  o.record = false;
  records.clear();
  WalkState s = from_section(walker, x);
  for (int i = 0; i < k; ++i) {
    // translation invariant: every step may start at the origin
    const StepOutcome out = walker_step(walker, s, Eigen::Vector2d::Zero(), o, 0.0, i);
    if (out.fall != FallReason::None) {
      return false;
    }
    records.push_back(out.record);
    s = WalkState{out.record.theta_plus, out.record.theta_dot_plus};
  }
  x_next = to_section(walker, s);
  return true;
}


namespace {
bool jacobian(const Walker& walker, const Eigen::VectorXd& x, const LimitCycleOptions& opt, Eigen::MatrixXd& J) {
  const int n = static_cast<int>(x.size());
  J.resize(n, n);
  std::vector<StepRecord> rec;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd xp = x, xm = x, fp, fm;
    xp(i) += opt.fd_step;
    xm(i) -= opt.fd_step;
    if (!step_map(walker, xp, opt.step, opt.period, fp, rec) ||
        !step_map(walker, xm, opt.step, opt.period, fm, rec)) {
      return false;
    }
    J.col(i) = (fp - fm) / (2 * opt.fd_step);
  }
  return true;
}
}  // namespace


LimitCycle find_limit_cycle(const Walker& walker, const WalkState& guess, const LimitCycleOptions& options) {
  LimitCycleOptions opt = options;
  opt.step.ode.event_tol = std::min(opt.step.ode.event_tol, opt.event_tol);
  LimitCycle lc;
  if (!is_translation_invariant(walker)) {
    lc.applicable = false;
    lc.message = "no period-one cycle: on a circular ground the step map depends on the position";
    return lc;
  }
  WalkState start = guess;
  if (opt.warmup_steps > 0) {
    const WalkResult w = walk(walker, guess, opt.warmup_steps, opt.step);
    start = w.starts.back();
  }
  POISE_CHECK_ARG(opt.period >= 1, "the period of a cycle is at least one step");
  Eigen::VectorXd x = to_section(walker, start), fx;
  std::vector<StepRecord> rec;
  for (lc.iterations = 0; lc.iterations < opt.max_iterations; ++lc.iterations) {
    if (!step_map(walker, x, opt.step, opt.period, fx, rec)) {
      lc.message = "the walker falls from the current Newton iterate";
      return lc;
    }
    const Eigen::VectorXd r = fx - x;
    lc.residual = r.lpNorm<Eigen::Infinity>();
    if (lc.residual < opt.tolerance) {
      break;
    }
    Eigen::MatrixXd J;
    if (!jacobian(walker, x, opt, J)) {
      lc.message = "the walker falls near the current Newton iterate";
      return lc;
    }
    const Eigen::MatrixXd A = J - Eigen::MatrixXd::Identity(x.size(), x.size());
    Eigen::VectorXd dx = A.fullPivLu().solve(-r);
    // damped step: halve until the residual decreases (or 1/64)
    double s = 1;
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd xn = x + s * dx, fn;
      if (step_map(walker, xn, opt.step, opt.period, fn, rec) &&
          (fn - xn).lpNorm<Eigen::Infinity>() < lc.residual) {
        break;
      }
      s /= 2;
    }
    x += s * dx;
  }
  if (lc.residual >= opt.tolerance) {
    lc.message = "Newton did not converge (residual " + std::to_string(lc.residual) + ")";
    return lc;
  }
  lc.converged = true;
  lc.x = x;
  lc.state = from_section(walker, x);
  lc.steps = rec;
  lc.step = rec.front();
  for (const auto& r : rec) {
    lc.period += r.time;
  }
  if (!jacobian(walker, x, opt, lc.jacobian)) {
    lc.converged = false;
    lc.message = "the walker falls near the fixed point";
    return lc;
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(lc.jacobian, false);
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    lc.floquet.push_back(es.eigenvalues()(i));
  }
  std::sort(lc.floquet.begin(), lc.floquet.end(),
            [](const auto& a, const auto& b) { return std::abs(a) > std::abs(b); });
  lc.max_abs = lc.floquet.empty() ? 0 : std::abs(lc.floquet.front());
  lc.stable = lc.max_abs < 1;
  return lc;
}

CycleStatistics cycle_statistics(const LimitCycle& lc) {
  POISE_CHECK_ARG(!lc.steps.empty() && lc.period > 0, "cycle statistics need a cycle with steps");
  CycleStatistics t;
  const double k = static_cast<double>(lc.steps.size());
  double work_repo = 0, work_hip_abs = 0, work_hip = 0;
  for (const auto& s : lc.steps) {
    t.length += s.length;
    t.mean_step_length += s.length / k;
    work_repo += s.work_repo;
    work_hip_abs += s.work_hip_abs;
    work_hip += s.work_hip;
    t.clearance = std::max(t.clearance, s.clearance);
    t.hip_vx_min = std::min(t.hip_vx_min, s.hip_vx_min);
    t.hip_vx_max = std::max(t.hip_vx_max, s.hip_vx_max);
  }
  t.mean_speed = t.length / lc.period;
  t.power_repo = work_repo / lc.period;
  t.power_hip = work_hip_abs / lc.period;
  t.hip_work_per_step = work_hip / k;
  return t;
}

}  // namespace poise::gait
