// The command line: parses the arguments, runs the subcommand and maps its
// errors to the exit codes (README, "Exit codes"). main() and the Python
// module's cli() call it.
#include "engine/cli/command_line.h"

#include <iostream>
#include <sstream>

#include "engine/cli/args.h"
#include "engine/cli/commands.h"
#include "engine/common/output_file.h"
#include "engine/spec/run_spec.h"
#include "engine/store/sqlite.h"

namespace jumpsweep::cli {
namespace {

// A message as printed: each line at most kMaxLine characters, else its
// first kMaxLine and its length. Messages quote what they were given (keys,
// names, numbers, SQLite's text), and a 10 MB key must not become 10 MB of
// stderr.
constexpr size_t kMaxLine = 2000;

std::string Cut(const std::string& message) {
  std::istringstream in(message);
  std::string line, out;
  bool first = true;
  while (std::getline(in, line)) {
    if (line.size() > kMaxLine) {
      line = line.substr(0, kMaxLine) + "... (" + std::to_string(line.size()) + " characters)";
    }
    out += (first ? "" : "\n") + line;
    first = false;
  }
  return out;
}

int Run(const CommandFn& run) {
  try {
    return run();
  } catch (const jumpsweep::SpecError& e) {
    std::cerr << "jumpsweep: invalid input:\n" << Cut(e.what()) << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << "jumpsweep: " << Cut(e.what()) << "\n";
    return kExitBadInput;
  } catch (const jumpsweep::OutputPathError& e) {  // nothing written
    std::cerr << "jumpsweep: " << Cut(e.what()) << "\n";
    return kExitBadInput;
  } catch (const jumpsweep::OutputError& e) {  // storage: disk full, I/O error
    std::cerr << "jumpsweep: " << Cut(e.what()) << "\n";
    return kExitDbError;
  } catch (const jumpsweep::store::DbInputError& e) {  // the file given: nothing written
    std::cerr << "jumpsweep: " << Cut(e.what()) << "\n";
    return kExitBadInput;
  } catch (const jumpsweep::store::DbError& e) {
    std::cerr << "jumpsweep: database error: " << Cut(e.what()) << "\n";
    return kExitDbError;
  } catch (const std::exception& e) {
    std::cerr << "jumpsweep: error: " << Cut(e.what()) << "\n";
    return 1;
  }
}

}  // namespace

int RunCommandLine(int argc, const char* const* argv) {
  CLI::App app{"jumpsweep: optimal jumps for biarticular legged robots, swept and stored"};
  app.require_subcommand(1);
  app.set_version_flag("--version", EngineVersion());
  CommandFn run;
  AddSimulateCommand(app, &run);
  AddOptimizeCommand(app, &run);
  AddRunCommand(app, &run);
  AddDbCommands(app, &run);
  AddReportCommand(app, &run);
  AddKeysCommand(app, &run);
  AddValidateCommand(app, &run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  return Run(run);
}

}  // namespace jumpsweep::cli
