#include "terraforce/model/wheel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace terraforce::model {

std::optional<Violation> check(const WheelParams& p, std::string_view prefix) {
  Validator v(prefix);
  v.positive("radius", p.radius)
      .positive("width", p.width)
      .integer_range("grousers.count", p.grouser_count, 0, 1000)
      .non_negative("grousers.height", p.grouser_height)
      .require(p.grouser_height <= p.radius, "grousers.height", p.grouser_height,
               "must be <= wheel.radius");
  return v.violation();
}

double nearest_grouser_angle(int grouser_count, double phi) noexcept {
  if (grouser_count <= 0) return 0.0;
  // Position between two grousers as a fraction of the pitch (floor, not fmod: this runs in
  // every plant step).
  const double pitch = 2.0 * std::numbers::pi / grouser_count;
  const double x = phi / pitch;
  const double frac = x - std::floor(x);
  return pitch * std::min(frac, 1.0 - frac);
}

double effective_radius(const WheelParams& wheel, double phi) noexcept {
  if (wheel.grouser_count <= 0 || wheel.grouser_height <= 0.0) return wheel.radius;
  const double psi = nearest_grouser_angle(wheel.grouser_count, phi);
  return std::max(wheel.radius, (wheel.radius + wheel.grouser_height) * std::cos(psi));
}

}  // namespace terraforce::model
