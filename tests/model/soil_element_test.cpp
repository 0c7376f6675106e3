#include "terraforce/model/soil_element.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "terraforce/model/wheel_soil.hpp"

namespace terraforce::model {
namespace {

SoilParams params() {
  SoilParams p;
  p.c1 = 1.0e8;
  p.c20 = 2.0e6;
  p.c2p = 8.0e7;
  p.d = 4.0e6;
  p.sigma_damp = 0.0;
  return p;
}

TEST(SoilElement, VirginLoadingFollowsYieldStressOfDepth) {
  SoilParams p = params();
  p.d = 1e30;  // no creep: pure elasto-plastic
  const SoilElement soil(p);
  SoilState s;
  for (int i = 1; i <= 400; ++i) {
    const double depth = 1e-4 * i;
    const double sigma = soil.step(s, depth, 1e-3);
    // on the virgin curve: c1 (D - d) = sigma_y(d) with d = d_tot
    EXPECT_NEAR(sigma, soil.yield_stress(s.permanent()), 1e-9 * sigma);
    EXPECT_NEAR(sigma, p.c1 * (depth - s.permanent()), 1e-9 * sigma);
    // and d solves c2p d^2 + (c20 + c1) d - c1 D = 0
    const double d = s.permanent();
    EXPECT_NEAR(p.c2p * d * d + (p.c20 + p.c1) * d - p.c1 * depth, 0.0, 1e-9 * p.c1 * depth);
  }
}

TEST(SoilElement, LinearCaseWithoutDepthHardening) {
  SoilParams p = params();
  p.c2p = 0.0;
  p.d = 1e30;
  const SoilElement soil(p);
  SoilState s;
  const double depth = 0.02;
  const double sigma = soil.step(s, depth, 1e-3);
  EXPECT_DOUBLE_EQ(s.p, p.c1 * depth / (p.c1 + p.c20));
  // series connection of c1 and c20
  EXPECT_NEAR(sigma, p.c1 * p.c20 / (p.c1 + p.c20) * depth, 1e-9 * sigma);
}

TEST(SoilElement, ClosedFormRootHasNoCancellation) {
  // Tiny depth, huge hardening: the textbook (-b + sqrt(b^2 + 4ac)) / 2a form cancels.
  SoilParams p = params();
  p.c2p = 1e12;
  const SoilElement soil(p);
  const double depth = 1e-9;
  const double d = soil.virgin_permanent(depth);
  const double residual = p.c2p * d * d + (p.c20 + p.c1) * d - p.c1 * depth;
  EXPECT_LE(std::abs(residual), 1e-14 * p.c1 * depth);
  EXPECT_GT(d, 0.0);
  EXPECT_LT(d, depth);
}

TEST(SoilElement, UnloadingIsElasticAndReloadingRemembersTheYieldPoint) {
  SoilParams p = params();
  p.d = 1e30;
  const SoilElement soil(p);
  SoilState s;
  double depth = 0.0;
  for (; depth < 0.03; depth += 1e-4) (void)soil.step(s, depth, 1e-3);
  const double sigma_peak = soil.step(s, depth, 1e-3);
  const double d_peak = s.permanent();
  // Unload: slope c1, permanent deformation unchanged.
  const double sigma_un = soil.step(s, depth - 1e-4, 1e-3);
  EXPECT_NEAR((sigma_peak - sigma_un) / 1e-4, p.c1, 1e-6 * p.c1);
  EXPECT_DOUBLE_EQ(s.permanent(), d_peak);
  // Force is zero once w <= 0 (the "offset" of Fig. 2 is d_tot).
  EXPECT_EQ(soil.step(s, d_peak, 1e-3), 0.0);
  EXPECT_EQ(soil.step(s, d_peak - 0.01, 1e-3), 0.0);
  EXPECT_DOUBLE_EQ(s.permanent(), d_peak);
  // Reload: retraces the elastic line up to the previous yield point...
  const double sigma_re = soil.step(s, depth - 2e-4, 1e-3);
  EXPECT_NEAR(sigma_re, p.c1 * (depth - 2e-4 - d_peak), 1e-9 * sigma_re);
  EXPECT_DOUBLE_EQ(s.permanent(), d_peak);
  // ...then rejoins the virgin curve.
  const double sigma_more = soil.step(s, depth + 1e-3, 1e-3);
  EXPECT_GT(s.permanent(), d_peak);
  EXPECT_NEAR(sigma_more, soil.yield_stress(s.permanent()), 1e-9 * sigma_more);
  EXPECT_NEAR(s.permanent(), soil.virgin_permanent(depth + 1e-3), 1e-15);
}

TEST(SoilElement, CreepAtHeldDepthRelaxesWithTimeConstantDOverC1) {
  SoilParams p = params();
  p.sigma_damp = 1.0e4;
  const SoilElement soil(p);
  SoilState s;
  const double depth = 0.02;
  soil.project(s, depth);
  const double sigma0 = soil.stress(s, depth);
  const double tau = p.d / p.c1;  // 40 ms
  const double dt = tau / 50.0;
  double t = 0.0;
  for (int i = 0; i < 500; ++i) {
    t += dt;
    const double sigma = soil.step(s, depth, dt);
    const double analytic = p.sigma_damp + (sigma0 - p.sigma_damp) * std::exp(-t / tau);
    EXPECT_NEAR(sigma, analytic, 1e-9 * sigma0) << "t = " << t;
  }
}

TEST(SoilElement, CreepRateAtHeldStress) {
  SoilParams p = params();
  p.sigma_damp = 5.0e3;
  const SoilElement soil(p);
  SoilState s;
  s.p = 0.05;  // pre-compacted: yield stress far above the held stress
  const double sigma_held = 3.0e4;
  const double dt = 1e-6;  // << d/c1
  for (int i = 0; i < 100; ++i) {
    const double q0 = s.q;
    const double depth = s.permanent() + sigma_held / p.c1;  // keep w, i.e. sigma, constant
    const double sigma = soil.step(s, depth, dt);
    // within one step creep lowers sigma by c1 dq = c1 (sigma - sigma_damp) dt / d (~2e-5)
    EXPECT_NEAR(sigma, sigma_held, 1e-4 * sigma_held);
    const double rate = (s.q - q0) / dt;  // sinkage rate at held stress
    EXPECT_NEAR(rate, (sigma_held - p.sigma_damp) / p.d, 1e-4 * rate);
  }
}

TEST(SoilElement, CreepIsStableWithStepsFarLongerThanTheTimeConstant) {
  SoilParams p = params();
  p.sigma_damp = 2.0e4;
  const SoilElement soil(p);
  SoilState s;
  const double dt = 100.0 * p.d / p.c1;
  double depth = 0.0;
  for (int i = 0; i < 200; ++i) {
    depth += 1e-4;
    const double sigma = soil.step(s, depth, dt);
    ASSERT_TRUE(std::isfinite(sigma));
    // Never relaxes past the threshold and never oscillates: sigma in [0, sigma_y(d)].
    EXPECT_GE(sigma, std::min(p.sigma_damp, soil.yield_stress(s.permanent())) - 1e-6);
    EXPECT_LE(sigma, soil.yield_stress(s.permanent()) * (1 + 1e-9) + 1e-9);
  }
  // Held: exactly at sigma_damp after one long step.
  EXPECT_NEAR(soil.step(s, depth, dt), p.sigma_damp, 1e-6 * p.sigma_damp);
  EXPECT_NEAR(soil.step(s, depth, dt), p.sigma_damp, 1e-6 * p.sigma_damp);
}

TEST(SoilElement, NoCreepBelowThreshold) {
  SoilParams p = params();
  p.sigma_damp = 1e9;
  const SoilElement soil(p);
  SoilState s;
  (void)soil.step(s, 0.01, 1.0);
  EXPECT_EQ(s.q, 0.0);
}

TEST(SoilParamsCheck, RejectsEachInvalidParameterByName) {
  struct Case {
    void (*mutate)(SoilParams&);
    const char* message;
  };
  const Case cases[] = {
      {[](SoilParams& p) { p.c1 = -5; }, "soil.c1 = -5: must be > 0"},
      {[](SoilParams& p) { p.c1 = 0; }, "soil.c1 = 0: must be > 0"},
      {[](SoilParams& p) { p.c20 = -1; }, "soil.c20 = -1: must be >= 0"},
      {[](SoilParams& p) { p.c2p = -2; }, "soil.c2p = -2: must be >= 0"},
      {[](SoilParams& p) { p.d = 0; }, "soil.d = 0: must be > 0"},
      {[](SoilParams& p) { p.sigma_damp = -3; }, "soil.sigma_damp = -3: must be >= 0"},
      {[](SoilParams& p) { p.c1 = std::nan(""); }, "soil.c1 = nan: must be > 0"},
  };
  for (const Case& c : cases) {
    SoilParams p;
    c.mutate(p);
    const auto v = check(p);
    ASSERT_TRUE(v.has_value()) << c.message;
    EXPECT_EQ(v->message, c.message);
  }
  EXPECT_FALSE(check(SoilParams{}).has_value());
}

}  // namespace
}  // namespace terraforce::model
