#include "engine/opt/linear_program.h"

#include <glpk.h>

#include <memory>
#include <vector>

namespace jumpsweep {

LpSolution SolveLinearProgram(const LinearProgram& lp) {
  const int n = static_cast<int>(lp.c.size()), m = static_cast<int>(lp.b.size());
  std::unique_ptr<glp_prob, void (*)(glp_prob*)> P(glp_create_prob(), glp_delete_prob);
  glp_set_obj_dir(P.get(), GLP_MAX);
  glp_add_cols(P.get(), n);
  for (int j = 0; j < n; ++j) {
    const double lo = lp.lower(j), hi = lp.upper(j);
    glp_set_col_bnds(P.get(), j + 1, lo < hi ? GLP_DB : GLP_FX, lo, lo < hi ? hi : lo);
    glp_set_obj_coef(P.get(), j + 1, lp.c(j));
  }
  if (m > 0) {
    glp_add_rows(P.get(), m);
    std::vector<int> ia{0}, ja{0};
    std::vector<double> ar{0.0};
    ia.reserve(1 + m * n);
    ja.reserve(1 + m * n);
    ar.reserve(1 + m * n);
    for (int i = 0; i < m; ++i) {
      glp_set_row_bnds(P.get(), i + 1, GLP_UP, 0.0, lp.b(i));
      for (int j = 0; j < n; ++j) {
        if (lp.A(i, j) == 0.0) continue;
        ia.push_back(i + 1);
        ja.push_back(j + 1);
        ar.push_back(lp.A(i, j));
      }
    }
    glp_load_matrix(P.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  }
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.meth = GLP_DUALP;  // dual simplex, primal if it fails
  LpSolution s;
  const int ret = glp_simplex(P.get(), &parm);
  const int status = glp_get_status(P.get());
  if (ret != 0 || status != GLP_OPT) {
    s.status = ret != 0 ? "simplex failed (code " + std::to_string(ret) + ")"
                        : (status == GLP_NOFEAS ? "no feasible point" : "status " + std::to_string(status));
    return s;
  }
  s.solved = true;
  s.x.resize(n);
  for (int j = 0; j < n; ++j) s.x(j) = glp_get_col_prim(P.get(), j + 1);
  s.objective = glp_get_obj_val(P.get());
  return s;
}

bool LinearProgramsAreReentrant() { return glp_config("TLS") != nullptr; }

}  // namespace jumpsweep
