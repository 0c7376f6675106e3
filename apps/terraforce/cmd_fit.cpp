// terraforce fit: identify the soil parameters c1, c20, c2p, d from a measured
// loading/unloading experiment (paper II-C).
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command.hpp"
#include "terraforce/core/error.hpp"
#include "terraforce/fit/soil_fit.hpp"
#include "terraforce/io/files.hpp"
#include "terraforce/io/scenario.hpp"

namespace terraforce::app {
namespace {

struct FitCliOptions {
  std::string data;
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  int starts = fit::SoilFitOptions{}.num_starts;
  int max_iterations = fit::SoilFitOptions{}.max_num_iterations;
  double hold_min = fit::SoilFitOptions{}.hold_min_duration;
  bool no_plot = false;
  bool verbose = false;
};

fit::PressInData read_data(const std::string& path) {
  const io::CsvTable table = io::read_csv(path);
  const int ct = table.require_column("t");
  const int cz = table.require_column("z");
  const int cf = table.require_column("F");
  io::require_increasing(table, ct);
  fit::PressInData d;
  d.source = path;
  d.lines = table.lines;
  for (const auto& row : table.rows) {
    d.t.push_back(row[static_cast<std::size_t>(ct)]);
    d.z.push_back(row[static_cast<std::size_t>(cz)]);
    d.F.push_back(row[static_cast<std::size_t>(cf)]);
  }
  return d;
}

nlohmann::json params_json(const fit::SoilFitParams& p) {
  nlohmann::json j = nlohmann::json::object();
  const auto a = p.to_array();
  for (std::size_t k = 0; k < a.size(); ++k) {
    // NaN (not available) is null in JSON.
    j[fit::SoilFitParams::names()[k]] = std::isfinite(a[k]) ? nlohmann::json(a[k]) : nullptr;
  }
  return j;
}

/// Single-quoted for /bin/sh.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void run(const FitCliOptions& o) {
  // Everything that can fail on the input happens before anything is written.
  const io::Scenario sc = io::load_scenario(o.scenario, o.sets);
  const fit::SoilFitProblem problem(read_data(o.data), sc.plant);
  fit::SoilFitOptions options;
  options.max_step = sc.experiment.dt;
  options.num_starts = o.starts;
  options.max_num_iterations = o.max_iterations;
  options.hold_min_duration = o.hold_min;
  options.minimizer_progress_to_stdout = o.verbose;
  fit::SoilFitSummary s;
  fit::Solve(options, problem, &s);
  if (!s.IsSolutionUsable())
    throw NumericalError(fmt::format("{}: the fit failed ({}: {}); nothing written", o.data,
                                     s.termination, s.message));

  const std::filesystem::path dir(o.out);
  nlohmann::json j;
  j["params"] = params_json(s.params);
  j["std_error"] = params_json(s.std_error);
  j["rms_residual_N"] = s.rms_residual_N;
  j["termination"] = s.termination;
  j["iterations"] = s.iterations;
  j["max_abs_residual_N"] = s.max_abs_residual_N;
  j["initial_params"] = params_json(s.initial);
  j["initial_rms_residual_N"] = s.initial_rms_residual_N;
  j["total_iterations"] = s.total_iterations;
  j["num_starts"] = s.num_starts;
  j["num_samples"] = s.num_samples;
  j["time_s"] = s.total_time_s;
  j["fixed"] = {{"sigma_damp", sc.plant.soil.sigma_damp},
                {"z_g0", sc.plant.soil.z_g0},
                {"wheel_radius", sc.plant.wheel.radius},
                {"wheel_width", sc.plant.wheel.width},
                {"dt", sc.experiment.dt}};
  j["identifiable"] = {{"unloading", s.has_unloading}, {"hold", s.has_hold}};
  j["warnings"] = s.warnings;
  j["data"] = o.data;
  j["scenario"] = o.scenario;

  std::string csv = "t,z,F,F_fit,residual\n";
  const auto& d = problem.data();
  for (std::size_t i = 0; i < problem.size(); ++i)
    csv += fmt::format("{},{},{},{},{}\n", d.t[i], d.z[i], d.F[i], s.fitted_force[i],
                       s.fitted_force[i] - d.F[i]);

  const std::string yaml = fmt::format(
      "# Fitted by terraforce fit from {} (RMS residual {:.4g} N, {}).\n"
      "# Paste as a scenario's soil: section; sigma_damp and z_g0 were fixed, not fitted.\n"
      "soil:\n  c1: {}\n  c20: {}\n  c2p: {}\n  d: {}\n  sigma_damp: {}\n  z_g0: {}\n",
      o.data, s.rms_residual_N, s.termination, s.params.c1, s.params.c20, s.params.c2p, s.params.d,
      sc.plant.soil.sigma_damp, sc.plant.soil.z_g0);

  io::write_file_atomic(dir / "fit_series.csv", csv);
  io::write_file_atomic(dir / "soil.yaml", yaml);
  io::write_file_atomic(dir / "fit.json", j.dump(2) + "\n");
  std::fputs((s.BriefReport() + "\n").c_str(), stdout);

  if (!o.no_plot) {
    // tools/plot_fit.py lives beside tools/plot.py.
    const auto script = std::filesystem::path(TERRAFORCE_PLOT_SCRIPT).parent_path() / "plot_fit.py";
    const std::string cmd = fmt::format(
        "MPLBACKEND=Agg /usr/bin/python3 {} {} {} {} >&2", shell_quote(script.string()),
        shell_quote((dir / "fit_series.csv").string()), shell_quote((dir / "fit.json").string()),
        shell_quote((dir / "fit.png").string()));
    if (!std::filesystem::exists(script) || std::system(cmd.c_str()) != 0)
      fmt::print(stderr, "terraforce: warning: plotting failed ({}); fit.json is written\n",
                 script.string());
  }
  fmt::print(stderr, "fit: {} samples -> {}/fit.json, soil.yaml, fit_series.csv{}\n",
             problem.size(), dir.string(), o.no_plot ? "" : ", fit.png");
}

void setup(CLI::App& root) {
  auto opts = std::make_shared<FitCliOptions>();
  CLI::App* cmd = root.add_subcommand(
      "fit",
      "Identify the soil parameters c1, c20, c2p, d from a measured loading/unloading\n"
      "experiment (paper II-C) by nonlinear least squares on the force (Ceres, autodiff).\n"
      "DATA.csv has the header t,z,F (s; depth of the wheel's lowest point below the measured\n"
      "surface in m, down positive; measured vertical force in N). The scenario supplies the\n"
      "wheel, the motion switches, soil.sigma_damp and soil.z_g0 (fixed) and experiment.dt\n"
      "(the model's largest sub-step). Writes DIR/fit.json, DIR/soil.yaml (a scenario soil:\n"
      "section), DIR/fit_series.csv and DIR/fit.png. Plan the experiment with\n"
      "`terraforce trajectory`; make synthetic data with `terraforce indent --noise`.");
  cmd->add_option("--data", opts->data, "Measured data CSV with columns t,z,F")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--scenario", opts->scenario, "Scenario YAML (wheel, sigma_damp, z_g0, dt)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "Output directory")->required();
  cmd->add_option("--starts", opts->starts,
                  "Local optimisations from the data's guess, creep time d/c1 spread over "
                  "1e-2..1e2 s; the best wins")
      ->capture_default_str();
  cmd->add_option("--max-iterations", opts->max_iterations, "Iterations per start")
      ->capture_default_str();
  cmd->add_option("--hold-min", opts->hold_min, "Shortest hold [s] that counts for identifying d")
      ->capture_default_str();
  cmd->add_flag("--no-plot", opts->no_plot, "Skip fit.png");
  cmd->add_flag("--verbose", opts->verbose, "Print Ceres' progress per iteration");
  add_set_option(*cmd, opts->sets);
  cmd->callback([opts] { run(*opts); });
}

const CommandRegistrar registrar{60, &setup};

}  // namespace
}  // namespace terraforce::app
