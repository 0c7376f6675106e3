#include "terraforce/model/wheel_soil.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/alloc_counter.hpp"
#include "terraforce/core/error.hpp"

namespace terraforce::model {
namespace {

WheelSoilParams plant_params() {
  WheelSoilParams p;
  p.soil.c1 = 1.0e8;
  p.soil.c20 = 2.0e6;
  p.soil.c2p = 8.0e7;
  p.soil.d = 1e30;  // creep off unless a test turns it on
  return p;
}

TEST(WheelSoil, ForceIsTheContactForceOfTheSoilStress) {
  const WheelSoil plant(plant_params());
  WheelSoil::State s;
  WheelSoilOutput out;
  ASSERT_EQ(plant.step(s, {0.02, 0, 0}, 1e-3, out), PlantStatus::kOk);
  const double r = plant.params().wheel.radius, b = plant.params().wheel.width;
  EXPECT_NEAR(out.force, b * r * out.sigma * std::acos((r - 0.02) / r), 1e-9 * out.force);
  EXPECT_GT(out.force, 0.0);
  // Leaving the soil: zero force; regaining contact after the offset d_tot.
  ASSERT_EQ(plant.step(s, {-0.01, 0, 0}, 1e-3, out), PlantStatus::kOk);
  EXPECT_EQ(out.force, 0.0);
  ASSERT_EQ(plant.step(s, {s.permanent() + 1e-4, 0, 0}, 1e-3, out), PlantStatus::kOk);
  EXPECT_GT(out.force, 0.0);
}

TEST(WheelSoil, TravelRefreshConvergesToTheVirginCurve) {
  WheelSoilParams p = plant_params();
  p.motion.travel_refresh = true;
  const WheelSoil plant(p);
  WheelSoil::State s;
  WheelSoilOutput out;
  // Load deep, unload to a shallower depth, then drive there: the history is forgotten.
  for (double z = 0; z <= 0.04; z += 1e-4) (void)plant.step(s, {z, 0, 0}, 1e-3, out);
  const double depth = 0.02;
  (void)plant.step(s, {depth, 0, 0}, 1e-3, out);
  EXPECT_EQ(out.force, 0.0);  // deeper history: no contact at 2 cm while standing
  for (int i = 0; i < 20000; ++i) (void)plant.step(s, {depth, 0.5, 0.05}, 1e-3, out);
  const double d_virgin = plant.soil().virgin_permanent(depth);
  EXPECT_NEAR(s.permanent(), d_virgin, 1e-6 * d_virgin);
  EXPECT_NEAR(out.sigma, plant.soil().yield_stress(d_virgin), 1e-4 * out.sigma);
}

TEST(WheelSoil, SteadySlipSinkageIsKsLcSOverOneMinusS) {
  WheelSoilParams p = plant_params();
  p.motion.travel_refresh = true;
  p.motion.slip_sinkage_k = 0.05;
  const WheelSoil plant(p);
  const double r = p.wheel.radius;
  for (double slip : {0.1, 0.2, 0.5}) {
    WheelSoil::State s;
    WheelSoilOutput out;
    const double omega = 1.0;
    const double v = (1.0 - slip) * r * omega;
    const double depth = 0.03;
    const double dt = 1e-4;
    for (int i = 0; i < 100000; ++i) (void)plant.step(s, {depth, omega, v}, dt, out);
    const double expected = p.motion.slip_sinkage_k * out.geometry.length * slip / (1.0 - slip);
    // first order in dt: relative error ~ |v| dt / l_c ~ 1e-4
    EXPECT_NEAR(s.e, expected, 2e-3 * expected) << "slip " << slip;
  }
}

TEST(WheelSoil, FullSlipDigsInWithoutBound) {
  WheelSoilParams p = plant_params();
  p.motion.travel_refresh = true;
  p.motion.slip_sinkage_k = 0.05;
  const WheelSoil plant(p);
  WheelSoil::State s;
  WheelSoilOutput out;
  // The wheel follows the receding surface (as the force controller does): depth = d_tot + w.
  double e_prev = 0.0;
  for (int k = 0; k < 5; ++k) {
    for (int i = 0; i < 1000; ++i) (void)plant.step(s, {s.permanent() + 1e-4, 1.0, 0.0}, 1e-3, out);
    EXPECT_NEAR(s.e - e_prev, 0.05 * 0.125 * 1.0, 1e-12);  // k_s r omega per second, no bound
    e_prev = s.e;
  }
  EXPECT_GT(out.force, 0.0);
}

TEST(WheelSoil, AWheelOutOfContactDoesNotDig) {
  WheelSoilParams p = plant_params();
  p.motion.slip_sinkage_k = 0.05;
  const WheelSoil plant(p);
  WheelSoil::State s;
  WheelSoilOutput out;
  for (double z = 0; z <= 0.01; z += 1e-4) (void)plant.step(s, {z, 0, 0}, 1e-3, out);
  const double e0 = s.e;
  // Lifted above the current surface (but still below z_g0) and spinning: no contact, no digging.
  for (int i = 0; i < 5000; ++i) (void)plant.step(s, {0.002, 1.0, 0.0}, 1e-3, out);
  EXPECT_EQ(out.force, 0.0);
  EXPECT_EQ(s.e, e0);
}

TEST(WheelSoil, ExtensionsOffGiveThePaperModel) {
  const WheelSoil plant(plant_params());  // travel_refresh off, k_s = 0
  WheelSoil::State a, b;
  WheelSoilOutput oa, ob;
  for (int i = 0; i < 1000; ++i) {
    const double z = 0.03 * std::sin(1e-3 * i);
    (void)plant.step(a, {z, 2.0, 0.1}, 1e-3, oa);
    (void)plant.step(b, {z, 0.0, 0.0}, 1e-3, ob);
    EXPECT_EQ(oa.force, ob.force);
  }
  EXPECT_EQ(a.e, 0.0);
}

TEST(WheelSoil, NonFiniteInputIsReported) {
  const WheelSoil plant(plant_params());
  WheelSoil::State s;
  WheelSoilOutput out;
  EXPECT_EQ(plant.step(s, {std::nan(""), 0, 0}, 1e-3, out), PlantStatus::kNonFinite);
}

TEST(WheelSoil, InvalidParametersThrowNamedError) {
  WheelSoilParams p = plant_params();
  p.motion.l_min = 0;
  try {
    WheelSoil plant(p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "motion.l_min");
    EXPECT_STREQ(e.what(), "motion.l_min = 0: must be > 0");
  }
}

TEST(WheelSoil, StepAllocatesNothing) {
  static_assert(noexcept(std::declval<const WheelSoil&>().step(std::declval<WheelSoil::State&>(),
                                                               WheelSoilInput{}, 1e-3,
                                                               std::declval<WheelSoilOutput&>())));
  WheelSoilParams p = plant_params();
  p.motion.travel_refresh = true;
  p.motion.slip_sinkage_k = 0.05;
  p.soil.d = 1e6;
  const WheelSoil plant(p);
  WheelSoil::State s;
  WheelSoilOutput out;
  double sum = 0.0;
  terraforce::testing::AllocationGuard guard;
  for (int i = 0; i < 10000; ++i) {
    (void)plant.step(s, {0.02 + 0.01 * std::sin(1e-3 * i), 1.0, 0.1}, 1e-3, out);
    sum += out.force;
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace terraforce::model
