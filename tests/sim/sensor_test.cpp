#include "terraforce/sim/sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace terraforce::sim {
namespace {

TEST(ForceSensor, SameSeedSameSamplesOtherSeedOthers) {
  SensorParams p;
  p.seed = 11;
  ForceSensor a(p), b(p);
  p.seed = 12;
  ForceSensor c(p);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.measure(100.0);
    EXPECT_EQ(x, b.measure(100.0));
    differ += x != c.measure(100.0);
  }
  EXPECT_EQ(differ, 1000);
}

TEST(ForceSensor, NoiseHasTheConfiguredMeanAndStandardDeviation) {
  SensorParams p;
  p.noise_std = 1.5;
  p.bias = 2.0;
  ForceSensor s(p);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double e = s.measure(50.0) - 50.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  const double std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 2.0, 5 * 1.5 / std::sqrt(n));  // 5 sigma of the sample mean
  EXPECT_NEAR(std, 1.5, 0.02);
}

TEST(ForceSensor, ZeroNoiseIsExact) {
  SensorParams p;
  p.noise_std = 0;
  ForceSensor s(p);
  EXPECT_EQ(s.measure(12.5), 12.5);
  p.noise_std = -1;
  EXPECT_EQ(check(p)->message, "sensor.noise_std = -1: must be >= 0");
}

}  // namespace
}  // namespace terraforce::sim
