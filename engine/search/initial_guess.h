// Initial guesses for the free control points (MODEL.md §5), joint-major
// (3 x num_free, rad).
//   linear:      evenly spaced on the line q_start -> q_final: a slow stand-up.
//   hold-extend: the first half at q_start, the rest at q_final: hold, then extend.
//   sequenced:   hip and knee extend first, the ankle plantar-flexes late: the
//                family that stretches a biarticular spring.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/spline/joint_splines.h"

namespace jumpsweep {

enum class InitialGuess { kLinear, kHoldExtend, kSequenced };

// "linear", "hold-extend", "sequenced"; throws std::invalid_argument otherwise.
InitialGuess InitialGuessByName(const std::string& name);
const char* InitialGuessName(InitialGuess g);

std::vector<double> MakeInitialGuess(InitialGuess g, const SplineLayout& layout,
                                     const std::array<double, 3>& q_start,
                                     const std::array<double, 3>& q_final);

// countermovement: hold-extend with the held half at the deepest squat, hip
// and knee at their joint limits (pi, -pi rad) and the ankle the one that
// puts the COM (foot flat) where q_start has it along the foot; the ankle
// of q_start if none does. The family of the tallest jumps found (the COM
// low and late, the push long).
std::vector<double> CountermovementGuess(const RobotModel& model, const SplineLayout& layout,
                                         const std::array<double, 3>& q_start,
                                         const std::array<double, 3>& q_final);

// Start `index` of a multi-start: 0, 1, 2 are the three guesses; further
// starts perturb guess (index mod 3) uniformly by up to `amplitude_rad`,
// clipped to the joint limits (kJointLower, kJointUpper), from a generator seeded by `seed` and index.
std::vector<double> MakeStart(int index, uint64_t seed, double amplitude_rad,
                              const SplineLayout& layout, const std::array<double, 3>& q_start,
                              const std::array<double, 3>& q_final);

}  // namespace jumpsweep
