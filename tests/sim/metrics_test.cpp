#include "terraforce/sim/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace terraforce::sim {
namespace {

TimeseriesRow row(double t, Phase phase, double force, double z_w = 0.01, double v_tcp = 0.0) {
  TimeseriesRow r{};
  r.t = t;
  r.phase = phase;
  r.F = force;
  r.f_des = 100.0;
  r.error = 100.0 - force;
  r.z_w = z_w;
  r.v_tcp = v_tcp;
  return r;
}

TEST(Metrics, KnownSeries) {
  std::vector<TimeseriesRow> rows;
  // setting: 0 N (no contact) at t=0,1; contact at t=2 moving at 0.02 m/s; 120 N overshoot at
  // t=3; then within the band from t=4 on.
  rows.push_back(row(0, Phase::kSetting, 0.0, -0.005, 0.03));
  rows.push_back(row(1, Phase::kSetting, 0.0, -0.001, 0.03));
  rows.push_back(row(2, Phase::kSetting, 50.0, 0.002, 0.02));
  rows.push_back(row(3, Phase::kSetting, 120.0, 0.004));
  rows.push_back(row(4, Phase::kSetting, 103.0, 0.005));
  rows.push_back(row(5, Phase::kSetting, 98.0, 0.005));
  // drive: errors +4, -4, +10 (ends outside: no settling time)
  rows.push_back(row(6, Phase::kDrive, 96.0, 0.006));
  rows.push_back(row(7, Phase::kDrive, 104.0, 0.007));
  rows.push_back(row(8, Phase::kDrive, 90.0, 0.008));
  // stop: all within
  rows.push_back(row(9, Phase::kStop, 101.0, 0.009));
  rows.push_back(row(10, Phase::kStop, 100.0, 0.011));
  const ExperimentMetrics m = compute_metrics(rows, 0.001, false);

  EXPECT_DOUBLE_EQ(m.setting.max_abs_error_N, 100.0);
  EXPECT_DOUBLE_EQ(m.setting.mean_error_N, (100 + 100 + 50 - 20 - 3 + 2) / 6.0);
  EXPECT_DOUBLE_EQ(m.setting.within_5pct_fraction, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(*m.setting.settling_time_s, 4.0);
  EXPECT_DOUBLE_EQ(*m.setting.overshoot_N, 20.0);
  EXPECT_DOUBLE_EQ(*m.setting.impact_speed_mps, 0.02);
  EXPECT_DOUBLE_EQ(*m.setting.final_sinkage_m, 0.004);

  EXPECT_DOUBLE_EQ(m.drive.rms_error_N, std::sqrt((16 + 16 + 100) / 3.0));
  EXPECT_FALSE(m.drive.settling_time_s.has_value());
  EXPECT_FALSE(m.drive.overshoot_N.has_value());
  EXPECT_FALSE(m.drive.impact_speed_mps.has_value());
  EXPECT_DOUBLE_EQ(m.stop.within_5pct_fraction, 1.0);
  EXPECT_DOUBLE_EQ(*m.stop.settling_time_s, 0.0);
  EXPECT_DOUBLE_EQ(*m.stop.final_sinkage_m, 0.010);
  EXPECT_DOUBLE_EQ(m.overall.max_force_N, 120.0);
}

}  // namespace
}  // namespace terraforce::sim
