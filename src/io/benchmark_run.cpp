#include "terraforce/io/benchmark_run.hpp"

#include <fmt/format.h>

#include "terraforce/core/error.hpp"
#include "terraforce/io/files.hpp"
#include "terraforce/io/results.hpp"

namespace terraforce::io {

const char* controller_name(control::ControllerType type) {
  return type == control::ControllerType::kAac ? "aac" : "ac";
}

Scenario with_controller(Scenario scenario, control::ControllerType type) {
  scenario.controller.type = type;
  return scenario;
}

RunResult run_benchmark(const Scenario& scenario) {
  RunResult r;
  r.scenario = scenario.name;
  r.controller = controller_name(scenario.controller.type);
  bool aborted = false;
  try {
    r.rows = sim::run_experiment(scenario, &aborted);
  } catch (const NumericalError& e) {
    throw NumericalError(fmt::format("{} ({}): {}", r.scenario, r.controller, e.what()));
  }
  r.metrics = sim::compute_metrics(r.rows, scenario.plant.soil.z_g0, aborted);
  return r;
}

void write_run(const RunResult& run, const Scenario& scenario, const std::filesystem::path& dir) {
  const std::string csv = timeseries_csv(run.rows);
  const std::string json = metrics_json(run.metrics, run.controller, run.scenario).dump(2) + "\n";
  const std::string yaml = to_yaml(scenario);
  write_file_atomic(dir / "timeseries.csv", csv);
  write_file_atomic(dir / "metrics.json", json);
  write_file_atomic(dir / "scenario.yaml", yaml);
}

namespace {
std::string fmt_opt(const std::optional<double>& v, double scale, const char* spec) {
  return v ? fmt::format(fmt::runtime(spec), *v * scale) : std::string("-");
}
}  // namespace

std::string comparison_table(const std::vector<std::pair<RunResult, RunResult>>& pairs) {
  std::string out = fmt::format("{:<22} {:<4} {:>10} {:>10} {:>10} {:>9} {:>10} {:>9} {:>9}\n",
                                "scenario", "ctrl", "settle[s]", "overshoot", "drive RMS",
                                "drive max", "drive 5%", "max F[N]", "sink[mm]");
  out += std::string(101, '-') + "\n";
  double sum_ac = 0.0, sum_aac = 0.0;
  for (const auto& [ac, aac] : pairs) {
    for (const RunResult* r : {&ac, &aac}) {
      const auto& m = r->metrics;
      out += fmt::format(
          "{:<22} {:<4} {:>10} {:>10} {:>10.2f} {:>9.2f} {:>9.1f}% {:>9.1f} {:>9}{}\n", r->scenario,
          r->controller, fmt_opt(m.setting.settling_time_s, 1, "{:.2f}"),
          fmt_opt(m.setting.overshoot_N, 1, "{:.1f}"), m.drive.rms_error_N, m.drive.max_abs_error_N,
          100.0 * m.drive.within_5pct_fraction, m.overall.max_force_N,
          fmt_opt(m.overall.final_sinkage_m, 1000, "{:.1f}"), m.aborted ? "  ABORTED" : "");
    }
    sum_ac += ac.metrics.drive.rms_error_N;
    sum_aac += aac.metrics.drive.rms_error_N;
  }
  out += std::string(101, '-') + "\n";
  out += fmt::format("sum of drive-phase RMS error: AC {:.2f} N, AAC {:.2f} N\n", sum_ac, sum_aac);
  return out;
}

}  // namespace terraforce::io
