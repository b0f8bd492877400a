// The progress display of `jumpsweep run`: on a terminal, one bar redrawn
// in place; otherwise a plain `progress:` line every period. Both give the
// counts, the rate, the elapsed time and the ETA.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

#include "engine/sched/scheduler.h"

namespace jumpsweep::cli {

class ProgressDisplay {
 public:
  // tty: redraw the bar at every update; else at most one plain line every
  // period_s seconds, and the final one.
  ProgressDisplay(std::ostream* out, bool tty, double period_s = 15);

  // For SchedulerOptions::on_progress.
  void Update(const sched::SchedulerProgress& p);

 private:
  std::ostream* out_;
  bool tty_;
  double period_s_;
  std::chrono::steady_clock::time_point last_line_;
};

// A duration as "42s", "3m05s" or "2h07m" (truncated); "?" if not finite.
std::string FormatDuration(double seconds);

}  // namespace jumpsweep::cli
