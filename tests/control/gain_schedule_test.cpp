#include "terraforce/control/gain_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace terraforce::control {
namespace {

// A one-sided step of 1e-9 around a breakpoint: a jump in a line would show up as a
// difference far larger than slope * 1e-9 (slopes here are < 1e5 even at the NFE root).
constexpr double kEps = 1e-9;

TEST(NormalizedForceError, IsAbsoluteErrorOverSetpointAndSafeAtZeroSetpoint) {
  EXPECT_DOUBLE_EQ(normalized_force_error(-20.0, 200.0), 0.1);
  EXPECT_DOUBLE_EQ(normalized_force_error(20.0, 200.0), 0.1);
  EXPECT_EQ(normalized_force_error(0.0, 0.0), 0.0);
  EXPECT_TRUE(std::isinf(normalized_force_error(1.0, 0.0)));
}

TEST(NfeGain, RegionsAcceptableTransitionalUnacceptable) {
  const AacParams p;  // g0 0.05, g1 0.5, v0 0.5, v1 3
  // A: acceptable, lower limit.
  EXPECT_EQ(nfe_gain(0.0, p), p.v0);
  EXPECT_EQ(nfe_gain(0.03, p), p.v0);
  // B: square-root transition; at a quarter of the way in, half of the gain step.
  const double quarter = p.g0 + 0.25 * (p.g1 - p.g0);
  EXPECT_NEAR(nfe_gain(quarter, p), p.v0 + 0.5 * (p.v1 - p.v0), 1e-12);
  const double x = 0.3;
  EXPECT_NEAR(nfe_gain(x, p), p.v0 + (p.v1 - p.v0) * std::sqrt((x - p.g0) / (p.g1 - p.g0)), 1e-12);
  // C: unacceptable, upper limit.
  EXPECT_EQ(nfe_gain(0.5, p), p.v1);
  EXPECT_EQ(nfe_gain(7.0, p), p.v1);
  EXPECT_EQ(nfe_gain(std::numeric_limits<double>::infinity(), p), p.v1);
}

TEST(NfeGain, ContinuousAtBreakpointsAndMonotone) {
  const AacParams p;
  // sqrt transition: the step just above g0 is (v1 - v0) sqrt(eps / (g1 - g0)) ~ 1e-4.
  EXPECT_NEAR(nfe_gain(p.g0 + kEps, p), nfe_gain(p.g0 - kEps, p), 1e-3);
  EXPECT_NEAR(nfe_gain(p.g1 - kEps, p), nfe_gain(p.g1 + kEps, p), 1e-6);
  double prev = nfe_gain(0.0, p);
  for (double f = 0.0; f < 1.0; f += 1e-3) {
    const double k = nfe_gain(f, p);
    EXPECT_GE(k, prev - 1e-15) << f;
    EXPECT_GE(k, p.v0);
    EXPECT_LE(k, p.v1);
    prev = k;
  }
}

TEST(WmcGain, ProportionalBelowOneSaturatedAbove) {
  AacParams p;
  p.vm = 1.5;
  EXPECT_EQ(wmc_ratio(1.0, 0.0), 0.0);  // no rotation planned: no compensation
  EXPECT_DOUBLE_EQ(wmc_ratio(-0.25, 0.5), 0.5);
  EXPECT_EQ(wmc_gain(0.0, p), 0.0);
  EXPECT_DOUBLE_EQ(wmc_gain(0.4, p), 0.6);
  EXPECT_EQ(wmc_gain(1.0, p), 1.5);
  EXPECT_EQ(wmc_gain(3.0, p), 1.5);
  EXPECT_NEAR(wmc_gain(1.0 - kEps, p), wmc_gain(1.0 + kEps, p), 1e-8);
}

// Pinned characteristic-line parameters (independent of the project's tuned defaults).
AacParams pinned() {
  AacParams p;
  p.g0 = 0.05;
  p.g1 = 0.5;
  p.v0 = 0.5;
  p.v1 = 3.0;
  p.vm = 1.0;
  p.gs = 0.1;
  p.vs = 5.0;
  p.gh = 5.0;
  p.vh = 0.2;
  p.c0 = 1e5;
  return p;
}

TEST(NstGain, FourRegionsAndTheirValues) {
  const AacParams p = pinned();  // gs 0.1, vs 5, gh 5, vh 0.2
  // A: soft saturation.
  EXPECT_EQ(nst_gain(0.0, p), p.vs);
  EXPECT_EQ(nst_gain(0.05, p), p.vs);
  // B: soft transition, linear from vs at gs to 1 at 1: midpoint gives the mean.
  EXPECT_NEAR(nst_gain(0.55, p), 0.5 * (p.vs + 1.0), 1e-12);
  // Nominal soil: no correction.
  EXPECT_DOUBLE_EQ(nst_gain(1.0, p), 1.0);
  // C: hard transition, linear from 1 at 1 to vh at gh.
  EXPECT_NEAR(nst_gain(3.0, p), 0.5 * (1.0 + p.vh), 1e-12);
  // D: hard saturation.
  EXPECT_EQ(nst_gain(5.0, p), p.vh);
  EXPECT_EQ(nst_gain(100.0, p), p.vh);
}

TEST(NstGain, ContinuousAtEveryBreakpoint) {
  const AacParams p;
  for (double b : {p.gs, 1.0, p.gh}) {
    // Slopes are at most (vs - 1) / (1 - gs) = 4.4: a 2e-9 interval moves < 1e-8.
    EXPECT_NEAR(nst_gain(b - kEps, p), nst_gain(b + kEps, p), 1e-8) << b;
  }
  double prev = nst_gain(0.0, p);
  for (double c = 0.0; c < 10.0; c += 1e-3) {
    const double k = nst_gain(c, p);
    EXPECT_LE(k, prev + 1e-15) << c;  // stiffer soil never raises the gain
    prev = k;
  }
}

TEST(AacGain, CombinesFactorsAsEq25) {
  const AacParams p = pinned();
  // |e| / f_des = 0.5 -> v1 = 3; omega ratio 0.5 -> 0.5; c_est = 3 c0 -> 0.6.
  const GainFactors g = aac_gain(-100.0, 200.0, 1.0, 2.0, 3.0 * p.c0, p);
  EXPECT_EQ(g.k_nfe, 3.0);
  EXPECT_DOUBLE_EQ(g.k_wmc, 0.5);
  EXPECT_NEAR(g.k_nst, 0.6, 1e-12);
  EXPECT_NEAR(g.k_gain, (3.0 + 0.5) * 0.6, 1e-12);
}

TEST(AacParamsCheck, DefaultsAreValidAndViolationsNamed) {
  EXPECT_FALSE(check(AacParams{}).has_value());
  AacParams p;
  p.g0 = 0.6;
  ASSERT_TRUE(check(p).has_value());
  EXPECT_EQ(check(p)->message, "controller.aac.g0 = 0.6: must be < controller.aac.g1 = 0.5");
  p = AacParams{};
  p.gs = 1.0;
  EXPECT_EQ(check(p)->message, "controller.aac.gs = 1: must be in (0, 1)");
  p = AacParams{};
  p.gh = 0.9;
  EXPECT_EQ(check(p)->message, "controller.aac.gh = 0.9: must be > 1");
  p = AacParams{};
  p.lambda = 0.0;
  EXPECT_EQ(check(p)->key, "controller.aac.lambda");
  p = AacParams{};
  p.c0 = -1.0;
  EXPECT_EQ(check(p, "aac")->message, "aac.c0 = -1: must be > 0");
}

}  // namespace
}  // namespace terraforce::control
