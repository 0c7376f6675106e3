#pragma once
//! @file
//! Parameters of the fixed-slip single-wheel benchmark experiment (MODEL.md section 7).

#include <optional>
#include <string_view>

#include "terraforce/core/validation.hpp"

namespace terraforce::sim {

struct ExperimentParams {
  double f_des = 150.0;    //!< vertical force setpoint [N]
  double h0 = 0.005;       //!< start height of the lowest point above the surface [m]
  double t_set = 8.0;      //!< setting phase duration T_set [s]
  double t_ramp = 2.0;     //!< rotation ramp up / down duration [s]
  double t_drive = 20.0;   //!< constant-speed drive duration [s]
  double t_hold = 3.0;     //!< hold after the ramp down [s]
  double omega_set = 0.4;  //!< steady wheel angular speed [rad/s]
  double slip = 0.2;       //!< fixed slip s = 1 - v / (r omega) [-]
  double dt = 0.001;       //!< plant step [s]; robot.cycle must be a multiple of it

  /// Total duration [s].
  [[nodiscard]] double duration() const noexcept {
    return t_set + t_ramp + t_drive + t_ramp + t_hold;
  }
};

[[nodiscard]] std::optional<Violation> check(const ExperimentParams& params,
                                             std::string_view prefix = "experiment");

}  // namespace terraforce::sim
