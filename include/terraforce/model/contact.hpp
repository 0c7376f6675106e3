#pragma once
//! @file
//! Contact model (paper II-B, eqs. 7-14): contact angle, area, length and the closed-form
//! vertical force of a linear stress distribution over the embedded rim.

#include <algorithm>
#include <cmath>

namespace terraforce::model {

/// Contact geometry for sinkage w_c = clamp(D, 0, 2r) of a rim of radius r and width b.
struct ContactGeometry {
  double sinkage = 0.0;     //!< w_c [m]
  double half_angle = 0.0;  //!< acos((r - w_c)/r) [rad], theta/2
  double angle = 0.0;       //!< contact angle theta (eq. 8) [rad]
  double area = 0.0;        //!< A = b r theta (eq. 7) [m^2]
  double length = 0.0;      //!< l_c = r acos((r - w_c)/r) (eq. 10) [m]
};

/// acos((r - w)/r) computed as 2 asin(sqrt(w / 2r)): the same angle without the cancellation
/// of acos near 1 at small sinkage (where the contact starts).
inline double contact_half_angle(double sinkage, double radius) {
  const double w = std::clamp(sinkage, 0.0, 2.0 * radius);
  return 2.0 * std::asin(std::sqrt(w / (2.0 * radius)));
}

/// Geometry of eqs. 7, 8 and 10 at depth D of the lowest point below z_g0.
inline ContactGeometry contact_geometry(double depth, double radius, double width) {
  ContactGeometry g;
  g.sinkage = std::clamp(depth, 0.0, 2.0 * radius);
  g.half_angle = contact_half_angle(g.sinkage, radius);
  g.angle = 2.0 * g.half_angle;
  g.area = width * radius * g.angle;
  g.length = radius * g.half_angle;
  return g;
}

/// Closed-form vertical force (eq. 13): F = b r sigma_max acos((r - w_c)/r) = A/2 sigma_max [N].
template <typename T>
T contact_force(const ContactGeometry& g, const T& sigma_max) {
  return sigma_max * (g.area * 0.5);
}

}  // namespace terraforce::model
