#include "terraforce/model/prescribed_motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace terraforce::model {
namespace {

// Loading/unloading cycles with growing depth (2 mm/s down, 5 mm/s up, holds), 20 s.
PrescribedMotion cycles() {
  PrescribedMotion m;
  const double dt = 0.01;
  double z = -0.002;
  auto push = [&](double z_to, double speed) {
    const int n = std::max(1, static_cast<int>(std::abs(z_to - z) / speed / dt));
    const double z0 = z;
    for (int k = 1; k <= n; ++k) {
      z = z0 + (z_to - z0) * k / n;
      m.t.push_back(dt * static_cast<double>(m.t.size()));
      m.z.push_back(z);
    }
  };
  auto hold = [&](double seconds) {
    for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
      m.t.push_back(dt * static_cast<double>(m.t.size()));
      m.z.push_back(z);
    }
  };
  for (double peak : {0.006, 0.010, 0.014, 0.018}) {
    push(peak, 0.002);
    hold(1.0);
    push(peak - 0.0015, 0.005);
    hold(1.0);
  }
  return m;
}

WheelSoilParams soil_with_fast_creep() {
  WheelSoilParams p;
  p.soil.c1 = 1e8;
  p.soil.c20 = 2e6;
  p.soil.c2p = 1.5e7;
  p.soil.d = 2e8;  // d/c1 = 2 s: creep matters within each hold
  p.soil.sigma_damp = 5e3;
  return p;
}

std::vector<double> forces(const WheelSoil& plant, const PrescribedMotion& m, double dt) {
  std::vector<double> f;
  const auto status = run_prescribed(
      plant, m, dt,
      [&](std::size_t, const WheelSoilOutput& out, const SoilState&) { f.push_back(out.force); });
  EXPECT_EQ(status, PlantStatus::kOk);
  return f;
}

TEST(PrescribedMotion, OneResultPerSampleAndZeroBeforeContact) {
  const WheelSoil plant(soil_with_fast_creep());
  const PrescribedMotion m = cycles();
  const auto f = forces(plant, m, 1e-3);
  ASSERT_EQ(f.size(), m.t.size());
  EXPECT_EQ(f.front(), 0.0);
  EXPECT_GT(*std::max_element(f.begin(), f.end()), 100.0);
}

TEST(PrescribedMotion, HalvingThePlantStepChangesResultsBelowTolerance) {
  // Plasticity is rate independent and solved exactly at every sub-step, and the depth is
  // linear within a sample interval; only creep under a moving depth has a discretisation
  // error, first order in dt: per step the exponential creep update lags the moving depth by
  // about dt/2, so |dF| ~ (A/2) c1 (dz/dt) (dt/2) (1 - exp(-t c1/d)) <= (A/2) c1 v dt / 2,
  // about 0.2 N for A/2 = 4e-3 m^2, c1 = 1e8 Pa/m, v = 5 mm/s, dt = 0.5 ms: 0.1 % of the
  // ~200 N peak. The test requires the dt -> dt/2 change below that, and first-order
  // convergence (the change halves with dt).
  const WheelSoil plant(soil_with_fast_creep());
  const PrescribedMotion m = cycles();
  const auto f1 = forces(plant, m, 2e-3);
  const auto f2 = forces(plant, m, 1e-3);
  const auto f4 = forces(plant, m, 5e-4);
  double peak = 0, d12 = 0, d24 = 0;
  for (std::size_t i = 0; i < f1.size(); ++i) {
    peak = std::max(peak, f4[i]);
    d12 = std::max(d12, std::abs(f1[i] - f2[i]));
    d24 = std::max(d24, std::abs(f2[i] - f4[i]));
  }
  std::printf("peak %.3f N, max |F(2ms)-F(1ms)| = %.3g N, max |F(1ms)-F(0.5ms)| = %.3g N\n", peak,
              d12, d24);
  EXPECT_LT(d24, 1e-3 * peak) << "peak " << peak;
  EXPECT_GT(d12 / d24, 1.6);  // first-order convergence
  EXPECT_LT(d12 / d24, 2.5);
}

TEST(PrescribedMotion, SampleTimesNeedNotBeMultiplesOfDt) {
  const WheelSoil plant(soil_with_fast_creep());
  PrescribedMotion m;
  m.t = {0.0, 0.37, 1.01, 1.5};
  m.z = {0.0, 0.005, 0.01, 0.01};
  PrescribedMotion fine = m;
  const auto coarse_f = forces(plant, m, 1e-3);
  const auto fine_f = forces(plant, fine, 1e-5);
  for (std::size_t i = 0; i < m.t.size(); ++i)
    EXPECT_NEAR(coarse_f[i], fine_f[i], 1e-3 * std::max(1.0, fine_f[i]));
}

}  // namespace
}  // namespace terraforce::model
