// jumpsweep: design-space exploration of optimal jumps for biarticular legs.
#include <iostream>

#include "engine/cli/args.h"
#include "engine/cli/commands.h"
#include "engine/spec/run_spec.h"
#include "engine/store/sqlite.h"

int main(int argc, char** argv) {
  using namespace jumpsweep::cli;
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
  try {
    return run();
  } catch (const jumpsweep::SpecError& e) {
    std::cerr << "jumpsweep: invalid input:\n" << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << "jumpsweep: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const jumpsweep::store::DbInputError& e) {  // the file given: nothing written
    std::cerr << "jumpsweep: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const jumpsweep::store::DbError& e) {
    std::cerr << "jumpsweep: database error: " << e.what() << "\n";
    return kExitDbError;
  } catch (const std::exception& e) {
    std::cerr << "jumpsweep: error: " << e.what() << "\n";
    return 1;
  }
}
