// The motion that holds the start squat: q_final set to q_start and every
// free control point at q_start, so the joints never move (rad). The tests
// of statics use it (simulate, MuJoCo, validate, other legs).
#pragma once

#include <vector>

#include "engine/spec/run_spec.h"

namespace jumpsweep::testing {

inline std::vector<double> HoldMotion(RunSpec* s) {
  s->sim.q_final = s->sim.q_start;
  std::vector<double> x;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < s->sim.layout.num_free; ++i) x.push_back(s->sim.q_start[j]);
  return x;
}

}  // namespace jumpsweep::testing
