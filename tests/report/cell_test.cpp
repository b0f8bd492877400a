// A table cell's entries are typed (engine/report/cell.h) and become text
// only in the formatter (EntryText, engine/report/format.h).
#include "engine/report/cell.h"

#include <doctest/doctest.h>

#include "engine/report/format.h"

using namespace jumpsweep;
using namespace jumpsweep::report;
using Kind = Entry::Kind;
using Why = Entry::Why;

TEST_CASE("a number's text: its digits and its unit's suffix, marked when not performed") {
  CHECK(EntryText(Entry::Metres(0.123456)) == "0.1235");
  CHECK(EntryText(Entry::Metres(0.5, /*not_performed=*/true)) == "0.5000 (not performed)");
  CHECK(EntryText(Entry::Number(12.53, Unit::kSecond, 1)) == "12.5 s");
  CHECK(EntryText(Entry::Number(38.05, Unit::kMinute, kShortest)) == "38.05 min");
  CHECK(EntryText(Entry::Number(1.1, Unit::kKilogram, kShortest)) == "1.1");
  CHECK(EntryText(Entry::Number(1.22681, Unit::kRatio)) == "1.2268");
  CHECK(EntryText(Entry::Paper(std::nullopt)) == "n/a");
  CHECK(EntryText(Entry::Paper(0.1509)) == "0.1509");
}

TEST_CASE("a best, a cell without a number and n/a with its reason") {
  CHECK(EntryText(Entry::Best("-100", 0.13331, 1, 5)) == "-100 at 0.1333, of 1/5");
  CHECK(EntryText(Entry::Best("-100", 0.13331, 5, 5)) == "-100 at 0.1333");
  CHECK(EntryText(Entry::Best("-90", 0.1509)) == "-90 at 0.1509");
  CHECK(EntryText(Entry::Without(Kind::kMissing)) == "missing");
  CHECK(EntryText(Entry::Without(Kind::kInfeasible)) == "infeasible");
  CHECK(EntryText(Entry::Without(Kind::kFailed)) == "failed");
  CHECK(EntryText(Entry::NotAvailable(Why::kNoOkCell)) == "n/a (no ok cell)");
  CHECK(EntryText(Entry::NotAvailable(Why::kOperand, "biarticular", Kind::kMissing)) ==
        "n/a (biarticular missing)");
  CHECK(EntryText(Entry::NotAvailable(Why::kOperand, "monoarticular", Kind::kInfeasible)) ==
        "n/a (monoarticular infeasible)");
  CHECK(EntryText(Entry::NotAvailable(Why::kZeroBelow, "conventional")) == "n/a (conventional is 0)");
}

TEST_CASE("a run without a value: infeasible or failed as it ended, else missing") {
  CHECK(Entry::Without(RunStatus::kInfeasible).kind == Kind::kInfeasible);
  CHECK(Entry::Without(RunStatus::kFailed).kind == Kind::kFailed);
  for (RunStatus s : {RunStatus::kPending, RunStatus::kRunning, RunStatus::kOk}) {
    CHECK(Entry::Without(s).kind == Kind::kMissing);
  }
  CHECK(KindName(Kind::kNumber) == std::string("ok"));
}

TEST_CASE("only numbers and bests have a number; a number shows rounded to its digits") {
  CHECK(Entry::Metres(0.3).HasNumber());
  CHECK(Entry::Best("-90", 0.3).HasNumber());
  for (Kind k : {Kind::kMissing, Kind::kInfeasible, Kind::kFailed}) {
    CHECK(!Entry::Without(k).HasNumber());
  }
  CHECK(!Entry::NotAvailable().HasNumber());
  CHECK(ShownNumber(Entry::Metres(0.123456)) == 0.1235);
  CHECK(ShownNumber(Entry::Number(12.53, Unit::kSecond, 1)) == 12.5);
  CHECK(ShownNumber(Entry::Number(0.125, Unit::kRatio, kShortest)) == 0.125);
}
