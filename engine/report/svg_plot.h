// A line plot as a standalone SVG document (drawn from stored samples; no
// physics here).
#pragma once

#include <string>
#include <vector>

namespace jumpsweep::report {

struct Series {
  std::string name;
  std::vector<double> y;  // one per x; non-finite values (NULL samples) are gaps
};

// An SVG of `series` against `x`, with axes, tick labels at the ends of each
// range, and a legend. Width and height are set, so an <img> of it has a
// natural size.
std::string SvgLinePlot(const std::string& title, const std::string& x_label,
                        const std::string& y_label, const std::vector<double>& x,
                        const std::vector<Series>& series);

}  // namespace jumpsweep::report
