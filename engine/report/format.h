// A paper table as rows of cells (each the engine's text beside the paper's),
// and its rendering as Markdown, CSV or LaTeX.
#pragma once

#include <string>
#include <vector>

namespace jumpsweep::report {

// One cell: display text (the engine's is a mark such as `missing` when the
// run has no value).
struct Cell {
  std::string engine, paper;
  std::string run;  // the run key behind the engine's text ("" if none, e.g. a ratio)
};

struct Grid {
  std::string title, corner;                // corner: the row labels' heading
  std::vector<std::string> columns, row_labels;
  std::vector<std::vector<Cell>> cells;     // (rows x columns)
  std::vector<std::string> notes;           // one line each, after the table
};

// The formats Render accepts.
const std::vector<std::string>& FormatNames();  // md, csv, tex

// `g` as `md` (a Markdown table, cells "engine (paper p)", notes as a list),
// `csv` (notes as "# " lines, an engine and a paper column per column) or
// `tex` (a tabular, then the notes). Throws std::invalid_argument otherwise.
std::string Render(const Grid& g, const std::string& format);

// The engine's text of a cell without a value: kMissing (no run, or no
// value stored), the status name of a run that ended without one
// (infeasible, failed), or "n/a..."; IsNotPerformed: a value the torque-limited robot did not
// perform (its text ends in kNotPerformed).
inline constexpr const char* kMissing = "missing";
inline constexpr const char* kNotPerformed = " (not performed)";
bool IsMark(const std::string& engine);
bool IsNotPerformed(const std::string& engine);

// Numbers in cells: `digits` decimals ("%.*f"), or the shortest "%g" form.
std::string Fixed(double v, int digits);
std::string Short(double v);

}  // namespace jumpsweep::report
