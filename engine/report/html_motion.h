// The run page's picture of the motion, as data for assets/report.js, which
// draws from the stored samples (no physics here; the figure's geometry is
// stick_figure.h, repeated in report.js) a film strip of key frames and an
// animation of every step.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/model/robot_model.h"
#include "engine/report/stick_figure.h"
#include "engine/store/report_reads.h"

namespace jumpsweep::report {

// The run's stored time series in step order (empty when none is stored).
std::vector<MotionSample> LoadMotionSamples(const store::ReportReads& reads,
                                            const std::string& key);

// The figure's model for a run's spec: its own leg (leg.* keys) and
// variant, at its winning design for a co-design run (`design_json`, the
// results column: {coordinate: value}); for a spec this binary cannot
// resolve, Table I's lengths and the spec's "robot" (otherwise conventional).
RobotModel FigureModel(const nlohmann::json& spec, const std::string& design_json = "");

// What the page's script needs beyond the time series to draw the figure,
// null with fewer than 2 samples:
//   {"leg_m": {a, b, c, d, heel, toe, f},  the figure's lengths, m (stick_figure.h)
//    "spring": "thigh" | "calf" | null,    the spring's upper end (biarticular,
//                                          monoarticular) or no spring
//    "n": the samples drawn (the figure stops before a step without a pose),
//    "slow_motion": kSlowMotion,
//    "extent_mm": [x0, x1, z0, z1],        every figure point and the COM over
//                                          the motion, the ground z = 0 included, mm
//    "keys": {start, crouch, takeoff, apex, end}}   FindKeyFrames, step indices
// The film strip shows the key frames (take-off left out without a jump,
// takeoff -1) at 150 px per m; the animation plays every step in a loop at
// 1/kSlowMotion speed at 320 px per m, with the spring only while engaged,
// the heel and toe normal forces as arrows, the COM path and dot, a time bar.
nlohmann::json MotionData(const RobotModel& m, const std::vector<MotionSample>& samples,
                          const KeyFrames& keys);

inline constexpr double kSlowMotion = 5;

}  // namespace jumpsweep::report
