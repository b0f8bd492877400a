#include "engine/report/html_run_page.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/common/check.h"
#include "engine/report/html_run_data.h"
#include "engine/report/html_run_summary.h"
#include "engine/report/html_text.h"
#include "engine/report/stored_value.h"
#include "engine/spec/run_keys.h"
#include "engine/store/stored_input.h"
#include "engine/report/format.h"
#include "engine/result/status.h"

namespace jumpsweep::report {
namespace {

using nlohmann::json;

// One stored value for reading, compact (full precision and whole texts
// stay in the database; each table's note says how to get them): a real
// rounded to 4 significant digits; a text longer than 80 characters cut to
// its first 60 (a JSON array or object left out), with its length; a run
// key in column `donor_key` a link to that run's page; anything else as it
// is. Escaped.
std::string ValueHtml(const store::Value& v, const std::string& column = "") {
  if (const auto* d = std::get_if<double>(&v)) {
    char shown[32];
    std::snprintf(shown, sizeof shown, "%.4g", *d);
    return shown;
  }
  const std::string text = Text(v);
  if (column == "donor_key" && store::IsRunKey(text)) {
    return "<a href=\"" + Key12(text) + ".html\">" + Key12(text) + "</a>";
  }
  constexpr size_t kLong = 80;  // characters: a run key (64) stays whole
  if (text.size() <= kLong) return HtmlEscape(text);
  const std::string length = std::to_string(text.size()) + " characters";
  if (text[0] == '[' || text[0] == '{') return "<i>(JSON, " + length + ")</i>";
  std::string head = text.substr(0, 60);
  while (!head.empty() && (static_cast<unsigned char>(head.back()) & 0xC0) == 0x80) head.pop_back();
  if (!head.empty() && static_cast<unsigned char>(head.back()) >= 0xC0) head.pop_back();  // a cut UTF-8 lead byte
  return HtmlEscape(head) + "… <i>(" + length + ")</i>";
}

// The note under a compact table: how to read its rows in full (the
// page's tables show reals to 4 significant digits and long texts cut, as
// the Result section says once).
std::string FullNote(const std::string& command) {
  return "<p class=\"note\">In full: <code>" + HtmlEscape(command) + "</code></p>\n";
}

// A query's rows as an HTML table (a header row, then one row per row).
std::string HtmlTable(const store::Table& t, const std::string& caption) {
  std::ostringstream out;
  out << "<table>\n<caption>" << HtmlEscape(caption) << "</caption>\n<thead><tr>";
  for (const auto& h : t.header) out << "<th>" << HtmlEscape(h) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (const auto& row : t.rows) {
    out << "<tr>";
    for (size_t c = 0; c < row.size(); ++c) out << "<td>" << ValueHtml(row[c], t.header[c]) << "</td>";
    out << "</tr>\n";
  }
  return out.str() + "</tbody>\n</table>\n";
}

// A wide query's rows turned on their side: a row per column, a column per
// row (headed by the first column's values), so many fields still fit.
std::string TransposedTable(const store::Table& t, const std::string& caption) {
  std::ostringstream out;
  out << "<table>\n<caption>" << HtmlEscape(caption) << "</caption>\n<thead><tr><th>"
      << (t.header.empty() ? "" : HtmlEscape(t.header[0])) << "</th>";
  for (const auto& row : t.rows) out << "<th>" << HtmlEscape(Text(row[0])) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (size_t c = 1; c < t.header.size(); ++c) {
    out << "<tr><th>" << HtmlEscape(t.header[c]) << "</th>";
    for (const auto& row : t.rows) out << "<td>" << ValueHtml(row[c]) << "</td>";
    out << "</tr>\n";
  }
  return out.str() + "</tbody>\n</table>\n";
}

// A single row as a two-column table (name, value), NULLs left out.
std::string KeyValueTable(const store::Table& t, const std::string& caption) {
  std::ostringstream out;
  out << "<table>\n<caption>" << HtmlEscape(caption) << "</caption>\n<tbody>\n";
  for (size_t c = 0; !t.rows.empty() && c < t.header.size(); ++c) {
    if (Text(t.rows[0][c]).empty()) continue;
    out << "<tr><th>" << HtmlEscape(t.header[c]) << "</th><td>" << ValueHtml(t.rows[0][c]) << "</td></tr>\n";
  }
  return out.str() + "</tbody>\n</table>\n";
}

// The validation status in a sentence: not validated, or the torque-limited
// replay's verdict (performed or not, and why), or validated without it.
std::string ValidationStatus(const store::ReportReads& reads, const std::string& key) {
  const int64_t n = reads.ValidationRowCount(key);
  if (n == 0) {
    return "Not validated (no rows in the validation table).";
  }
  // The torque-limited replay's verdict: would the robot perform it?
  const store::Table verdict = reads.LimitedReplayVerdict(key);
  if (verdict.rows.empty() || Text(verdict.rows[0][0]).empty()) {
    return "Validated (" + std::to_string(n) + " rows); no torque-limited replay verdict.";
  }
  const bool performed = Number(verdict.rows[0][0]) != 0;
  std::string s = "Torque-limited robot (MuJoCo replay with force-limited servos): <strong";
  s += performed ? "" : " class=\"mark\"";
  s += std::string(">") + (performed ? "performed" : "not performed") + "</strong>";
  if (!performed) s += " — " + HtmlEscape(Text(verdict.rows[0][1]));
  return s;
}

// The run record without its git_commit when engine_version already names
// that commit ("0.1.0 (model 4, commit 27ad781abc40)").
void DropRepeatedCommit(store::Table* run) {
  int version = -1, commit = -1;
  for (size_t c = 0; c < run->header.size(); ++c) {
    if (run->header[c] == "engine_version") version = static_cast<int>(c);
    if (run->header[c] == "git_commit") commit = static_cast<int>(c);
  }
  if (version < 0 || commit < 0 || run->rows.empty()) return;
  const std::string sha = Text(run->rows[0][commit]);
  if (sha.empty() || Text(run->rows[0][version]).find("commit " + sha) == std::string::npos) return;
  run->header.erase(run->header.begin() + commit);
  run->rows[0].erase(run->rows[0].begin() + commit);
}

// The search's starts (StartRecords' columns, idx and origin first) in
// brief, so that a page's size does not grow with its search: the winner
// (`best`, its idx) and each origin's best feasible start (its first start
// when none is feasible), in idx order, under a caption counting every
// origin's starts. The page's note names the query for all of them.
std::string StartsSummary(const store::Table& starts, double best) {
  JS_CHECK(starts.header.size() >= 6 && starts.header[0] == "idx" && starts.header[1] == "origin" &&
               starts.header[4] == "feasible" && starts.header[5] == "performance_m",
           "StartRecords' first columns are idx, origin, guess, status, feasible, performance_m");
  std::vector<std::string> origins;               // in order of first appearance
  std::map<std::string, int> count, pick;         // per origin: starts, the row shown
  for (size_t r = 0; r < starts.rows.size(); ++r) {
    const auto& row = starts.rows[r];
    const std::string origin = Text(row[1]);
    if (count[origin]++ == 0) origins.push_back(origin), pick[origin] = static_cast<int>(r);
    const auto& shown = starts.rows[pick[origin]];
    const bool feasible = Number(row[4]) != 0, shown_feasible = Number(shown[4]) != 0;
    if (feasible && (!shown_feasible || Number(row[5]) > Number(shown[5]))) pick[origin] = static_cast<int>(r);
  }
  std::set<size_t> rows;
  for (const auto& [origin, r] : pick) rows.insert(static_cast<size_t>(r));
  for (size_t r = 0; r < starts.rows.size(); ++r) {
    if (Number(starts.rows[r][0]) == best) rows.insert(r);
  }
  store::Table shown;
  shown.header = starts.header;
  for (size_t r : rows) shown.rows.push_back(starts.rows[r]);
  std::string caption = std::to_string(starts.rows.size()) + " starts (";
  for (size_t i = 0; i < origins.size(); ++i) {
    caption += (i ? ", " : "") + origins[i] + " " + std::to_string(count[origins[i]]);
  }
  caption += "); shown: the winner";
  if (std::isfinite(best)) caption += " (idx " + std::to_string(static_cast<int64_t>(best)) + ")";
  caption += " and each origin's best; a cross-seed start links its donor run";
  return HtmlTable(shown, caption);
}

// The keys of a canonical spec that differ from their defaults (run_keys.h),
// in its order: what sets this run apart.
store::Table SpecAwayFromDefaults(const json& spec) {
  store::Table t;
  t.header = {"key", "value"};
  if (!spec.is_object()) return t;
  for (const auto& [k, v] : spec.items()) {
    const RunKeyDef* def = FindRunKey(k);
    if (def && def->default_value == v && (!v.is_null() || def->default_doc.empty())) continue;
    t.rows.push_back({k, v.is_string() ? v.get<std::string>() : v.dump()});
  }
  return t;
}

}  // namespace

RunPage RenderRunPage(const store::ReportReads& reads, const std::string& key) {
  const store::Table run = reads.RunRecord(key);
  if (run.rows.empty()) throw std::invalid_argument("no run '" + key + "' in the database");
  const std::string status = Text(run.rows[0][1]);
  const bool ok = ParseRunStatus(status) == RunStatus::kOk;
  const std::string k12 = Key12(key);
  std::ostringstream body;
  body << "<p><a href=\"../index.html\">Back to the report</a></p>\n"
       << "<h1>Run " << k12 << "</h1>\n<p>Status: <strong"
       << (ok ? "" : " class=\"mark\"") << ">" << HtmlEscape(status) << "</strong>";
  if (!Text(run.rows[0][2]).empty()) body << " — " << ValueHtml(run.rows[0][2]);
  body << "</p>\n";

  const json j = store::ParseStoredJsonOrDiscarded(Text(run.rows[0][10]));
  const store::Table result = reads.ResultRecord(key);
  const json data = RunPageData(reads, key, j, result);
  body << RunSummaryCard(j, result, status, ValidationStatus(reads, key));
  if (data.is_object() && data["figure"].is_object()) {
    // Drawn by assets/report.js from the page's data.
    body << "<h2 id=\"motion\">The motion</h2>\n";
    if (!ok) {
      body << "<p class=\"mark\">Not a feasible motion: the search's closest start, drawn as "
              "stored.</p>\n";
    }
    body << "<div id=\"film\"></div>\n<div id=\"animation\"></div>\n";
  }

  const store::Table sweeps = reads.SweepMemberships(key);
  body << "<h2>Run</h2>\n";
  store::Table meta = run;  // less its spec (below)
  meta.header.pop_back();
  meta.rows[0].pop_back();
  DropRepeatedCommit(&meta);
  body << KeyValueTable(meta, "The run") << HtmlTable(sweeps, "Sweeps holding it");

  body << "<h2>Spec</h2>\n"
       << HtmlTable(SpecAwayFromDefaults(j), "The run keys away from their defaults (jumpsweep keys)")
       << "<p class=\"note\">The whole canonical spec (" << (j.is_object() ? j.size() : 0)
       << " keys): <code>jumpsweep export " << k12 << " --format json --db DB</code></p>\n";

  body << "<h2>Result</h2>\n<p class=\"note\">The tables below show reals to 4 significant "
          "digits and long texts cut; the command under each gives its rows in full.</p>\n";
  if (result.rows.empty()) {
    body << "<p>No result stored.</p>\n";
  } else {
    // Less the run key (the page's) and what the summary card shows.
    std::set<std::string> left_out(CardColumns().begin(), CardColumns().end());
    left_out.insert("run_key");
    store::Table scalars;
    scalars.rows.emplace_back();
    for (size_t c = 0; c < result.header.size(); ++c) {
      if (left_out.count(result.header[c])) continue;
      scalars.header.push_back(result.header[c]);
      scalars.rows[0].push_back(result.rows[0][c]);
    }
    body << KeyValueTable(scalars, std::string("The winner's other scalars (") +
                                       (ok ? "feasible" : "not feasible") +
                                       "; the summary card has the rest)")
         << FullNote("jumpsweep sql \"" + store::RunRowsSql("results", key) + "\" --db DB");
  }

  body << "<h2>Search</h2>\n"
       << StartsSummary(reads.StartRecords(key), Number(ResultColumn(result, "best_start")))
       << FullNote("jumpsweep sql \"" + store::RunRowsSql("starts", key) + "\" --db DB");

  body << "<h2 id=\"time-series\">Time series</h2>\n";
  if (data.is_object()) {
    body << "<div id=\"phases\"></div>\n<div id=\"plots\"></div>\n<p class=\"note\">Plotted to "
         << kPlotDigits << " significant digits of each series' peak; in full: <code>jumpsweep export "
         << k12 << " --format csv --db DB"
         << "</code></p>\n<noscript><p class=\"mark\">The motion and the plots need "
            "assets/report.js.</p></noscript>\n";
  } else {
    body << "<p>No time series stored (the run has no feasible or closest motion).</p>\n";
  }

  const store::Table validation = reads.ValidationSummary(key);
  body << "<h2>Validation</h2>\n";
  if (validation.rows.empty()) {
    body << "<p>Not validated (<code>jumpsweep validate</code>).</p>\n";
  } else {
    body << "<p>" << ValidationStatus(reads, key) << "</p>\n";
    body << HtmlTable(validation, "Re-simulations of the stored optimum (jumpsweep validate)");
    const store::Table replays = reads.ReplayRecords(key);
    if (!replays.rows.empty()) {
      body << TransposedTable(replays,
                        "MuJoCo replays: torque-limited (servo limit in N m) and unlimited; "
                        "tracking errors in deg, time at (limited) or beyond (unlimited) the "
                        "torque limit in s, peak contact forces in N, slip in mm, flights as "
                        "jumpsweep counts them, MuJoCo's step in s");
    }
    body << FullNote("jumpsweep sql \"" + store::RunRowsSql("validation", key) + "\" --db DB");
  }
  if (!data.is_object()) return {HtmlPage("jumpsweep run " + k12, body.str(), "../"), ""};
  body << "<script src=\"../assets/report.js\"></script>\n<script src=\"" << k12 << ".js\"></script>\n";
  return {HtmlPage("jumpsweep run " + k12, body.str(), "../"), RunDataFile(data)};
}

}  // namespace jumpsweep::report
