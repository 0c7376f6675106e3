#pragma once
//! @file
//! Planning an identification experiment (`terraforce trajectory`): alternating loading and
//! unloading phases with growing penetration, holds in between, contact never lost
//! (paper II-C, Fig. 5).

#include <string>

#include "terraforce/model/prescribed_motion.hpp"

namespace terraforce::fit {

/// The motion, phase by phase: approach from `start_height` above the surface, then
/// `cycles` times: load at `load_speed` to depth k/cycles * `max_depth`, hold `hold`, unload by
/// `unload_depth` at `unload_speed`, hold `hold`.
struct LoadingTrajectoryOptions {
  int cycles = 4;               //!< loading/unloading cycles
  double max_depth = 0.02;      //!< depth of the last loading [m]
  double start_height = 0.002;  //!< start above the surface [m]
  double load_speed = 0.01;     //!< [m/s]
  double unload_speed = 0.01;   //!< [m/s]
  /// How far each unloading goes back [m]; must stay below the elastic deflection
  /// sigma/c1 (about 0.1..1 mm) to keep contact. <= 0: derive it with unloaded_fraction.
  double unload_depth = 0.0;
  /// With unload_depth <= 0: unload by this fraction of the elastic deflection that the given
  /// soil would show at the peak (force drops to about 1 - fraction of the peak).
  double unload_fraction = 0.7;
  double hold = 2.0;     //!< each hold [s]
  double rate = 1000.0;  //!< samples per second [Hz]

  /// Ceres style: true when valid, else writes the first violation into `*error`.
  bool IsValid(std::string* error) const;
};

/// Generates the motion (z = depth below z_g0, omega and v empty). For unload_depth <= 0 the
/// unloading depth of cycle k is unloaded_fraction * sigma_peak / c1 of `plant`'s soil (virgin
/// curve at that depth). Throws ConfigError when the options are invalid.
model::PrescribedMotion make_loading_trajectory(const LoadingTrajectoryOptions& options,
                                                const model::WheelSoilParams& plant);

}  // namespace terraforce::fit
