// Why a CMA-ES restart ended: a criterion of Cmaes itself (Hansen 2016,
// B.3), or a limit the global search set. Stored as its name in a global
// row's `termination` (beside the LM rows' Ceres termination types).
#pragma once

namespace jumpsweep::search {

enum class SearchStop {
  kNone,            // still running
  kTolX,            // sigma max sqrt(C_ii) < tol_x
  kTolFun,          // the best fitness improved by < tol_fun over the history window
  kCondition,       // cond(C) > max_condition
  kNoEffect,        // a step left the mean unchanged
  kBudget,          // the run's evaluation budget is spent
  kRestartBudget,   // search.restart_budget
  kStagnation,      // search.stagnation_m
};

// "tol_x", "tol_fun", "condition", "no_effect", "budget", "restart budget",
// "stagnation" ("" for kNone).
const char* SearchStopName(SearchStop stop);

}  // namespace jumpsweep::search
