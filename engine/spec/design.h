// Co-design: design keys optimized jointly with the motion (the paper's
// Eq. 5, max over k and over q_a(t), taken literally). A run's `design` key
// names keys and bounds, e.g. {"spring.stiffness": [1000, 30000],
// "spring.activation_angle_deg": [-130, -50]}; the global search then moves
// those values together with the control points, and the result holds the
// optimal values beside the motion.
//
// Design keys (DesignKeyNames): spring.stiffness (N/m),
// spring.activation_angle_deg (deg), spring.r_knee and spring.r_ankle (m),
// and `masses` [lo, hi] (kg): the four link masses are free, each weight w_i
// in [lo, hi], and the realized masses m_i = M w_i / sum(w) keep the run's
// total M fixed (so a realized mass can leave [lo, hi] a little; the stored
// values are the realized ones). The leg (docs/leg.md): leg.trunk,
// leg.thigh, leg.calf, leg.heel, leg.toe (m); leg.thigh_fraction, thigh /
// (thigh + calf) at the run's own thigh + calf; leg.foot_length (m), heel +
// toe at the run's own heel : toe. A designed leg starts from the run's
// q_start, which must stand on it (a candidate whose start posture does not
// is infeasible, MODEL.md §7).
//
// Scales: every design coordinate is searched in normalized units,
// u = kDesignSpan (v - lo) / (hi - lo) in [0, kDesignSpan], so that one
// CMA-ES step size serves control points (rad) and design values alike:
// kDesignSpan = pi, about the working range of a joint's control points.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/spec/run_spec.h"

namespace jumpsweep {

inline constexpr double kDesignSpan = 3.14159265358979323846;

// One coordinate of a run's design space, in the key's own unit.
struct DesignCoordinate {
  std::string name;  // a design key, or masses.trunk / .thigh / .calf / .foot
  double lo = 0, hi = 0;
};

// Keys a run may name in `design`.
const std::vector<std::string>& DesignKeyNames();

// The coordinates of spec.design, in order (masses: trunk, thigh, calf, foot).
std::vector<DesignCoordinate> DesignCoordinates(const RunSpec& spec);

// The spec's own values of its design coordinates, clamped into the bounds:
// where the local starts sit and the first restarts' means start.
std::vector<double> NominalDesign(const RunSpec& spec);

// The spec at `values` (one per coordinate, clamped into the bounds), with
// its design cleared: a plain run of that design.
RunSpec DesignedSpec(const RunSpec& spec, const std::vector<double>& values);

// The spec with each named value (as DesignValues gives them, realized
// masses included) set as is, and its design cleared: a stored result's
// design reproduced exactly (no clamping, no renormalization).
RunSpec ApplyDesignValues(const RunSpec& spec,
                          const std::vector<std::pair<std::string, double>>& values);

// A stored design (a results row's design_json: {coordinate: value}) applied
// to its run's spec: the run of that design, when it names exactly spec's
// coordinates with finite numbers; nullopt otherwise (a damaged row).
std::optional<RunSpec> SpecAtStoredDesign(const RunSpec& spec, const nlohmann::json& design);

// The realized values of spec.design's coordinates in `designed` (a
// DesignedSpec of it), named: what a result stores.
std::vector<std::pair<std::string, double>> DesignValues(const RunSpec& spec,
                                                         const RunSpec& designed);

// The value of design coordinate `name` in a resolved spec (its unit).
double DesignCoordinateValue(const RunSpec& spec, const std::string& name);

// The unit of design coordinate `name`: its run key's (run_keys.h), kg for
// masses.*, m for leg.foot_length, "" for leg.thigh_fraction.
std::string DesignUnit(const std::string& name);

// `donor`'s values of spec's design coordinates, clamped into spec's bounds:
// where a replay of donor's winner on spec sits.
std::vector<double> DesignOfDonor(const RunSpec& spec, const RunSpec& donor);

// Normalized search coordinates <-> values (see kDesignSpan).
double ToSearchUnits(const DesignCoordinate& c, double value);
double FromSearchUnits(const DesignCoordinate& c, double u);

}  // namespace jumpsweep
