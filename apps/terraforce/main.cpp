// terraforce: command-line tool. Each sub-command lives in its own cmd_*.cpp.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>

#include "command.hpp"
#include "terraforce/core/error.hpp"

namespace terraforce::app {
std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}
}  // namespace terraforce::app

int main(int argc, char** argv) {
  using namespace terraforce;
  CLI::App root{
      "terraforce: wheel-soil contact model, testbench simulation and force control (AC, AAC)\n"
      "for robotic terramechanics testbenches."};
  root.set_version_flag("--version", std::string("terraforce ") + TERRAFORCE_VERSION);
  root.require_subcommand(1);
  auto& registry = app::command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& entry : registry) entry.setup(root);
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return root.exit(e);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "terraforce: error: {}\n", e.what());
    return 2;
  } catch (const NumericalError& e) {
    fmt::print(stderr, "terraforce: numerical error: {}\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "terraforce: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
