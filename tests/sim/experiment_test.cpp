#include "terraforce/sim/experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/alloc_counter.hpp"
#include "terraforce/core/error.hpp"
#include "terraforce/sim/metrics.hpp"

namespace terraforce::sim {
namespace {

ExperimentConfig config() {
  ExperimentConfig c;
  c.plant.motion.travel_refresh = true;
  c.plant.motion.slip_sinkage_k = 0.05;
  c.plant.wheel.grouser_count = 20;
  c.plant.wheel.grouser_height = 0.005;
  c.experiment.t_set = 4;
  c.experiment.t_drive = 4;
  c.experiment.t_ramp = 1;
  c.experiment.t_hold = 1;
  return c;
}

TEST(Experiment, PhasesSpeedProfileAndFixedSlip) {
  const ExperimentConfig c = config();
  const auto rows = run_experiment(c);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(std::lround(11.0 / 0.004)) + 1);
  const double r = c.plant.wheel.radius;
  for (const auto& row : rows) {
    const double t = row.t;
    const Phase expected = t < 4 ? Phase::kSetting : (t < 9 ? Phase::kDrive : Phase::kStop);
    EXPECT_EQ(row.phase, expected) << t;
    double omega = 0.0;
    if (t >= 4 && t < 5) omega = 0.4 * (t - 4);
    if (t >= 5 && t < 9) omega = 0.4;
    if (t >= 9 && t < 10) omega = 0.4 * (10 - t);
    EXPECT_NEAR(row.omega, omega, 1e-12) << t;
    EXPECT_NEAR(row.v, (1 - 0.2) * r * row.omega, 1e-15) << t;
  }
  // Starts h0 above the surface, touches, and carries the load.
  EXPECT_NEAR(rows.front().z_w, -c.experiment.h0, 1e-15);
  EXPECT_EQ(rows.front().F, 0.0);
  const double f_late = rows[static_cast<std::size_t>(3.9 / 0.004)].F;
  EXPECT_GT(f_late, 0.2 * c.experiment.f_des);
  EXPECT_LT(f_late, 1.1 * c.experiment.f_des);
}

TEST(Experiment, SameSeedSameRunOtherSeedOtherNoise) {
  ExperimentConfig c = config();
  const auto a = run_experiment(c);
  const auto b = run_experiment(c);
  c.sensor.seed = 99;
  const auto d = run_experiment(c);
  ASSERT_EQ(a.size(), b.size());
  bool any_diff = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].F_mea, b[i].F_mea);
    EXPECT_EQ(a[i].z_tcp, b[i].z_tcp);
    any_diff |= a[i].F_mea != d[i].F_mea;
  }
  EXPECT_TRUE(any_diff);
}

TEST(Experiment, AbortStopsPushingAndRetracts) {
  ExperimentConfig c = config();
  c.controller.f_abort = 120.0;  // below the setpoint: contact will exceed it
  c.sensor.noise_std = 0.0;
  Experiment ex(c);
  std::vector<TimeseriesRow> rows(static_cast<std::size_t>(ex.cycles()));
  std::size_t k_abort = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(ex.step(rows[i]), ExperimentStatus::kOk);
    if (k_abort == 0 && ex.aborted()) k_abort = i;
  }
  ASSERT_GT(k_abort, 0u);
  EXPECT_GT(rows[k_abort].F_mea, 120.0);
  // From the abort on, the correction only decreases (retracting) until the force is low.
  for (std::size_t i = k_abort + 1; i < rows.size(); ++i)
    EXPECT_LE(rows[i].x_f, rows[i - 1].x_f + 1e-15);
  EXPECT_LT(rows.back().F, c.controller.surface_threshold);
  double f_max = 0;
  for (const auto& r : rows) f_max = std::max(f_max, r.F);
  EXPECT_LT(f_max, 200.0);  // it did not keep pushing to the setpoint's 150 N plus overshoot
}

TEST(Experiment, ConfigErrorsAreNamed) {
  ExperimentConfig c = config();
  c.controller.cycle = 0.012;
  try {
    Experiment ex(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "controller.cycle = 0.012: must equal robot.cycle = 0.004");
  }
  c = config();
  c.experiment.dt = 0.0015;
  EXPECT_THROW(Experiment{c}, ConfigError);
}

TEST(Experiment, NonFiniteStateIsReportedNotWritten) {
  ExperimentConfig c = config();
  c.sensor.bias = 1e300;  // measured force overflows the controller's input guard
  EXPECT_THROW(run_experiment(c), NumericalError);
}

TEST(Experiment, StepAllocatesNothing) {
  static_assert(noexcept(std::declval<Experiment&>().step(std::declval<TimeseriesRow&>())));
  ExperimentConfig c = config();
  c.controller.type = control::ControllerType::kAac;
  Experiment ex(c);
  std::vector<TimeseriesRow> rows(static_cast<std::size_t>(ex.cycles()));
  terraforce::testing::AllocationGuard guard;
  for (auto& r : rows) ASSERT_EQ(ex.step(r), ExperimentStatus::kOk);
  EXPECT_EQ(guard.count(), 0u);
  TimeseriesRow extra{};
  EXPECT_EQ(ex.step(extra), ExperimentStatus::kFinished);
}

}  // namespace
}  // namespace terraforce::sim
