// terraforce indent, end to end through the built CLI.
#include <gtest/gtest.h>

#include "cli_test_util.hpp"
#include "terraforce/io/files.hpp"

namespace terraforce::testing {
namespace {

namespace fs = std::filesystem;

const std::string kTraj = "t,z\n0,-0.002\n1,0.004\n2,0.008\n3,0.006\n4,0.01\n";

TEST(CliIndent, WritesOneRowPerInputRowWithTheInterfaceHeader) {
  const fs::path dir = temp_dir("indent_ok");
  write_text(dir / "s.yaml", "soil:\n  c1: 1e8\n");
  write_text(dir / "traj.csv", kTraj);
  const auto r = run_cli("indent " + (dir / "s.yaml").string() + " --trajectory " +
                         (dir / "traj.csv").string() + " --out " + (dir / "out.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const io::CsvTable t = io::read_csv(dir / "out.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"t", "z", "F", "sigma", "p", "q", "e"}));
  ASSERT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.rows[0][2], 0.0);   // above the surface
  EXPECT_GT(t.rows[2][2], 10.0);  // loaded
  EXPECT_EQ(t.rows[3][2], 0.0);   // unloaded below the plastic offset
  EXPECT_GT(t.rows[4][2], t.rows[2][2]);
}

TEST(CliIndent, SameInputSameBytesAndNoiseIsSeeded) {
  const fs::path dir = temp_dir("indent_det");
  write_text(dir / "s.yaml", "sensor:\n  seed: 5\n");
  write_text(dir / "traj.csv", kTraj);
  const std::string base = "indent " + (dir / "s.yaml").string() + " --trajectory " +
                           (dir / "traj.csv").string() + " --noise --out ";
  ASSERT_EQ(run_cli(base + (dir / "a.csv").string()).exit_code, 0);
  ASSERT_EQ(run_cli(base + (dir / "b.csv").string()).exit_code, 0);
  ASSERT_EQ(run_cli(base + (dir / "c.csv").string() + " --set sensor.seed=6").exit_code, 0);
  EXPECT_EQ(read_text(dir / "a.csv"), read_text(dir / "b.csv"));
  EXPECT_NE(read_text(dir / "a.csv"), read_text(dir / "c.csv"));
}

struct BadCase {
  const char* name;
  const char* scenario;
  const char* trajectory;
  const char* sets;
  const char* expected;  // part of the message
};

class CliIndentBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliIndentBadInput, NamedErrorNonZeroExitNoOutputFile) {
  const BadCase& c = GetParam();
  const fs::path dir = temp_dir(std::string("indent_bad_") + c.name);
  write_text(dir / "s.yaml", c.scenario);
  write_text(dir / "traj.csv", c.trajectory);
  const auto r =
      run_cli("indent " + (dir / "s.yaml").string() + " --trajectory " +
              (dir / "traj.csv").string() + " --out " + (dir / "out.csv").string() + " " + c.sets);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

INSTANTIATE_TEST_SUITE_P(
    Errors, CliIndentBadInput,
    ::testing::Values(
        BadCase{"c1", "soil:\n  c1: -5\n", "t,z\n0,0\n", "", "s.yaml:2: soil.c1 = -5: must be > 0"},
        BadCase{"key", "soil:\n  cone: 1\n", "t,z\n0,0\n", "", "s.yaml:2: unknown key 'soil.cone'"},
        BadCase{"set", "", "t,z\n0,0\n", "--set wheel.radius=0", "wheel.radius = 0: must be > 0"},
        BadCase{"column", "", "t,depth\n0,0\n", "", "traj.csv:1: missing column 'z'"},
        BadCase{"number", "", "t,z\n0,0\n1,abc\n", "",
                "traj.csv:3: column 'z': 'abc' is not a number"},
        BadCase{"nan", "", "t,z\n0,0\n1,nan\n", "", "traj.csv:3: column 'z': 'nan' is not finite"},
        BadCase{"ragged", "", "t,z\n0,0\n1\n", "", "traj.csv:3: 1 cells, header has 2 columns"},
        BadCase{"order", "", "t,z\n0,0\n1,0.01\n1,0.02\n", "",
                "traj.csv:4: column 't' must increase"},
        BadCase{"empty", "", "t,z\n", "", "traj.csv: no data rows"},
        BadCase{"dupcol", "", "t,z,z\n0,0,0\n", "", "traj.csv:1: duplicate column 'z'"},
        BadCase{"huge_gap", "", "t,z\n0,0\n1e9,0.01\n", "",
                "traj.csv:3: the trajectory needs 1e+12 plant steps"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(CliIndent, TrajectoryIndentAgreeOnTheSurfaceHeight) {
  // trajectory writes coordinates, indent reads them: a shifted surface shifts the whole plan.
  const fs::path dir = temp_dir("indent_zg0");
  write_text(dir / "s.yaml", "soil:\n  z_g0: 0.05\n");
  ASSERT_EQ(run_cli("trajectory " + (dir / "s.yaml").string() + " --out " + (dir / "t.csv").string())
                .exit_code,
            0);
  ASSERT_EQ(run_cli("indent " + (dir / "s.yaml").string() + " --trajectory " +
                    (dir / "t.csv").string() + " --out " + (dir / "f.csv").string())
                .exit_code,
            0);
  const io::CsvTable plan = io::read_csv(dir / "t.csv");
  EXPECT_LT(plan.rows.front()[1], 0.05);  // starts above the surface at z_g0 = 0.05
  const io::CsvTable f = io::read_csv(dir / "f.csv");
  double f_max = 0;
  for (const auto& row : f.rows) f_max = std::max(f_max, row[2]);
  EXPECT_GT(f_max, 50.0);
}

TEST(CliIndent, HelpExplainsTheCommand) {
  const auto r = run_cli("indent --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("t,z,F,sigma,p,q,e"), std::string::npos);
  EXPECT_NE(run_cli("--help").output.find("indent"), std::string::npos);
}

}  // namespace
}  // namespace terraforce::testing
