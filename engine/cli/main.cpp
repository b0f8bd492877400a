// jumpsweep: design-space exploration of optimal jumps for biarticular legs.
#include <iostream>

#include "engine/cli/args.h"
#include "engine/cli/checked_stdout.h"
#include "engine/cli/command_line.h"

namespace {

// Never destroyed: std::cout may still be flushed after main returns.
jumpsweep::cli::CheckedStdout& checked_stdout = *new jumpsweep::cli::CheckedStdout;

// The command's exit code, or 4 when standard output could not be written
// whole (a full disk, /dev/full, an I/O error): a short write is never
// success.
int CheckStdout(int code) {
  std::cout.flush();
  if (std::cout && checked_stdout.failure().empty()) return code;
  std::cerr << "jumpsweep: cannot write to standard output: "
            << (checked_stdout.failure().empty() ? "short write" : checked_stdout.failure())
            << "\n";
  return code == jumpsweep::cli::kExitInterrupted ? code : jumpsweep::cli::kExitDbError;
}

}  // namespace

int main(int argc, char** argv) {
  std::cout.rdbuf(&checked_stdout);  // flushed and checked by CheckStdout
  return CheckStdout(jumpsweep::cli::RunCommandLine(argc, argv));
}
