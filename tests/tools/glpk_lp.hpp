#pragma once
// Test-only helper: the per-CG equilibrium LP that peer tools use, solved by GLPK's simplex in doubles.
// Shares no code with lib/ (the library never links GLPK).
#include <glpk.h>

#include <algorithm>
#include <vector>

namespace poise::test {

/// One generator of contact forces: direction (ex, ey) of a friction-cone edge and its moment m = C × e.
struct LpEdge {
  double ex, ey, m;
};

/// min p + q  s.t.  Σ α e = (Rx, Ry),  Σ α m − p + q = target,  α, p, q ≥ 0.
/// Returns the optimal moment residual (≥ 0), −1 when the force balance alone is infeasible, −2 on solver
/// trouble.
inline double lp_moment_residual(const std::vector<LpEdge>& edges, double Rx, double Ry, double target) {
  const int k = static_cast<int>(edges.size());
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  glp_add_rows(lp, 3);
  glp_set_row_bnds(lp, 1, GLP_FX, Rx, Rx);
  glp_set_row_bnds(lp, 2, GLP_FX, Ry, Ry);
  glp_set_row_bnds(lp, 3, GLP_FX, target, target);
  glp_add_cols(lp, k + 2);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int j = 1; j <= k + 2; ++j) {
    glp_set_col_bnds(lp, j, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp, j, j > k ? 1.0 : 0.0);
  }
  for (int j = 1; j <= k; ++j) {
    const LpEdge& e = edges[static_cast<std::size_t>(j - 1)];
    const double v[3] = {e.ex, e.ey, e.m};
    for (int r = 1; r <= 3; ++r) {
      ia.push_back(r);
      ja.push_back(j);
      ar.push_back(v[r - 1]);
    }
  }
  ia.push_back(3), ja.push_back(k + 1), ar.push_back(-1.0);
  ia.push_back(3), ja.push_back(k + 2), ar.push_back(1.0);
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;
  double result = -2.0;
  const int rc = glp_simplex(lp, &parm);
  const int status = glp_get_status(lp);
  if (rc == 0 && status == GLP_OPT) {
    result = std::max(0.0, glp_get_obj_val(lp));
  } else if (rc == 0 && status == GLP_NOFEAS) {
    result = -1.0;
  }
  glp_delete_prob(lp);
  return result;
}

}  // namespace poise::test
