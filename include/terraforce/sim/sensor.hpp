#pragma once
//! @file
//! Six-axis force/torque sensor, vertical channel (MODEL.md section 5):
//! F_mea = F + bias + n, n ~ N(0, noise_std^2) from a seeded generator.

#include <cstdint>
#include <optional>
#include <random>
#include <string_view>

#include "terraforce/core/validation.hpp"

namespace terraforce::sim {

struct SensorParams {
  double noise_std = 1.5;  //!< sigma_n [N]
  double bias = 0.0;       //!< constant offset [N]
  std::uint64_t seed = 1;  //!< noise seed: same seed, same run, bit for bit
};
// The scenario key sensor.lowpass_hz sets control::ControllerParams::lowpass_hz: the filter
// runs in the controller, which on a real testbench receives the raw sensor signal.

[[nodiscard]] std::optional<Violation> check(const SensorParams& params,
                                             std::string_view prefix = "sensor");

class ForceSensor {
 public:
  explicit ForceSensor(const SensorParams& params);  // validates (throws ConfigError)

  /// One sample of the true force F [N]. No allocation.
  [[nodiscard]] double measure(double force) noexcept {
    return force + params_.bias + params_.noise_std * normal_(rng_);
  }

 private:
  SensorParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace terraforce::sim
