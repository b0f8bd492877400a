// Settings of the global stage (engine/search/): restarted CMA-ES on the
// double simulation, ranked feasibility first, then the LM polish of its best
// distinct candidates. Plain data: the run spec holds them.
#pragma once

namespace jumpsweep {

struct SearchSettings {
  int evaluations = 40000;   // simulations of the global stage (0: none)
  double sigma0 = 0.5;       // initial CMA-ES step size, rad
  int popsize = 24;          // first restart's population (0: 4 + floor(3 ln n) = 12)
  int polish = 4;            // distinct CMA-ES candidates refined by LM
  double penalty = 3;        // m of fitness per unit of graded violation (0: feasibility first)
};

}  // namespace jumpsweep
