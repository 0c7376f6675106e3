#include "terraforce/fit/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "terraforce/core/error.hpp"

namespace terraforce::fit {
namespace {

model::WheelSoilParams soil() {
  model::WheelSoilParams p;
  p.soil.d = 5.0e7;
  p.soil.sigma_damp = 1.0e4;
  return p;
}

TEST(LoadingTrajectory, GrowsPenetrationUnloadsAndNeverLosesContact) {
  LoadingTrajectoryOptions o;
  o.cycles = 3;
  o.rate = 200.0;
  const model::PrescribedMotion m = make_loading_trajectory(o, soil());
  ASSERT_GT(m.t.size(), 10u);
  for (std::size_t i = 1; i < m.t.size(); ++i) ASSERT_GT(m.t[i], m.t[i - 1]);
  EXPECT_DOUBLE_EQ(m.z.front(), -o.start_height);
  EXPECT_NEAR(*std::max_element(m.z.begin(), m.z.end()), o.max_depth, 1e-12);
  // The model stays in contact after first touching: force > 0 throughout the unloadings.
  const model::WheelSoil plant(soil());
  int unloadings = 0;
  bool touched = false;
  double previous = 0.0;
  const auto status = model::run_prescribed(
      plant, m, 1e-3, [&](std::size_t i, const model::WheelSoilOutput& out, const auto&) {
        if (out.force > 0.0) touched = true;
        if (touched) {
          EXPECT_GT(out.force, 0.0) << "contact lost at " << m.t[i];
        }
        if (i > 0 && m.z[i] < m.z[i - 1] && m.z[i - 1] >= previous) ++unloadings;
        if (i > 0) previous = m.z[i - 1];
      });
  EXPECT_EQ(status, model::PlantStatus::kOk);
  EXPECT_EQ(unloadings, o.cycles);
}

TEST(LoadingTrajectory, FixedUnloadDepthIsUsed) {
  LoadingTrajectoryOptions o;
  o.cycles = 1;
  o.rate = 100.0;
  o.unload_depth = 1.0e-4;
  const model::PrescribedMotion m = make_loading_trajectory(o, soil());
  EXPECT_NEAR(m.z.back(), o.max_depth - 1.0e-4, 1e-12);
}

TEST(LoadingTrajectory, RejectsInvalidOptions) {
  LoadingTrajectoryOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.unload_fraction = 1.5;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("trajectory.unload_fraction"), std::string::npos) << why;
  EXPECT_THROW((void)make_loading_trajectory(o, soil()), ConfigError);
}

}  // namespace
}  // namespace terraforce::fit
