// The progress display of `jumpsweep run` (engine/cli/progress.h).
#include "engine/cli/progress.h"

#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

using jumpsweep::cli::FormatDuration;
using jumpsweep::cli::ProgressDisplay;
using jumpsweep::sched::SchedulerProgress;

TEST_CASE("durations: seconds, minutes, hours; not finite is '?'") {
  CHECK(FormatDuration(0) == "0s");
  CHECK(FormatDuration(42.9) == "42s");
  CHECK(FormatDuration(185) == "3m05s");
  CHECK(FormatDuration(2 * 3600 + 7 * 60 + 59) == "2h07m");
  CHECK(FormatDuration(NAN) == "?");
  CHECK(FormatDuration(INFINITY) == "?");
}

TEST_CASE("plain lines: counts, rate and ETA, at most one per period and the final one") {
  std::ostringstream out;
  ProgressDisplay display(&out, /*tty=*/false, /*period_s=*/0);
  SchedulerProgress p;
  p.ok = 2;
  p.infeasible = 1;
  p.running = 2;
  p.to_run = 10;
  p.elapsed_s = 90;  // 3 runs in 90 s: 2 runs/min, 7 left: 3m30s
  display.Update(p);
  CHECK(out.str() ==
        "progress: 3/10 done (ok 2, infeasible 1, failed 0), 2 running, 7 left | 2.00 runs/min | "
        "elapsed 1m30s | ETA 3m30s\n");

  std::ostringstream quiet;
  ProgressDisplay slow(&quiet, false, /*period_s=*/3600);
  slow.Update(p);
  CHECK(quiet.str().empty());
  p.final = true;
  slow.Update(p);
  CHECK(quiet.str().find("| ETA -\n") != std::string::npos);
}

TEST_CASE("terminal: a bar redrawn in place, full when done, never overfull") {
  std::ostringstream out;
  ProgressDisplay display(&out, /*tty=*/true);
  SchedulerProgress p;
  p.to_run = 4;
  p.elapsed_s = 1;
  display.Update(p);
  CHECK(out.str().rfind("\r\033[K[........................] 0/4 done", 0) == 0);
  CHECK(out.str().find("ETA ?") != std::string::npos);
  out.str("");
  p.ok = 5;  // more than counted at the start (should not happen): the bar stays 24 wide
  p.final = true;
  display.Update(p);
  CHECK(out.str().rfind("\r\033[K[########################] 5/4 done", 0) == 0);
  CHECK(out.str().back() == '\n');
}
