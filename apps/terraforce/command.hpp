#pragma once
//! Sub-command registry: each apps/terraforce/cmd_*.cpp registers itself, so adding a command
//! touches no other file.

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace terraforce::app {

using CommandSetup = void (*)(CLI::App& root);

struct CommandEntry {
  int order;  // position in --help
  CommandSetup setup;
};

std::vector<CommandEntry>& command_registry();

/// `static CommandRegistrar reg{30, &setup_fn};` in a command's file.
struct CommandRegistrar {
  CommandRegistrar(int order, CommandSetup setup) { command_registry().push_back({order, setup}); }
};

/// Adds the `--set KEY=VALUE` option (repeatable) shared by scenario-based commands.
inline CLI::Option* add_set_option(CLI::App& cmd, std::vector<std::string>& sets) {
  return cmd
      .add_option("--set", sets,
                  "Override a scenario key by its dotted path, e.g. --set soil.c1=3e7 "
                  "(repeatable)")
      ->type_name("KEY=VALUE");
}

}  // namespace terraforce::app
