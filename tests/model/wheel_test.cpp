#include "terraforce/model/wheel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace terraforce::model {
namespace {

TEST(Wheel, SmoothRimHasConstantRadius) {
  WheelParams w;
  for (double phi = -10; phi < 10; phi += 0.1) EXPECT_EQ(effective_radius(w, phi), w.radius);
}

TEST(Wheel, EffectiveRadiusHasTheGrouserPeriodAndExtremes) {
  WheelParams w;
  w.radius = 0.125;
  w.grouser_count = 12;
  w.grouser_height = 0.01;
  const double pitch = 2.0 * std::numbers::pi / w.grouser_count;
  // Maximum r + h_g with a grouser straight down.
  EXPECT_DOUBLE_EQ(effective_radius(w, 0.0), w.radius + w.grouser_height);
  EXPECT_DOUBLE_EQ(effective_radius(w, 3 * pitch), w.radius + w.grouser_height);
  // Between grousers: (r + h_g) cos(pi/N) = 0.135 * 0.9659 = 0.1304 > r, so that is the minimum.
  const double mid = (w.radius + w.grouser_height) * std::cos(std::numbers::pi / 12);
  EXPECT_NEAR(effective_radius(w, pitch / 2), mid, 1e-15);
  double lo = 1e9, hi = 0;
  for (int i = 0; i < 10000; ++i) {
    const double phi = -7.0 + 14.0 * i / 10000.0;
    const double r = effective_radius(w, phi);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    EXPECT_NEAR(r, effective_radius(w, phi + pitch), 1e-12);  // period
    EXPECT_NEAR(r, effective_radius(w, -phi), 1e-12);         // symmetric
  }
  EXPECT_NEAR(hi, w.radius + w.grouser_height, 1e-6);
  EXPECT_NEAR(lo, mid, 1e-6);
}

TEST(Wheel, FewGrousersLetTheRimTouchBetweenThem) {
  WheelParams w;
  w.radius = 0.1;
  w.grouser_count = 4;  // (r + h_g) cos(45 deg) < r
  w.grouser_height = 0.01;
  EXPECT_DOUBLE_EQ(effective_radius(w, std::numbers::pi / 4), w.radius);
  // the rim is the lowest point where (r + h_g) cos psi <= r
  const double psi_c = std::acos(w.radius / (w.radius + w.grouser_height));
  EXPECT_DOUBLE_EQ(effective_radius(w, psi_c + 1e-3), w.radius);
  EXPECT_GT(effective_radius(w, psi_c - 1e-3), w.radius);
}

TEST(Wheel, CheckNamesTheParameter) {
  WheelParams w;
  w.radius = -1;
  EXPECT_EQ(check(w)->message, "wheel.radius = -1: must be > 0");
  w = WheelParams{};
  w.grouser_count = -2;
  EXPECT_EQ(check(w)->message, "wheel.grousers.count = -2: must be an integer in [0, 1000]");
  w = WheelParams{};
  w.grouser_height = -0.01;
  EXPECT_EQ(check(w)->message, "wheel.grousers.height = -0.01: must be >= 0");
  EXPECT_FALSE(check(WheelParams{}).has_value());
}

}  // namespace
}  // namespace terraforce::model
