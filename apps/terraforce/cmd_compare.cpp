// terraforce compare: AC and AAC on each scenario.
#include <fmt/format.h>

#include <filesystem>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command.hpp"
#include "plot.hpp"
#include "terraforce/core/error.hpp"
#include "terraforce/io/benchmark_run.hpp"
#include "terraforce/io/files.hpp"
#include "terraforce/io/results.hpp"

namespace terraforce::app {
namespace {

struct CompareOptions {
  std::vector<std::string> scenarios;
  std::vector<std::string> sets;
  std::string out = "results/compare";
  bool no_plot = false;
};

void run(const CompareOptions& o) {
  // Load (and validate) everything before simulating anything.
  std::vector<io::Scenario> scenarios;
  for (const auto& path : o.scenarios) {
    scenarios.push_back(io::load_scenario(path, o.sets));
    for (std::size_t i = 0; i + 1 < scenarios.size(); ++i)
      if (scenarios[i].name == scenarios.back().name)
        throw ConfigError(fmt::format("{}: scenario name '{}' is also the name of {}; names must "
                                      "differ (they name the result directories)",
                                      path, scenarios.back().name, o.scenarios[i]));
  }
  std::vector<std::future<io::RunResult>> jobs;
  for (const auto& sc : scenarios) {
    for (auto type : {control::ControllerType::kAc, control::ControllerType::kAac}) {
      jobs.push_back(std::async(std::launch::async, [s = io::with_controller(sc, type)] {
        return io::run_benchmark(s);
      }));
    }
  }
  std::vector<std::pair<io::RunResult, io::RunResult>> pairs;
  for (std::size_t i = 0; i < jobs.size(); i += 2)
    pairs.emplace_back(jobs[i].get(), jobs[i + 1].get());

  // All results exist: format, then write.
  namespace fs = std::filesystem;
  const fs::path out(o.out);
  nlohmann::json comparison;
  comparison["scenarios"] = nlohmann::json::array();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& [ac, aac] = pairs[i];
    comparison["scenarios"].push_back(
        {{"scenario", ac.scenario},
         {"ac", io::metrics_json(ac.metrics, ac.controller, ac.scenario)},
         {"aac", io::metrics_json(aac.metrics, aac.controller, aac.scenario)}});
  }
  const std::string json = comparison.dump(2) + "\n";
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& [ac, aac] = pairs[i];
    io::write_run(ac, io::with_controller(scenarios[i], control::ControllerType::kAc),
                  out / ac.scenario / "ac");
    io::write_run(aac, io::with_controller(scenarios[i], control::ControllerType::kAac),
                  out / aac.scenario / "aac");
  }
  io::write_file_atomic(out / "comparison.json", json);
  fmt::print("{}", io::comparison_table(pairs));
  fmt::print("wrote {}/comparison.json and per-run results in {}/NAME/{{ac,aac}}/\n", o.out, o.out);
  if (!o.no_plot) {
    std::vector<std::string> args{"compare", (out / "force_").string()};
    for (const auto& [ac, aac] : pairs) {
      args.push_back(ac.scenario);
      args.push_back((out / ac.scenario / "ac" / "timeseries.csv").string());
      args.push_back((out / aac.scenario / "aac" / "timeseries.csv").string());
    }
    if (run_plot(args)) fmt::print("wrote {}/force_NAME.png (AC vs AAC overlays)\n", o.out);
  }
}

void setup(CLI::App& root) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = root.add_subcommand(
      "compare",
      "Run AC and AAC on each scenario: a table on stdout, DIR/comparison.json, per-run\n"
      "results in DIR/NAME/{ac,aac}/ and overlay plots DIR/force_NAME.png.");
  cmd->add_option("scenarios", o->scenarios, "Scenario YAML files")
      ->required()
      ->check(CLI::ExistingFile);
  add_set_option(*cmd, o->sets);
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_flag("--no-plot", o->no_plot, "Skip the PNG plots");
  cmd->callback([o] { run(*o); });
}

const CommandRegistrar registrar{20, &setup};

}  // namespace
}  // namespace terraforce::app
