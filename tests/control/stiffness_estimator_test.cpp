#include "terraforce/control/stiffness_estimator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "terraforce/core/error.hpp"

namespace terraforce::control {
namespace {

constexpr double kTs = 0.004;       // RSI cycle [s]
constexpr double kNoiseStd = 1.5;   // sensor noise [N] (MODEL.md 5 default)
constexpr double kSurface = 0.002;  // true soil surface z_s [m] (wheel-centre coordinate)

// Linear spring F = k (z - z_s) for z > z_s, else 0 (no tension), plus sensor noise.
struct NoisySpring {
  double k;
  std::mt19937_64 rng{20190416};
  std::normal_distribution<double> noise{0.0, kNoiseStd};
  double force(double z) { return (z > kSurface ? k * (z - kSurface) : 0.0) + noise(rng); }
};

TEST(ScalarRls, RecoversASlopeAndForgetsAnOldOne) {
  ScalarRls rls(1.0, 1e6, 0.99);
  // Noise-free data: the error contracts by about lambda per sample once P is in steady state.
  for (int i = 0; i < 2000; ++i) rls.update(1e-3 * (1 + i % 7), 5.0 * 1e-3 * (1 + i % 7));
  EXPECT_NEAR(rls.estimate(), 5.0, 1e-6);
  for (int i = 0; i < 2000; ++i) rls.update(1e-3 * (1 + i % 7), 2.0 * 1e-3 * (1 + i % 7));
  EXPECT_NEAR(rls.estimate(), 2.0, 1e-6);
  EXPECT_GT(rls.covariance(), 0.0);
  EXPECT_LE(rls.covariance(), 1e6);  // bounded by p0: no wind-up
}

TEST(ScalarRls, WithoutForgettingAStepChangeIsTrackedOnlySlowly) {
  // The counterpart of the test above: lambda = 1 averages over all data, so after the same
  // 2000 samples the estimate is still far from the new slope. Forgetting is what tracks.
  ScalarRls rls(1.0, 1e6, 1.0);
  for (int i = 0; i < 500; ++i) rls.update(1e-3, 5e-3);
  for (int i = 0; i < 2000; ++i) rls.update(1e-3, 2e-3);
  EXPECT_GT(std::abs(rls.estimate() - 2.0), 0.3);
}

TEST(SoilStiffnessEstimator, ReportsC0UntilTheSurfaceIsFoundInTheSettingPhase) {
  StiffnessEstimatorParams p;
  SoilStiffnessEstimator est(p);
  // Contact outside the setting phase does not define the surface.
  EXPECT_EQ(est.update(500.0, 0.01, false), p.c0);
  EXPECT_FALSE(est.surface_found());
  EXPECT_EQ(est.update(5.0, 0.0, true), p.c0);  // below the 10 N threshold
  EXPECT_FALSE(est.surface_found());
  EXPECT_EQ(est.update(10.5, 0.001, true), p.c0);
  EXPECT_TRUE(est.surface_found());
  EXPECT_EQ(est.surface(), 0.001);
  // Still within min_deflection of the surface: c0; beyond it the estimate moves.
  EXPECT_EQ(est.update(50.0, 0.001 + 0.8 * p.min_deflection, false), p.c0);
  EXPECT_GT(est.update(50.0, 0.001 + 1.2 * p.min_deflection, false), 1.5 * p.c0);
  // The surface is kept for the rest of the run, even after leaving the setting phase.
  est.update(11.0, 0.0005, true);
  EXPECT_EQ(est.surface(), 0.001);
  est.reset();
  EXPECT_FALSE(est.surface_found());
  EXPECT_EQ(est.c_est(), p.c0);
}

// Drive the wheel from above the surface 20 mm into a noisy spring and hold: the secant
// estimate converges to k up to the known bias of eq. 24. r_sur is detected where the force
// first exceeds 10 N, i.e. about 10 N / k below the true surface, so F = k (z - r_sur) + ~10 N
// and the secant settles at k * (z - z_s) / (z - r_sur): +0.5 % at 20 mm for k = 1e5.
TEST(SoilStiffnessEstimator, SecantConvergesToTrueStiffnessUnderNoise) {
  for (double k : {2.0e4, 1.0e5, 6.0e5}) {
    NoisySpring spring{k};
    StiffnessEstimatorParams p;  // c0 = 1e5: the prior is wrong for 2e4 and 6e5
    SoilStiffnessEstimator est(p);
    const double z_end = kSurface + 0.020;
    double z = kSurface - 0.005;
    for (int i = 0; i < 5000; ++i) {
      z = std::min(z + 2.5e-3 * kTs, z_end);  // 2.5 mm/s approach, then hold
      est.update(spring.force(z), z, true);
    }
    ASSERT_TRUE(est.surface_found());
    // Detection within a few noise standard deviations of the 10 N point.
    EXPECT_NEAR(est.surface(), kSurface + 10.0 / k, 4.0 * kNoiseStd / k + 2.5e-3 * kTs) << k;
    const double expected = k * (z_end - kSurface) / (z_end - est.surface());
    // Noise on the estimate: 1.5 N / 20 mm / sqrt(~200 effective samples) ~ 5 N/m.
    EXPECT_NEAR(est.c_est(), expected, 1e-3 * k) << k;
    EXPECT_NEAR(est.c_est(), k, 0.03 * k) << k;
  }
}

TEST(SoilStiffnessEstimator, SecantTracksAStepChangeOfStiffness) {
  NoisySpring spring{1.0e5};
  StiffnessEstimatorParams p;
  SoilStiffnessEstimator est(p);
  double z = kSurface - 0.002;
  const double z_end = kSurface + 0.010;
  for (int i = 0; i < 3000; ++i) {
    z = std::min(z + 5e-3 * kTs, z_end);
    est.update(spring.force(z), z, i < 2000);
  }
  const double before = est.c_est();
  EXPECT_NEAR(before, 1.0e5, 0.03e5);
  spring.k = 3.0e5;  // harder soil under the same deflection
  for (int i = 0; i < 1000; ++i) est.update(spring.force(z), z, false);
  // lambda = 0.99: the old data weighs 0.99^1000 = 4e-5 after 4 s.
  const double expected = spring.k * (z_end - kSurface) / (z_end - est.surface());
  EXPECT_NEAR(est.c_est(), expected, 0.003 * spring.k);
}

// The incremental (tangent) estimate needs no surface position, so it has no threshold bias;
// the wheel oscillates in contact.
TEST(SoilStiffnessEstimator, IncrementalConvergesToTrueStiffnessAndTracksAStep) {
  NoisySpring spring{2.0e5};
  StiffnessEstimatorParams p;
  p.kind = StiffnessEstimator::kIncremental;
  SoilStiffnessEstimator est(p);
  auto run = [&](int from, int to) {
    for (int i = from; i < to; ++i) {
      const double t = i * kTs;
      const double z = kSurface + 0.004 + 0.002 * std::sin(2.0 * std::numbers::pi * 0.5 * t);
      est.update(spring.force(z), z, true);
    }
  };
  run(0, 10000);
  // Per 40 ms dF up to 50 N against 2.1 N differential noise; ~200 effective updates.
  EXPECT_NEAR(est.c_est(), 2.0e5, 0.04 * 2.0e5);
  spring.k = 5.0e4;
  run(10000, 20000);
  EXPECT_NEAR(est.c_est(), 5.0e4, 0.08 * 5.0e4);
}

// Hard soil: the wheel moves only +-50 um (+-100 N); increments over fixed intervals carry
// no selection bias (a threshold on dF gave -24 % here).
TEST(SoilStiffnessEstimator, IncrementalEstimatesAHardSoilFromForceIncrements) {
  NoisySpring spring{2.0e6};
  StiffnessEstimatorParams p;
  p.kind = StiffnessEstimator::kIncremental;
  SoilStiffnessEstimator est(p);
  for (int i = 0; i < 10000; ++i) {
    const double t = i * kTs;
    const double z = kSurface + 1e-4 + 5e-5 * std::sin(2.0 * std::numbers::pi * 1.0 * t);
    est.update(spring.force(z), z, true);
  }
  EXPECT_NEAR(est.c_est(), 2.0e6, 0.1 * 2.0e6);
}

TEST(SoilStiffnessEstimator, EstimateStaysPositiveAndBoundedOnGarbage) {
  StiffnessEstimatorParams p;
  for (auto kind : {StiffnessEstimator::kSecant, StiffnessEstimator::kIncremental}) {
    p.kind = kind;
    SoilStiffnessEstimator est(p);
    est.update(20.0, 0.0, true);  // surface at 0
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> f(-1e6, 1e6);
    std::uniform_real_distribution<double> z(-0.01, 0.05);
    for (int i = 0; i < 10000; ++i) {
      const double c = est.update(f(rng), z(rng), false);
      ASSERT_TRUE(std::isfinite(c));
      ASSERT_GE(c, p.c_min_ratio * p.c0);
      ASSERT_LE(c, p.c_max_ratio * p.c0);
    }
    const double before = est.c_est();
    EXPECT_EQ(est.update(std::numeric_limits<double>::quiet_NaN(), 0.01, false), before);
  }
}

TEST(SoilStiffnessEstimator, RejectsInvalidParameters) {
  StiffnessEstimatorParams p;
  p.lambda = 1.5;
  EXPECT_THROW(SoilStiffnessEstimator{p}, ConfigError);
  EXPECT_EQ(check(p)->message, "stiffness.lambda = 1.5: must be in (0, 1]");
}

}  // namespace
}  // namespace terraforce::control
