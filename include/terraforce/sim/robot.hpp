#pragma once
//! @file
//! The robot's vertical position loop as a black box (MODEL.md section 4): a pure delay of
//! n_d RSI cycles, then a second-order lag (f_n, zeta) with a velocity limit.

#include <array>
#include <optional>
#include <string_view>

#include "terraforce/core/validation.hpp"

namespace terraforce::sim {

struct RobotParams {
  double cycle = 0.004;  //!< RSI cycle T_s [s] (KUKA RSI: 4 or 12 ms)
  int delay_cycles = 3;  //!< pure delay n_d [cycles]
  double f_n = 8.0;      //!< natural frequency of the position loop [Hz]
  double zeta = 0.8;     //!< damping ratio [-]
  double v_max = 0.25;   //!< vertical velocity limit [m/s]
};

[[nodiscard]] std::optional<Violation> check(const RobotParams& params,
                                             std::string_view prefix = "robot");

/// Vertical TCP state; z down positive [m].
struct RobotState {
  double z = 0.0;  //!< TCP (wheel centre) position [m]
  double v = 0.0;  //!< TCP velocity [m/s]
};

/// Position-controlled robot. `command()` once per RSI cycle, `step()` once per plant step.
class Robot {
 public:
  static constexpr int kMaxDelayCycles = 64;

  /// Validates (throws ConfigError). `z0` is the initial TCP position [m].
  Robot(const RobotParams& params, double z0);

  /// Enqueue this cycle's commanded position; the one commanded n_d cycles ago becomes active.
  void command(double z_cmd) noexcept;
  /// Advance the second-order lag by dt [s] (semi-implicit, with velocity limit).
  void step(double dt) noexcept;

  [[nodiscard]] const RobotState& state() const noexcept { return state_; }
  [[nodiscard]] double active_command() const noexcept { return active_; }
  [[nodiscard]] const RobotParams& params() const noexcept { return params_; }

 private:
  RobotParams params_;
  double omega_n_;  // 2 pi f_n [rad/s], derived once
  RobotState state_;
  std::array<double, kMaxDelayCycles + 1> queue_{};  // ring buffer of delayed commands
  int head_ = 0;
  double active_ = 0.0;
};

}  // namespace terraforce::sim
