#include "engine/cli/progress.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace jumpsweep::cli {

std::string FormatDuration(double s) {
  std::ostringstream os;
  if (!std::isfinite(s)) return "?";
  if (s >= 3600) {
    os << static_cast<int>(s / 3600) << "h" << std::setw(2) << std::setfill('0')
       << static_cast<int>(s / 60) % 60 << "m";
  } else if (s >= 60) {
    os << static_cast<int>(s / 60) << "m" << std::setw(2) << std::setfill('0')
       << static_cast<int>(s) % 60 << "s";
  } else {
    os << static_cast<int>(s) << "s";
  }
  return os.str();
}

ProgressDisplay::ProgressDisplay(std::ostream* out, bool tty, double period_s)
    : out_(out), tty_(tty), period_s_(period_s), last_line_(std::chrono::steady_clock::now()) {}

void ProgressDisplay::Update(const sched::SchedulerProgress& p) {
  if (!out_) return;
  // The ETA assumes the remaining runs finish at the rate so far.
  const int done = p.ok + p.infeasible + p.failed;
  const double rate = done > 0 ? done / p.elapsed_s : 0;  // runs/s
  const int left = std::max(p.to_run - done, 0);
  const double eta_s = rate > 0 ? left / rate : NAN;
  std::ostringstream os;
  os << done << "/" << p.to_run << " done (ok " << p.ok << ", infeasible " << p.infeasible
     << ", failed " << p.failed << "), " << p.running << " running, " << left << " left | "
     << std::fixed << std::setprecision(2) << rate * 60 << " runs/min | elapsed "
     << FormatDuration(p.elapsed_s) << " | ETA " << (p.final ? "-" : FormatDuration(eta_s));
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    const int width = 24;  // characters of the bar
    const int fill = p.to_run > 0 ? std::min(width * done / p.to_run, width) : width;
    *out_ << "\r\033[K[" << std::string(fill, '#') << std::string(width - fill, '.') << "] "
          << os.str() << (p.final ? "\n" : "") << std::flush;
  } else if (p.final || std::chrono::duration<double>(now - last_line_).count() >= period_s_) {
    *out_ << "progress: " << os.str() << "\n" << std::flush;
    last_line_ = now;
  }
}

}  // namespace jumpsweep::cli
