#include "engine/report/format.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace jumpsweep::report {
namespace {

std::string NumberText(const Entry& e) {
  return e.digits == kShortest ? Short(e.number) : Fixed(e.number, e.digits);
}

const char* UnitSuffix(Unit unit) {
  switch (unit) {
    case Unit::kSecond: return " s";
    case Unit::kMinute: return " min";
    default: return "";  // m, kg: the table's heading says so; a ratio has none
  }
}

std::string NotAvailableText(const Entry& e) {
  switch (e.why) {
    case Entry::Why::kNoOkCell: return "n/a (no ok cell)";
    case Entry::Why::kOperand: return "n/a (" + e.operand + " " + KindName(e.operand_kind) + ")";
    case Entry::Why::kZeroBelow: return "n/a (" + e.operand + " is 0)";
    default: return "n/a";  // the paper gives none
  }
}

std::string MdCell(const Cell& c) {
  return EntryText(c.engine) + " (paper " + EntryText(c.paper) + ")";
}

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
    for (const Cell& c : g.cells[r]) {
      out << "," << CsvField(EntryText(c.engine)) << "," << CsvField(EntryText(c.paper));
    }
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

std::string EntryText(const Entry& e) {
  switch (e.kind) {
    case Entry::Kind::kNumber:
      return NumberText(e) + UnitSuffix(e.unit) + (e.not_performed ? " (not performed)" : "");
    case Entry::Kind::kBest:
      return e.at + " at " + NumberText(e) +
             (e.ok < e.of ? ", of " + std::to_string(e.ok) + "/" + std::to_string(e.of) : "");
    case Entry::Kind::kNotAvailable: return NotAvailableText(e);
    default: return KindName(e.kind);  // missing, infeasible, failed
  }
}

double ShownNumber(const Entry& e) { return std::strtod(NumberText(e).c_str(), nullptr); }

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
