// A table cell as typed data: the engine's side beside the paper's, each a
// number with its unit and precision, or what stands in its place (no run,
// a run that ended without a value, a number that cannot be formed).
// Nothing here is text: a cell becomes text only where a table is written
// (format.h: md, csv, tex; html_page.h and html_heat_map.h: HTML).
#pragma once

#include <optional>
#include <string>

#include "engine/result/status.h"

namespace jumpsweep::report {

// What a number measures; the formatter gives each its suffix.
enum class Unit {
  kMetre,     // a jump height or distance (the table's heading says m)
  kSecond,    // the engine's optimization time, shown with " s"
  kMinute,    // the paper's optimization time, shown with " min"
  kKilogram,  // a link mass (the heading says kg)
  kRatio,     // one value over another
};

// Decimals of a number: a count ("%.*f"), or kShortest ("%g").
inline constexpr int kShortest = -1;

// One side of a cell.
struct Entry {
  enum class Kind {
    kNumber,        // `number` in `unit`
    kBest,          // a column's best: `number` in the row labelled `at`
    kMissing,       // no run for the cell, not finished, or no value stored
    kInfeasible,    // the run ended infeasible: its number is never shown
    kFailed,        // the run failed: no number
    kNotAvailable,  // "n/a": `why` (a ratio or best value that cannot be formed)
  };
  // Why an entry is kNotAvailable.
  enum class Why {
    kNotGiven,   // the paper gives no number here
    kNoOkCell,   // a best over a column without an ok cell
    kOperand,    // a ratio's operand `operand` is `operand_kind` (missing, failed, ...)
    kZeroBelow,  // a ratio over `operand`, which is 0
  };

  Kind kind = Kind::kMissing;
  double number = 0;
  Unit unit = Unit::kMetre;
  int digits = 4;
  bool not_performed = false;  // kNumber: a value the torque-limited replay does not perform
  std::string at;              // kBest: the row label of the best value
  int ok = 0, of = 0;          // kBest: chosen among `ok` ok cells of `of` (said when fewer)
  Why why = Why::kNotGiven;    // kNotAvailable
  std::string operand;         // kNotAvailable: the ratio's operand named by `why`
  Kind operand_kind = Kind::kMissing;

  static Entry Number(double v, Unit unit, int digits = 4);
  static Entry Metres(double v, bool not_performed = false) {
    Entry e = Number(v, Unit::kMetre);
    e.not_performed = not_performed;
    return e;
  }
  static Entry Best(const std::string& at, double v, int ok = 0, int of = 0);
  static Entry Without(Kind kind);  // kMissing, kInfeasible, kFailed
  // A run's entry when it has no value: infeasible or failed as it ended,
  // else missing (pending, running, or ok without a stored value).
  static Entry Without(RunStatus status);
  static Entry NotAvailable(Why why = Why::kNotGiven, const std::string& operand = "",
                            Kind operand_kind = Kind::kMissing);
  // A paper number, or n/a when the paper gives none.
  static Entry Paper(const std::optional<double>& v, Unit unit = Unit::kMetre, int digits = 4) {
    return v ? Number(*v, unit, digits) : NotAvailable();
  }

  // False for the kinds that stand in for a number (missing, infeasible,
  // failed, n/a): the HTML report marks those.
  bool HasNumber() const { return kind == Kind::kNumber || kind == Kind::kBest; }
};

// The name of a kind, as cells and notes say it: "missing", "infeasible",
// "failed" (the runs' status names), "n/a"; "ok" for a number.
const char* KindName(Entry::Kind kind);

// One cell of a paper table.
struct Cell {
  Entry engine, paper;
  std::string run;  // the run key behind the engine's entry ("" if none, e.g. a ratio)
};

}  // namespace jumpsweep::report
