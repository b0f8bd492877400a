// Comparison pages of the HTML report: several runs' motions overlaid.
// Each page lists its runs' keys; the shared assets/report.js loads each
// run's data file ../runs/<key12>.js (html_run_data.h, the same file its run
// page draws from: nothing is written twice) and draws, on one time axis,
// the runs' joint angles, torques and power (a plot per joint, a line per
// run) and COM height, their film strips side by side at one scale, and a
// legend naming each run (a link to its page) with its value.
//
// Written: DIR/compare/<table>-row<R>.html and <table>-col<C>.html for every
// row and column of a paper table with at least two distinct runs (Table
// III's row of three robots, Table VIII's pair, each row and column of
// Tables IV, V and VII), and DIR/compare/chosen.html, which compares the
// runs named after "#" in its address (chosen.html#KEY12,KEY12,...): the
// index's "All runs" table has a checkbox per run and a button that opens it.
#pragma once

#include <string>
#include <vector>

#include "engine/report/format.h"

namespace jumpsweep::report {

struct CompareGroup {
  std::string name;               // the page's file name without .html: "table3-row1"
  std::string title;              // the table's title and the row's or column's label
  std::string link;               // the index's link text: "row <label>", "column <label>"
  std::vector<std::string> keys;  // run keys, distinct, in the table's order
};

// The rows and columns of `g` (paper table `table`, e.g. "table3") holding
// at least two distinct runs; a set of runs already listed is not repeated
// (Table III's time row repeats its value row), "Best ..." rows are left out.
std::vector<CompareGroup> CompareGroups(const Grid& g, const std::string& table);

// The index's line of links to `groups`' pages ("" when there are none).
std::string CompareLinksHtml(const std::vector<CompareGroup>& groups);

// compare/<name>.html for `group`.
std::string RenderComparePage(const CompareGroup& group);

// compare/chosen.html: the runs named in its address's fragment.
std::string RenderChosenComparePage();

}  // namespace jumpsweep::report
