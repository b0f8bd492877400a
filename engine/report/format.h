// A paper table as rows of cells (each the engine's entry beside the
// paper's, typed: cell.h), and its rendering as Markdown, CSV or LaTeX: the
// one place, with the HTML report, where an entry becomes text.
#pragma once

#include <string>
#include <vector>

#include "engine/report/cell.h"

namespace jumpsweep::report {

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

// An entry as text: a number with its digits and its unit's suffix ("12.5
// s", "38.7 min"; none for m, kg and ratios), then " (not performed)" for a
// value the torque-limited robot does not perform; a best as "-100 at
// 0.1333" (", of 1/5" when chosen among fewer ok cells than the column
// has); a kind without a number by its name (KindName: missing, infeasible,
// failed), n/a with its reason ("n/a (biarticular missing)", "n/a
// (conventional is 0)", "n/a (no ok cell)").
std::string EntryText(const Entry& e);

// An entry's number as its text shows it (rounded to its digits): what a
// heat map colours, so that cells that read alike are coloured alike.
double ShownNumber(const Entry& e);

// Numbers in cells: `digits` decimals ("%.*f"), or the shortest "%g" form.
std::string Fixed(double v, int digits);
std::string Short(double v);

}  // namespace jumpsweep::report
