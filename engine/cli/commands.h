// The jumpsweep subcommands. Each Add*Command registers its options on the
// app and sets `*run` to the function that executes it (returning the exit code).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace jumpsweep::cli {

using CommandFn = std::function<int()>;

void AddSimulateCommand(CLI::App& app, CommandFn* run);
void AddOptimizeCommand(CLI::App& app, CommandFn* run);
void AddRunCommand(CLI::App& app, CommandFn* run);
void AddDbCommands(CLI::App& app, CommandFn* run);  // status, query, export, sql, merge
void AddReportCommand(CLI::App& app, CommandFn* run);
void AddKeysCommand(CLI::App& app, CommandFn* run);  // the run-key table
void AddValidateCommand(CLI::App& app, CommandFn* run);  // dt/2, dt/4, robustness, MuJoCo

}  // namespace jumpsweep::cli
