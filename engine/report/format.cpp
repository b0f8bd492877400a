#include "engine/report/format.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "engine/result/status.h"

namespace jumpsweep::report {
namespace {

std::string MdCell(const Cell& c) { return c.engine + " (paper " + c.paper + ")"; }

std::string RenderMd(const Grid& g) {
  std::ostringstream out;
  out << "### " << g.title << "\n\n";
  out << "| " << g.corner << " |";
  for (const auto& c : g.columns) out << " " << c << " |";
  out << "\n|---|";
  for (size_t i = 0; i < g.columns.size(); ++i) out << "---|";
  out << "\n";
  for (size_t r = 0; r < g.row_labels.size(); ++r) {
    out << "| " << g.row_labels[r] << " |";
    for (const Cell& c : g.cells[r]) out << " " << MdCell(c) << " |";
    out << "\n";
  }
  out << "\n";
  for (const auto& n : g.notes) out << "- " << n << "\n";
  return out.str();
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Header comment lines start with "# "; then one row per paper row with an
// engine and a paper column per paper column.
std::string RenderCsv(const Grid& g) {
  std::ostringstream out;
  out << "# " << g.title << "\n";
  for (const auto& n : g.notes) out << "# " << n << "\n";
  out << CsvField(g.corner);
  for (const auto& c : g.columns) out << "," << CsvField(c + " engine") << "," << CsvField(c + " paper");
  out << "\n";
  for (size_t r = 0; r < g.row_labels.size(); ++r) {
    out << CsvField(g.row_labels[r]);
    for (const Cell& c : g.cells[r]) out << "," << CsvField(c.engine) << "," << CsvField(c.paper);
    out << "\n";
  }
  return out.str();
}

std::string TexEscape(const std::string& s) {
  const std::string theta0 = "θ0", degree = "°";  // multi-byte in UTF-8
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, theta0.size(), theta0) == 0) {
      out += "$\\theta_0$";
      i += theta0.size() - 1;
    } else if (s.compare(i, degree.size(), degree) == 0) {
      out += "$^\\circ$";
      i += degree.size() - 1;
    } else if (std::string("&%$#_{}").find(s[i]) != std::string::npos) {
      out += std::string("\\") + s[i];
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string RenderTex(const Grid& g) {
  std::ostringstream out;
  out << "% " << g.title << "\n";
  out << "\\begin{tabular}{l|" << std::string(g.columns.size(), 'c') << "}\n\\hline\n";
  out << TexEscape(g.corner);
  for (const auto& c : g.columns) out << " & " << TexEscape(c);
  out << " \\\\\n\\hline\n";
  for (size_t r = 0; r < g.row_labels.size(); ++r) {
    out << TexEscape(g.row_labels[r]);
    for (const Cell& c : g.cells[r]) out << " & " << TexEscape(MdCell(c));
    out << " \\\\\n";
  }
  out << "\\hline\n\\end{tabular}\n";
  for (const auto& n : g.notes) out << "\\par\\noindent " << TexEscape(n) << "\n";
  return out.str();
}

}  // namespace

const std::vector<std::string>& FormatNames() {
  static const std::vector<std::string> names = {"md", "csv", "tex"};
  return names;
}

std::string Render(const Grid& g, const std::string& format) {
  if (format == "md") return RenderMd(g);
  if (format == "csv") return RenderCsv(g);
  if (format == "tex") return RenderTex(g);
  throw std::invalid_argument("unknown report format '" + format + "' (md, csv or tex)");
}

bool IsMark(const std::string& engine) {
  const std::optional<RunStatus> s = ParseRunStatus(engine);
  return engine == kMissing || (s && (*s == RunStatus::kInfeasible || *s == RunStatus::kFailed)) ||
         engine.rfind("n/a", 0) == 0;
}

bool IsNotPerformed(const std::string& engine) {
  const std::string np = kNotPerformed;
  return engine.size() > np.size() && engine.compare(engine.size() - np.size(), np.size(), np) == 0;
}

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string Short(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace jumpsweep::report
