#include "terraforce/sim/robot.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "terraforce/core/error.hpp"

namespace terraforce::sim {
namespace {

TEST(Robot, CommandTakesEffectExactlyDelayCyclesLater) {
  for (int n : {0, 1, 3, 7}) {
    RobotParams p;
    p.delay_cycles = n;
    Robot robot(p, 0.0);
    robot.command(0.01);  // cycle 0
    for (int k = 1; k <= n + 1; ++k) {
      EXPECT_EQ(robot.active_command(), k - 1 == n ? 0.01 : 0.0) << "n " << n << " k " << k;
      robot.command(0.01);
    }
  }
}

TEST(Robot, SecondOrderStepResponse) {
  RobotParams p;
  p.delay_cycles = 0;
  p.v_max = 10.0;  // no saturation
  Robot robot(p, 0.0);
  robot.command(0.001);
  const double dt = 1e-4;
  double peak = 0.0;
  for (int i = 0; i < 20000; ++i) {
    robot.step(dt);
    peak = std::max(peak, robot.state().z);
  }
  EXPECT_NEAR(robot.state().z, 0.001, 1e-9);  // no steady-state error
  // overshoot of a second-order lag: exp(-pi zeta / sqrt(1 - zeta^2)) = 1.52 % at zeta = 0.8
  const double overshoot = std::exp(-M_PI * 0.8 / std::sqrt(1 - 0.64));
  EXPECT_NEAR(peak / 0.001 - 1.0, overshoot, 0.002);
}

TEST(Robot, VelocityLimitHolds) {
  RobotParams p;
  p.v_max = 0.05;
  Robot robot(p, 0.0);
  for (int k = 0; k < 5; ++k) robot.command(1.0);
  double vmax = 0.0;
  for (int i = 0; i < 4000; ++i) {
    robot.step(1e-3);
    vmax = std::max(vmax, std::abs(robot.state().v));
  }
  EXPECT_LE(vmax, 0.05 + 1e-15);
  EXPECT_NEAR(vmax, 0.05, 1e-12);
}

TEST(Robot, InvalidParametersAreNamed) {
  RobotParams p;
  p.delay_cycles = -1;
  EXPECT_EQ(check(p)->message, "robot.delay_cycles = -1: must be an integer in [0, 64]");
  p = RobotParams{};
  p.zeta = 0;
  EXPECT_THROW(Robot(p, 0.0), ConfigError);
}

}  // namespace
}  // namespace terraforce::sim
