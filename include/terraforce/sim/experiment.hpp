#pragma once
//! @file
//! The fixed-slip single-wheel benchmark experiment (MODEL.md section 7): the simulated
//! testbench (robot position loop, force sensor, wheel-soil plant) closed by the force
//! controller. Multi-rate: plant and robot at experiment.dt, sensor and controller at the RSI
//! cycle.

#include <cstdint>
#include <optional>
#include <vector>

#include "terraforce/control/force_controller.hpp"
#include "terraforce/model/wheel_soil.hpp"
#include "terraforce/sim/experiment_params.hpp"
#include "terraforce/sim/robot.hpp"
#include "terraforce/sim/sensor.hpp"

namespace terraforce::sim {

/// Everything one experiment needs.
struct ExperimentConfig {
  model::WheelSoilParams plant;  //!< soil, wheel, motion
  RobotParams robot;
  SensorParams sensor;
  control::ControllerParams controller;  //!< `cycle` must equal robot.cycle
  ExperimentParams experiment;
};

/// Validates every part and the cross-constraints (controller.cycle == robot.cycle, the RSI
/// cycle a whole multiple of the plant step, the robot loop resolved by the plant step).
[[nodiscard]] std::optional<Violation> check(const ExperimentConfig& config);

enum class Phase : std::uint8_t { kSetting = 0, kDrive = 1, kStop = 2 };

/// One RSI cycle of the experiment: the columns of timeseries.csv (INTERFACE.md).
struct TimeseriesRow {
  double t;  //!< [s]
  Phase phase;
  double z_tcp;  //!< robot TCP (wheel centre) [m], down positive
  double z_w;    //!< wheel's lowest point [m]
  double F;      //!< true soil force [N]
  double F_mea;  //!< measured force [N]
  double f_des;  //!< setpoint [N]
  double error;  //!< f_des - F [N] (true force)
  double x_f;    //!< controller's position correction [m]
  double A_gain, k_NFE, k_WMC, k_NST, c_est;
  double omega;    //!< wheel angular speed [rad/s]
  double v;        //!< travel speed [m/s]
  double p, q, e;  //!< soil state [m]
  double v_tcp;    //!< robot vertical speed [m/s] (for the impact speed; not in the CSV)
};

/// Result of one RSI cycle of the simulation.
enum class [[nodiscard]] ExperimentStatus{kOk, kFinished, kNonFinite};

/// The closed-loop testbench. `step()` advances one RSI cycle; noexcept, no allocation.
class Experiment {
 public:
  /// Validates the configuration (throws ConfigError).
  explicit Experiment(const ExperimentConfig& config);

  /// One RSI cycle: measure, control, command the robot, then advance robot and plant by
  /// T_s in plant steps. Fills `row` with the state at the start of the cycle.
  ExperimentStatus step(TimeseriesRow& row) noexcept;

  [[nodiscard]] long cycles() const noexcept { return cycles_total_; }
  [[nodiscard]] bool aborted() const noexcept { return controller_.aborted(); }
  [[nodiscard]] const ExperimentConfig& config() const noexcept { return config_; }

  /// Wheel angular speed setpoint at time t [rad/s] (ramp up, hold, ramp down, hold).
  [[nodiscard]] double omega_at(double t) const noexcept;
  [[nodiscard]] Phase phase_at(double t) const noexcept;

 private:
  ExperimentConfig config_;
  model::WheelSoil plant_;
  Robot robot_;
  ForceSensor sensor_;
  control::ForceController controller_;
  int substeps_;       // plant steps per RSI cycle
  long cycles_total_;  // RSI cycles in the experiment
  double z_tcp0_;      // initial TCP position [m]
  model::SoilState soil_;
  model::WheelSoilOutput out_;
  double phi_ = 0.0;  // wheel angle [rad]
  double z_w_ = 0.0;  // wheel's lowest point [m]
  long k_ = 0;        // cycle index
  control::ControlOutput control_;
};

/// Runs a whole experiment; throws NumericalError on blow-up (nothing is returned then).
/// `aborted`, if given, receives whether the controller hit its force limit.
std::vector<TimeseriesRow> run_experiment(const ExperimentConfig& config,
                                          bool* aborted = nullptr);

}  // namespace terraforce::sim
