// terraforce trajectory: plan an identification experiment (alternating loading and unloading
// with growing penetration, contact never lost) for `indent` or a real testbench.
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "terraforce/fit/trajectory.hpp"
#include "terraforce/io/files.hpp"
#include "terraforce/io/scenario.hpp"

namespace terraforce::app {
namespace {

struct TrajectoryCliOptions {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  fit::LoadingTrajectoryOptions plan;
};

void run(const TrajectoryCliOptions& o) {
  const io::Scenario sc =
      o.scenario.empty() ? io::default_scenario(o.sets) : io::load_scenario(o.scenario, o.sets);
  const model::PrescribedMotion m = fit::make_loading_trajectory(o.plan, sc.plant);
  // The file holds the lowest point's coordinate z (as indent and fit read it): D + z_g0.
  std::string csv = "t,z\n";
  for (std::size_t i = 0; i < m.t.size(); ++i)
    csv += fmt::format("{},{}\n", m.t[i], m.z[i] + sc.plant.soil.z_g0);
  if (o.out.empty()) {
    std::fwrite(csv.data(), 1, csv.size(), stdout);
  } else {
    io::write_file_atomic(o.out, csv);
  }
  fmt::print(stderr, "trajectory: {} cycles to {} m, {:.3g} s, {} samples{}\n", o.plan.cycles,
             o.plan.max_depth, m.t.back(), m.t.size(), o.out.empty() ? "" : " -> " + o.out);
}

void setup(CLI::App& root) {
  auto opts = std::make_shared<TrajectoryCliOptions>();
  auto& p = opts->plan;
  CLI::App* cmd = root.add_subcommand(
      "trajectory",
      "Plan a soil identification experiment (paper II-C): approach from --start-height above\n"
      "the surface, then --cycles times: load to k/cycles * --max-depth, hold, unload a little\n"
      "(contact kept), hold. Writes t,z (s; depth below z_g0 in m) for `indent --trajectory`.\n"
      "Without --unload-depth each unloading is --unload-fraction of the elastic deflection\n"
      "the scenario's soil shows at that point. Example:\n"
      "  terraforce trajectory S.yaml --out traj.csv\n"
      "  terraforce indent S.yaml --trajectory traj.csv --noise --out data.csv\n"
      "  terraforce fit --data data.csv --scenario S.yaml --out fitted/");
  cmd->add_option("scenario", opts->scenario, "Scenario YAML (default: built-in defaults)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "Output CSV (default: standard output)");
  cmd->add_option("--cycles", p.cycles, "Loading/unloading cycles")->capture_default_str();
  cmd->add_option("--max-depth", p.max_depth, "Depth of the last loading [m]")
      ->capture_default_str();
  cmd->add_option("--start-height", p.start_height, "Start above the surface [m]")
      ->capture_default_str();
  cmd->add_option("--load-speed", p.load_speed, "[m/s]")->capture_default_str();
  cmd->add_option("--unload-speed", p.unload_speed, "[m/s]")->capture_default_str();
  cmd->add_option("--unload-depth", p.unload_depth,
                  "How far each unloading goes back [m] (<= 0: from the soil)")
      ->capture_default_str();
  cmd->add_option("--unload-fraction", p.unload_fraction,
                  "Fraction of the elastic deflection to unload, in (0, 1]")
      ->capture_default_str();
  cmd->add_option("--hold", p.hold, "Each hold [s]")->capture_default_str();
  cmd->add_option("--rate", p.rate, "Samples per second [Hz]")->capture_default_str();
  add_set_option(*cmd, opts->sets);
  cmd->callback([opts] { run(*opts); });
}

const CommandRegistrar registrar{55, &setup};

}  // namespace
}  // namespace terraforce::app
