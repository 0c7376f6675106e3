// terraforce indent: the soil and contact model alone under a prescribed wheel motion.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "command.hpp"
#include "terraforce/core/error.hpp"
#include "terraforce/io/files.hpp"
#include "terraforce/io/scenario.hpp"
#include "terraforce/model/prescribed_motion.hpp"
#include "terraforce/sim/sensor.hpp"

namespace terraforce::app {
namespace {

struct IndentOptions {
  std::string scenario;
  std::string trajectory;
  std::string out;
  std::vector<std::string> sets;
  bool noise = false;
};

// z in the file is the lowest point's coordinate (down positive); the model takes the depth
// below the undisturbed surface, D = z - z_g0 (MODEL.md 1), as `fit` does.
model::PrescribedMotion read_motion(const std::string& path, double z_g0,
                                    std::vector<double>& z_file, std::vector<int>& lines) {
  const io::CsvTable table = io::read_csv(path);
  const int ct = table.require_column("t");
  const int cz = table.require_column("z");
  const int co = table.column("omega");
  const int cv = table.column("v");
  io::require_increasing(table, ct);
  lines = table.lines;
  model::PrescribedMotion m;
  for (const auto& row : table.rows) {
    m.t.push_back(row[static_cast<std::size_t>(ct)]);
    z_file.push_back(row[static_cast<std::size_t>(cz)]);
    m.z.push_back(z_file.back() - z_g0);
    if (co >= 0) m.omega.push_back(row[static_cast<std::size_t>(co)]);
    if (cv >= 0) m.v.push_back(row[static_cast<std::size_t>(cv)]);
  }
  return m;
}

void run(const IndentOptions& o) {
  const io::Scenario sc = io::load_scenario(o.scenario, o.sets);
  std::vector<double> z_file;  // written back as read
  std::vector<int> lines;
  const model::PrescribedMotion motion =
      read_motion(o.trajectory, sc.plant.soil.z_g0, z_file, lines);
  const auto steps = model::count_substeps(motion, sc.experiment.dt);
  if (steps.total > model::kMaxPrescribedSubsteps)
    throw ConfigError(fmt::format(
        "{}:{}: the trajectory needs {:.3g} plant steps of experiment.dt = {} s (limit {:.0e}; "
        "the longest interval ends on this line): coarsen experiment.dt or split the file",
        o.trajectory, lines[steps.widest], steps.total, sc.experiment.dt,
        model::kMaxPrescribedSubsteps));
  const model::WheelSoil plant(sc.plant);
  sim::ForceSensor sensor(sc.sensor);

  std::string csv = "t,z,F,sigma,p,q,e\n";
  const auto status = model::run_prescribed(
      plant, motion, sc.experiment.dt,
      [&](std::size_t i, const model::WheelSoilOutput& out, const model::SoilState& s) {
        const double force = o.noise ? sensor.measure(out.force) : out.force;
        csv += fmt::format("{},{},{},{},{},{},{}\n", motion.t[i], z_file[i], force, out.sigma, s.p,
                           s.q, s.e);
      });
  if (status != model::PlantStatus::kOk)
    throw NumericalError(
        fmt::format("{}: the model produced a non-finite force; nothing written", o.trajectory));
  if (o.out.empty()) {
    std::fwrite(csv.data(), 1, csv.size(), stdout);
  } else {
    io::write_file_atomic(o.out, csv);
    fmt::print(stderr, "indent: {} rows -> {}\n", motion.t.size(), o.out);
  }
}

void setup(CLI::App& root) {
  auto opts = std::make_shared<IndentOptions>();
  CLI::App* cmd = root.add_subcommand(
      "indent",
      "Soil and contact model alone under a prescribed wheel motion.\n"
      "TRAJ.csv has the header t,z (s; depth of the wheel's lowest point in m, down positive),\n"
      "optionally omega,v (rad/s, m/s). The model steps at experiment.dt with z interpolated\n"
      "linearly; one output row per input row: t,z,F,sigma,p,q,e.");
  cmd->add_option("scenario", opts->scenario, "Scenario YAML (soil, wheel, motion, experiment.dt)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--trajectory", opts->trajectory, "Prescribed motion CSV")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "Output CSV (default: standard output)");
  cmd->add_flag("--noise", opts->noise,
                "Add the scenario's sensor noise and bias (sensor.noise_std, bias, seed) to F, "
                "to make synthetic measurements");
  add_set_option(*cmd, opts->sets);
  cmd->callback([opts] { run(*opts); });
}

const CommandRegistrar registrar{30, &setup};

}  // namespace
}  // namespace terraforce::app
