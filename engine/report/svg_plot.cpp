#include "engine/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/report/format.h"
#include "engine/report/html_text.h"

namespace jumpsweep::report {
namespace {

constexpr double kWidth = 480, kHeight = 300;                        // px
constexpr double kLeft = 60, kRight = 120, kTop = 30, kBottom = 45;  // margins, px
const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

std::string SvgLinePlot(const std::string& title, const std::string& x_label,
                        const std::string& y_label, const std::vector<double>& x,
                        const std::vector<Series>& series) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (double v : x) {
    if (std::isfinite(v)) x0 = std::min(x0, v), x1 = std::max(x1, v);
  }
  for (const Series& s : series) {
    for (double v : s.y) {
      if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
    }
  }
  if (!(x1 > x0)) x0 = 0, x1 = 1;
  if (!(y1 >= y0)) y0 = 0, y1 = 1;
  if (y1 == y0) y0 -= 0.5, y1 += 0.5;
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  const auto px = [&](double v) { return kLeft + (v - x0) / (x1 - x0) * pw; };
  const auto py = [&](double v) { return kTop + (y1 - v) / (y1 - y0) * ph; };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\""
      << kHeight << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<title>" << HtmlEscape(title) << "</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kWidth / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\">"
      << HtmlEscape(title) << "</text>\n"
      << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
  if (y0 < 0 && y1 > 0) {
    svg << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + pw << "\" y1=\"" << Num(py(0))
        << "\" y2=\"" << Num(py(0)) << "\" stroke=\"#bbb\" stroke-dasharray=\"3 3\"/>\n";
  }
  // Tick labels at the ends of each range.
  svg << "<text x=\"" << kLeft << "\" y=\"" << kTop + ph + 14 << "\" text-anchor=\"middle\">"
      << Short(x0) << "</text>\n<text x=\"" << kLeft + pw << "\" y=\"" << kTop + ph + 14
      << "\" text-anchor=\"middle\">" << Short(x1) << "</text>\n<text x=\"" << kLeft - 4
      << "\" y=\"" << kTop + ph << "\" text-anchor=\"end\">" << Short(y0) << "</text>\n<text x=\""
      << kLeft - 4 << "\" y=\"" << kTop + 4 << "\" text-anchor=\"end\">" << Short(y1)
      << "</text>\n<text x=\"" << kLeft + pw / 2 << "\" y=\"" << kHeight - 8
      << "\" text-anchor=\"middle\">" << HtmlEscape(x_label) << "</text>\n<text x=\"14\" y=\""
      << kTop + ph / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " << kTop + ph / 2
      << ")\">" << HtmlEscape(y_label) << "</text>\n";
  for (size_t s = 0; s < series.size(); ++s) {
    const char* color = kColors[s % (sizeof kColors / sizeof *kColors)];
    std::string d;
    bool pen_down = false;
    for (size_t i = 0; i < x.size() && i < series[s].y.size(); ++i) {
      const double v = series[s].y[i];
      if (!std::isfinite(v) || !std::isfinite(x[i])) {
        pen_down = false;
        continue;
      }
      d += (pen_down ? "L" : "M") + Num(px(x[i])) + " " + Num(py(v));
      pen_down = true;
    }
    svg << "<path d=\"" << d << "\" fill=\"none\" stroke=\"" << color
        << "\" stroke-width=\"1.5\"/>\n";
    const double ly = kTop + 10 + 16 * s;
    svg << "<line x1=\"" << kLeft + pw + 10 << "\" x2=\"" << kLeft + pw + 28 << "\" y1=\"" << ly
        << "\" y2=\"" << ly << "\" stroke=\"" << color << "\" stroke-width=\"2\"/>\n<text x=\""
        << kLeft + pw + 32 << "\" y=\"" << ly + 4 << "\">" << HtmlEscape(series[s].name)
        << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace jumpsweep::report
