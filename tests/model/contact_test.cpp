#include "terraforce/model/contact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace terraforce::model {
namespace {

constexpr double kR = 0.125;
constexpr double kB = 0.1;

// Eq. 12 integrated numerically: F = 2 * int_0^b int_0^lc sigma_max (1 - s/lc) ds dy,
// composite Simpson in s (the integrand is constant in y).
double force_by_quadrature(double depth, double sigma_max) {
  const double w = std::clamp(depth, 0.0, 2.0 * kR);
  const double lc = kR * std::acos((kR - w) / kR);  // eq. 10 as printed
  if (lc == 0.0) return 0.0;
  const int n = 2000;  // even
  const double h = lc / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double s = i * h;
    const double f = sigma_max * (1.0 - s / lc);
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  return 2.0 * kB * sum * h / 3.0;
}

TEST(Contact, ClosedFormEqualsNumericalIntegralOverWholeSinkageRange) {
  const double sigma = 5.0e4;
  for (int i = 0; i <= 200; ++i) {
    const double depth = 2.0 * kR * i / 200.0;
    const ContactGeometry g = contact_geometry(depth, kR, kB);
    const double closed = contact_force(g, sigma);
    const double numeric = force_by_quadrature(depth, sigma);
    EXPECT_NEAR(closed, numeric, 1e-9 * std::max(1.0, numeric)) << "depth " << depth;
    // eq. 13 as printed: F = b r sigma acos((r - w)/r)
    EXPECT_NEAR(closed, kB * kR * sigma * std::acos((kR - g.sinkage) / kR),
                1e-9 * std::max(1.0, closed));
  }
}

TEST(Contact, GeometryMatchesEquations7To10AndLimits) {
  ContactGeometry g = contact_geometry(kR, kR, kB);  // half sunk: theta = pi
  EXPECT_NEAR(g.angle, std::numbers::pi, 1e-12);
  EXPECT_NEAR(g.area, kB * kR * std::numbers::pi, 1e-12);
  EXPECT_NEAR(g.length, kR * std::numbers::pi / 2.0, 1e-12);
  g = contact_geometry(2.0 * kR, kR, kB);  // fully sunk: theta = 2 pi
  EXPECT_NEAR(g.angle, 2.0 * std::numbers::pi, 1e-12);
  g = contact_geometry(5.0 * kR, kR, kB);  // clamped at 2r
  EXPECT_DOUBLE_EQ(g.sinkage, 2.0 * kR);
  g = contact_geometry(-0.01, kR, kB);  // above the surface
  EXPECT_EQ(g.angle, 0.0);
  EXPECT_EQ(contact_force(g, 1e5), 0.0);
  // F = A/2 * sigma (eq. 14)
  g = contact_geometry(0.02, kR, kB);
  EXPECT_DOUBLE_EQ(contact_force(g, 2.0), g.area);
}

TEST(Contact, HalfAngleIsAccurateAtTinySinkage) {
  // acos(1 - x) = sqrt(2x) (1 + x/12 + ...): the asin form keeps full precision where the
  // printed acos form loses half the digits.
  const double w = 1e-12;
  const double expected = std::sqrt(2.0 * w / kR) * (1.0 + w / kR / 12.0);
  EXPECT_NEAR(contact_half_angle(w, kR), expected, 1e-15 * expected);
}

}  // namespace
}  // namespace terraforce::model
