#include "terraforce/sim/experiment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "terraforce/core/error.hpp"

namespace terraforce::sim {

std::optional<Violation> check(const ExperimentConfig& c) {
  Validator v;
  v.merge(model::check(c.plant))
      .merge(check(c.robot))
      .merge(check(c.sensor))
      .merge(control::check(c.controller))
      .merge(check(c.experiment));
  if (!v.ok()) return v.violation();
  const double ratio = c.robot.cycle / c.experiment.dt;
  v.require(std::abs(ratio - std::round(ratio)) < 1e-9 * ratio && ratio >= 1.0 - 1e-9,
            "experiment.dt", c.experiment.dt,
            "robot.cycle = " + format_number(c.robot.cycle) + " must be a whole multiple of it")
      // The semi-implicit robot integration needs omega_n dt well below 2.
      .require(2.0 * std::numbers::pi * c.robot.f_n * c.experiment.dt < 0.5, "experiment.dt",
               c.experiment.dt, "must be < 0.08 / robot.f_n (robot loop resolution)")
      .require(c.controller.cycle == c.robot.cycle, "controller.cycle", c.controller.cycle,
               "must equal robot.cycle = " + format_number(c.robot.cycle));
  return v.violation();
}

namespace {
const ExperimentConfig& validated(const ExperimentConfig& c) {
  if (auto v = check(c)) throw ConfigError(v->key, v->message);
  return c;
}
}  // namespace

Experiment::Experiment(const ExperimentConfig& config)
    : config_(validated(config)),
      plant_(config.plant),
      robot_(config.robot, config.plant.soil.z_g0 - config.experiment.h0 -
                               model::effective_radius(config.plant.wheel, 0.0)),
      sensor_(config.sensor),
      controller_(config.controller),
      substeps_(static_cast<int>(std::lround(config.robot.cycle / config.experiment.dt))),
      cycles_total_(
          static_cast<long>(std::floor(config.experiment.duration() / config.robot.cycle + 1e-9)) +
          1),
      z_tcp0_(robot_.state().z) {
  z_w_ = z_tcp0_ + model::effective_radius(config_.plant.wheel, phi_);
}

Phase Experiment::phase_at(double t) const noexcept {
  const ExperimentParams& x = config_.experiment;
  if (t < x.t_set) return Phase::kSetting;
  if (t < x.t_set + x.t_ramp + x.t_drive) return Phase::kDrive;
  return Phase::kStop;
}

double Experiment::omega_at(double t) const noexcept {
  const ExperimentParams& x = config_.experiment;
  const double w = x.omega_set;
  const double t_up = x.t_set, t_full = t_up + x.t_ramp, t_down = t_full + x.t_drive,
               t_off = t_down + x.t_ramp;
  if (t < t_up) return 0.0;
  if (t < t_full) return w * (t - t_up) / x.t_ramp;
  if (t < t_down) return w;
  if (t < t_off) return w * (t_off - t) / x.t_ramp;
  return 0.0;
}

ExperimentStatus Experiment::step(TimeseriesRow& row) noexcept {
  if (k_ >= cycles_total_) return ExperimentStatus::kFinished;
  const ExperimentParams& x = config_.experiment;
  const double t = static_cast<double>(k_) * config_.robot.cycle;
  const double omega = omega_at(t);
  const double v = (1.0 - x.slip) * config_.plant.wheel.radius * omega;
  const Phase phase = phase_at(t);

  // Sensor and controller at the RSI cycle.
  const double f_mea = sensor_.measure(out_.force);
  const control::ControlInput in{
      t, f_mea, x.f_des, robot_.state().z, omega, x.omega_set, phase == Phase::kSetting};
  if (controller_.step(in, control_) == control::ControlStatus::kInvalidInput)
    return ExperimentStatus::kNonFinite;
  robot_.command(z_tcp0_ + control_.x_f);

  row = TimeseriesRow{t,
                      phase,
                      robot_.state().z,
                      z_w_,
                      out_.force,
                      f_mea,
                      x.f_des,
                      x.f_des - out_.force,
                      control_.x_f,
                      control_.A_gain,
                      control_.k_NFE,
                      control_.k_WMC,
                      control_.k_NST,
                      control_.c_est,
                      omega,
                      v,
                      soil_.p,
                      soil_.q,
                      soil_.e,
                      robot_.state().v};

  // Robot and plant at the plant step; the wheel turns and travels during the cycle.
  const double dt = x.dt;
  for (int i = 0; i < substeps_; ++i) {
    const double ts = t + (i + 0.5) * dt;
    const double w = omega_at(ts);
    robot_.step(dt);
    phi_ += w * dt;
    z_w_ = robot_.state().z + model::effective_radius(config_.plant.wheel, phi_);
    const double speed = (1.0 - x.slip) * config_.plant.wheel.radius * w;
    if (plant_.step(soil_, {z_w_ - config_.plant.soil.z_g0, w, speed}, dt, out_) !=
        model::PlantStatus::kOk)
      return ExperimentStatus::kNonFinite;
  }
  ++k_;
  return ExperimentStatus::kOk;
}

std::vector<TimeseriesRow> run_experiment(const ExperimentConfig& config, bool* aborted) {
  Experiment ex(config);
  std::vector<TimeseriesRow> rows(static_cast<std::size_t>(ex.cycles()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (ex.step(rows[i]) != ExperimentStatus::kOk)
      throw NumericalError(fmt::format(
          "simulation blew up (non-finite or out-of-range state or measurement) at t = {} s; "
          "nothing written",
          static_cast<double>(i) * config.robot.cycle));
  }
  if (aborted != nullptr) *aborted = ex.aborted();
  return rows;
}

}  // namespace terraforce::sim
