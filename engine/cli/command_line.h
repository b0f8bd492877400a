// The jumpsweep command line as a function (engine/cli/command_line.cpp).
#pragma once

namespace jumpsweep::cli {

// Runs `jumpsweep argv[1..argc-1]` in this process: parse, run, and map
// errors to exit codes (2 bad input, 4 database or storage, 1 any other
// error; help and --version: 0). Output goes to std::cout and std::cerr.
int RunCommandLine(int argc, const char* const* argv);

}  // namespace jumpsweep::cli
