// A run's data for the HTML report: one JSON object in its own script file
// runs/<key12>.js (`jumpsweepRun({...});`, loaded with <script src>, so a
// page opening from file:// reads it with nothing fetched), from which the
// report's shared script assets/report.js draws the run page's time-series
// plots, phase timeline, film strip and animation, and a comparison page
// (html_compare.h) overlays several runs. The series are rounded for
// plotting (EncodeSeries); full precision stays in the database
// (`jumpsweep export`).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/store/report_reads.h"

namespace jumpsweep::report {

// Significant digits of a series' largest magnitude kept for plotting.
inline constexpr int kPlotDigits = 4;

// The characters of an encoded series' steps (base64url's): the first 32
// end a number, the last 32 continue it.
inline constexpr char kSeriesDigits[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

// `y` for plotting: {"e": e, "d": "..."}. Every value is rounded to the
// decimal place 10^e of the kPlotDigits-th significant digit of the series'
// largest |y| (or a coarser one at which every value is exact: e = -3 for
// times in steps of 5 ms, e = 0 for whole numbers), as the integer q_k, the
// value q_k x 10^e; "d" holds the steps q_k - q_(k-1) (q_(-1) = 0), one
// after another, each zigzag-coded (0, -1, 1, -2, ... as 0, 1, 2, 3, ...)
// and written 5 bits a character of kSeriesDigits, low bits first (the
// scheme of the encoded-polyline format: a smooth motion takes one or two
// characters a step). A run of r >= 3 zero steps is "~" and r (unsigned, 5
// bits a character as above). A non-finite value (a NULL sample) is "." and
// leaves q as it was.
nlohmann::json EncodeSeries(const std::vector<double>& y);

// The run's data, null without at least 2 stored samples:
//   {"label": RunLabel(spec), "value_m": performance_m (m) as text to 4 decimals, or null,
//    "t": series (t_s),
//    "series": {samples column: series, ...}   the columns plotted and the pose,
//    "figure": MotionData (html_motion.h) or null,
//    "phases": PhaseTimeline (html_phase_timeline.h) or null}
// `spec`: the canonical spec; `result`: the run's results row (or none).
nlohmann::json RunPageData(const store::ReportReads& reads, const std::string& key,
                           const nlohmann::json& spec, const store::Table& result);

// A run in a few words for a legend: its task and robot, the spring's
// "k=" (N/m) and "θ0=" (deg) unless conventional or free (co-design: the spec's are
// only where the search starts), the mass set unless "paper",
// "co-design" when it has free design keys, the seed unless 0.
std::string RunLabel(const nlohmann::json& spec);

// `data` as the text of its script file runs/<key12>.js:
// `jumpsweepRun(<data>);` (assets/report.js defines jumpsweepRun, and
// knows the run by the file's name, document.currentScript).
std::string RunDataFile(const nlohmann::json& data);

}  // namespace jumpsweep::report
