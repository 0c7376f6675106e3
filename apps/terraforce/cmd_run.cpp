// terraforce run: one benchmark experiment.
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "plot.hpp"
#include "terraforce/io/benchmark_run.hpp"

namespace terraforce::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string controller;
  std::vector<std::string> sets;
  std::string out;
  bool no_plot = false;
};

void run(const RunOptions& o) {
  std::vector<std::string> sets = o.sets;
  if (!o.controller.empty()) sets.push_back("controller.type=" + o.controller);
  const io::Scenario sc = io::load_scenario(o.scenario, sets);
  const io::RunResult r = io::run_benchmark(sc);
  const std::string dir =
      o.out.empty() ? fmt::format("results/{}-{}", sc.name, r.controller) : o.out;
  io::write_run(r, sc, dir);
  const auto& m = r.metrics;
  fmt::print(
      "{} ({}): setting settle {} s, overshoot {:.1f} N; drive RMS {:.2f} N, max {:.2f} N; "
      "max F {:.1f} N{}\n",
      sc.name, r.controller,
      m.setting.settling_time_s ? fmt::format("{:.2f}", *m.setting.settling_time_s) : "-",
      m.setting.overshoot_N.value_or(0.0), m.drive.rms_error_N, m.drive.max_abs_error_N,
      m.overall.max_force_N, m.aborted ? " (ABORTED)" : "");
  fmt::print("wrote {0}/timeseries.csv, {0}/metrics.json, {0}/scenario.yaml\n", dir);
  if (!o.no_plot &&
      run_plot({"run", dir + "/timeseries.csv", dir + "/metrics.json", dir + "/force"}))
    fmt::print("wrote {}/force.png\n", dir);
}

void setup(CLI::App& root) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = root.add_subcommand(
      "run",
      "One fixed-slip single-wheel benchmark experiment (setting, drive, stop) with the\n"
      "scenario's controller. Writes DIR/timeseries.csv, DIR/metrics.json, DIR/scenario.yaml\n"
      "(every key as it ran) and DIR/force.png.");
  cmd->add_option("scenario", o->scenario, "Scenario YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("--controller", o->controller, "Controller type (overrides controller.type)")
      ->check(CLI::IsMember({"ac", "aac"}));
  add_set_option(*cmd, o->sets);
  cmd->add_option("--out", o->out, "Output directory (default results/NAME-CONTROLLER)");
  cmd->add_flag("--no-plot", o->no_plot, "Skip the PNG plots");
  cmd->callback([o] { run(*o); });
}

const CommandRegistrar registrar{10, &setup};

}  // namespace
}  // namespace terraforce::app
