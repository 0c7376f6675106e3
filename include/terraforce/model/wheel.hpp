#pragma once
//! @file
//! Wheel geometry and the grouser extension (MODEL.md section 3, [extension]).

#include <optional>
#include <string_view>

#include "terraforce/core/validation.hpp"

namespace terraforce::model {

/// Rigid wheel. Grousers are off with `grouser_count = 0` (or height 0).
struct WheelParams {
  double radius = 0.125;        //!< rim radius r [m]
  double width = 0.10;          //!< rim width b [m]
  int grouser_count = 0;        //!< N_g, number of grousers on the rim (0 = smooth rim)
  double grouser_height = 0.0;  //!< h_g [m]
};

[[nodiscard]] std::optional<Violation> check(const WheelParams& params,
                                             std::string_view prefix = "wheel");

/// Distance from the wheel centre to its lowest point at wheel angle phi [m]:
/// r_eff = max(r, (r + h_g) cos psi), psi the angle from straight down to the nearest grouser
/// (a grouser points straight down at phi = 0). Period 2 pi / N_g in phi.
[[nodiscard]] double effective_radius(const WheelParams& wheel, double phi) noexcept;

/// Angle from straight down to the nearest grouser, in [0, pi/N_g] [rad].
[[nodiscard]] double nearest_grouser_angle(int grouser_count, double phi) noexcept;

}  // namespace terraforce::model
