#include "terraforce/io/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "terraforce/core/error.hpp"

namespace terraforce::io {
namespace {

namespace fs = std::filesystem;

class ScenarioFile : public ::testing::Test {
 protected:
  fs::path write(const std::string& text) {
    const fs::path p =
        fs::path(::testing::TempDir()) /
        (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml");
    std::ofstream(p) << text;
    return p;
  }
  // The message of the ConfigError that loading throws.
  std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
    const fs::path p = write(text);
    try {
      (void)load_scenario(p, sets);
    } catch (const ConfigError& e) {
      std::string msg = e.what();
      for (auto pos = msg.find(p.string()); pos != std::string::npos; pos = msg.find(p.string()))
        msg.replace(pos, p.string().size(), "FILE");
      return msg;
    }
    return "no error";
  }
};

TEST_F(ScenarioFile, EmptyFileGivesAllDefaults) {
  const Scenario s = load_scenario(write(""));
  const Scenario d;
  EXPECT_EQ(s.plant.soil.c1, d.plant.soil.c1);
  EXPECT_EQ(s.robot.delay_cycles, 3);
  EXPECT_EQ(s.robot.cycle, 0.004);
  EXPECT_EQ(s.controller.cycle, s.robot.cycle);
  EXPECT_EQ(s.name, "EmptyFileGivesAllDefaults");
}

TEST_F(ScenarioFile, EveryKeyOfTheInterfaceIsAccepted) {
  const Scenario s = load_scenario(write(R"(
name: all
soil: {c1: 3e7, c20: 1e5, c2p: 2e6, d: 1e8, sigma_damp: 100, z_g0: 0.01}
motion: {travel_refresh: true, l_min: 0.002, slip_sinkage_k: 0.1}
wheel:
  radius: 0.15
  width: 0.12
  grousers: {count: 12, height: 0.01}
robot: {cycle: 0.012, delay_cycles: 2, f_n: 6, zeta: 0.7, v_max: 0.1}
sensor: {noise_std: 2, bias: 1, seed: 42, lowpass_hz: 20}
controller:
  type: ac
  order: 1
  A0: 1e-5
  A1: 1e-7
  A2: 0
  max_step: 1e-4
  max_correction: 0.2
  f_abort: 500
  aac: {g0: 0.02, g1: 0.4, v0: 0.4, v1: 2, vm: 1.5, gs: 0.2, vs: 4, gh: 4, vh: 0.3, c0: 5e4, lambda: 0.98}
experiment: {f_des: 100, h0: 0.01, t_set: 5, t_ramp: 1, t_drive: 10, t_hold: 2, omega_set: 0.5, slip: 0.3, dt: 0.002}
)"));
  EXPECT_EQ(s.name, "all");
  EXPECT_EQ(s.plant.soil.c1, 3e7);
  EXPECT_EQ(s.plant.soil.z_g0, 0.01);
  EXPECT_TRUE(s.plant.motion.travel_refresh);
  EXPECT_EQ(s.plant.wheel.grouser_count, 12);
  EXPECT_EQ(s.plant.wheel.grouser_height, 0.01);
  EXPECT_EQ(s.robot.cycle, 0.012);
  EXPECT_EQ(s.controller.cycle, 0.012);
  EXPECT_EQ(s.sensor.seed, 42u);
  EXPECT_EQ(s.controller.lowpass_hz, 20.0);
  EXPECT_EQ(s.controller.type, control::ControllerType::kAc);
  EXPECT_EQ(s.controller.order, 1);
  EXPECT_EQ(s.controller.aac.lambda, 0.98);
  EXPECT_EQ(s.experiment.dt, 0.002);
  EXPECT_EQ(s.experiment.slip, 0.3);
}

TEST_F(ScenarioFile, OverridesApplyByDottedPathAfterTheFile) {
  const Scenario s =
      load_scenario(write("soil:\n  c1: 1e7\n"),
                    {"soil.c1=3e7", "wheel.grousers.count=8", "controller.type=aac"});
  EXPECT_EQ(s.plant.soil.c1, 3e7);
  EXPECT_EQ(s.plant.wheel.grouser_count, 8);
  EXPECT_EQ(s.controller.type, control::ControllerType::kAac);
}

TEST_F(ScenarioFile, InvalidValueNamesFileLineAndKey) {
  EXPECT_EQ(error_of("wheel:\n  radius: 0.1\nsoil:\n  c1: -5\n"),
            "FILE:4: soil.c1 = -5: must be > 0");
  EXPECT_EQ(error_of("soil:\n  d: 0\n"), "FILE:2: soil.d = 0: must be > 0");
  EXPECT_EQ(error_of("robot:\n  delay_cycles: 100\n"),
            "FILE:2: robot.delay_cycles = 100: must be an integer in [0, 64]");
}

TEST_F(ScenarioFile, UnknownKeysAreErrors) {
  EXPECT_EQ(error_of("soil:\n  c1: 1e7\n  c9: 3\n"),
            "FILE:3: unknown key 'soil.c9' (known here: c1, c20, c2p, d, sigma_damp, z_g0)");
  EXPECT_NE(error_of("soill:\n  c1: 1\n").find("FILE:1: unknown key 'soill'"), std::string::npos);
}

TEST_F(ScenarioFile, WrongTypesAreErrors) {
  EXPECT_EQ(error_of("soil:\n  c1: soft\n"), "FILE:2: soil.c1 must be a number");
  EXPECT_EQ(error_of("motion:\n  travel_refresh: 3\n"),
            "FILE:2: motion.travel_refresh must be true or false");
  EXPECT_EQ(error_of("wheel:\n  grousers:\n    count: 2.5\n"),
            "FILE:3: wheel.grousers.count must be an integer");
  EXPECT_EQ(error_of("controller:\n  type: pid\n"),
            "FILE:2: controller.type must be one of ac aac");
  EXPECT_EQ(error_of("soil: 5\n"),
            "FILE:1: soil is a section (keys: c1, c20, c2p, d, sigma_damp, z_g0)");
  EXPECT_EQ(error_of("soil:\n  c1: [1, 2]\n"), "FILE:2: soil.c1 must be a number");
  EXPECT_EQ(error_of("sensor:\n  seed: -1\n"),
            "FILE:2: sensor.seed must be a non-negative integer");
  EXPECT_NE(error_of("soil: {c1: 1\n").find("YAML syntax error"), std::string::npos);
}

TEST_F(ScenarioFile, DuplicateQuotedAndNonScalarKeysAreErrors) {
  EXPECT_EQ(error_of("soil:\n  c1: 1e7\n  c1: 2e7\n"), "FILE:3: soil.c1 given twice (first at FILE:2)");
  EXPECT_NE(error_of("wheel:\n  grousers.count: 3\n  grousers:\n    count: 4\n")
                .find("FILE:4: wheel.grousers.count given twice"),
            std::string::npos);
  EXPECT_EQ(error_of("soil:\n  c1: \"1e7\"\n"), "FILE:2: soil.c1 must be a number");
  EXPECT_EQ(error_of("soil:\n  c1: !!str 1e7\n"), "FILE:2: soil.c1 must be a number");
  EXPECT_EQ(error_of("? [a]\n: 1\n"), "FILE:1: keys must be names");
}

TEST_F(ScenarioFile, ConstraintsBetweenKeysPointAtTheKeyTheUserSet) {
  EXPECT_EQ(error_of("controller:\n  aac:\n    g1: 0.01\n"),
            "FILE:3: controller.aac.g0 = 0.05: must be < controller.aac.g1 = 0.01");
  EXPECT_EQ(error_of("robot:\n  cycle: 0.0045\n"),
            "FILE:2: experiment.dt = 0.001: robot.cycle = 0.0045 must be a whole multiple of it");
}

TEST_F(ScenarioFile, NamesMustBeSafeDirectoryNames) {
  EXPECT_NE(error_of("name: ../escaped\n").find("FILE:1: name = '../escaped': must be"),
            std::string::npos);
  EXPECT_NE(error_of("name: a/b\n").find("must be letters"), std::string::npos);
  EXPECT_EQ(load_scenario(write("name: ok-name_1.2\n")).name, "ok-name_1.2");
}

TEST_F(ScenarioFile, OverrideErrorsNameTheOverride) {
  EXPECT_EQ(error_of("", {"soil.c1=-5"}), "--set soil.c1=-5: soil.c1 = -5: must be > 0");
  EXPECT_EQ(error_of("", {"soil.c7=1"}), "--set soil.c7=1: unknown key 'soil.c7'");
  EXPECT_EQ(error_of("", {"soil.c1"}), "--set soil.c1: expected KEY=VALUE");
  EXPECT_EQ(error_of("", {"soil.c1=abc"}), "--set soil.c1=abc: soil.c1 must be a number");
}

TEST_F(ScenarioFile, CrossConstraintsAreChecked) {
  EXPECT_EQ(error_of("robot:\n  cycle: 0.004\nexperiment:\n  dt: 0.003\n"),
            "FILE:4: experiment.dt = 0.003: robot.cycle = 0.004 must be a whole multiple of it");
  EXPECT_EQ(error_of("wheel:\n  radius: 0.1\n  grousers:\n    height: 0.2\n"),
            "FILE:4: wheel.grousers.height = 0.2: must be <= wheel.radius");
}

TEST_F(ScenarioFile, MissingFileIsAnError) {
  EXPECT_THROW((void)load_scenario("/nonexistent/x.yaml"), ConfigError);
}

TEST(ScenarioYaml, RoundTripsThroughToYaml) {
  Scenario s = default_scenario(
      {"soil.c1=3.5e7", "controller.type=aac", "wheel.grousers.count=10", "sensor.seed=7"});
  const fs::path p = fs::path(::testing::TempDir()) / "roundtrip.yaml";
  std::ofstream(p) << to_yaml(s);
  const Scenario r = load_scenario(p);
  EXPECT_EQ(to_yaml(r), to_yaml(s));
  EXPECT_EQ(r.plant.soil.c1, 3.5e7);
  EXPECT_EQ(r.sensor.seed, 7u);
  EXPECT_EQ(r.description, s.description);
  EXPECT_EQ(scenario_keys().size(), 55u);
}

TEST(ShippedScenarios, AllLoad) {
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(TERRAFORCE_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW((void)load_scenario(entry.path())) << entry.path();
  }
}

}  // namespace
}  // namespace terraforce::io
