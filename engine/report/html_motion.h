// The run page's picture of the motion, drawn from the stored samples (no
// physics here; the figure's geometry is stick_figure.h): a film strip of
// key frames and a SMIL animation of every step, both inline SVG (no
// script, nothing fetched).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/model/robot_model.h"
#include "engine/report/stick_figure.h"
#include "engine/store/store.h"

namespace jumpsweep::report {

// The run's stored time series in step order (empty when none is stored).
std::vector<MotionSample> LoadMotionSamples(store::Store& store, const std::string& key);

// The figure's model for a run's spec: its own leg (leg.* keys) and
// variant, at its winning design for a co-design run (`design_json`, the
// results column: {coordinate: value}); for a spec this binary cannot
// resolve, Table I's lengths and the spec's "robot" (otherwise conventional).
RobotModel FigureModel(const nlohmann::json& spec, const std::string& design_json = "");

// Five panels (start, deepest crouch, take-off, apex, end; take-off left out
// without a jump), each a small SVG at one scale over the whole motion's
// extent with the ground, the COM path and the COM at that step, the time in
// its caption. HTML (a <div class="film">).
std::string MotionFilmStrip(const RobotModel& m, const std::vector<MotionSample>& samples,
                            const KeyFrames& keys);

// An SVG (class "motion") that plays the motion in a loop at 1/kSlowMotion
// speed: the figure, the spring (only while engaged), the heel and toe
// normal forces as arrows, the COM path and a moving COM dot, and a time
// bar. Every step is a frame up to 100 frames (longer motions every n-th
// step); the figure is interpolated between frames.
std::string MotionAnimation(const RobotModel& m, const std::vector<MotionSample>& samples);

inline constexpr double kSlowMotion = 5;

}  // namespace jumpsweep::report
