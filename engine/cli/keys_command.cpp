// jumpsweep keys: every run key with its type, range, default, unit and
// meaning, from the key definitions themselves (engine/spec/run_keys.cpp).
#include <iostream>
#include <memory>

#include "engine/cli/args.h"
#include "engine/cli/commands.h"
#include "engine/spec/run_keys.h"

namespace jumpsweep::cli {

void AddKeysCommand(CLI::App& app, CommandFn* run) {
  auto format = std::make_shared<std::string>("md");
  CLI::App* sub = app.add_subcommand("keys", "List the run keys: type, range, default, unit, meaning");
  sub->add_option("--format", *format, "md (a Markdown table) or json")
      ->check(CLI::IsMember({"md", "json"}));
  sub->callback([run, format] {
    *run = [format] {
      if (*format == "json") {
        std::cout << RunKeysJson().dump(2) << "\n";
      } else {
        std::cout << RunKeysMarkdown();
      }
      return kExitOk;
    };
  });
}

}  // namespace jumpsweep::cli
