// `terraforce fit` and `terraforce trajectory` end to end: the built CLI on synthetic data,
// and every bad input rejected with a message naming it, a non-zero exit and no output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CliFit : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("terraforce_cli_fit_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args) const {
    const std::string cmd = std::string(TERRAFORCE_CLI) + " " + args + " >" +
                            (dir_ / "stdout.txt").string() + " 2>" + (dir_ / "stderr.txt").string();
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir_ / "stdout.txt");
    r.err = slurp(dir_ / "stderr.txt");
    return r;
  }

  std::string scenario() const {
    return std::string(TERRAFORCE_SOURCE_DIR) + "/examples/fit/synthetic.yaml";
  }

  /// Synthetic t,z,F data: trajectory -> indent --noise -> first three columns.
  fs::path make_data() const {
    const Result t = run("trajectory " + scenario() + " --cycles 3 --hold 0.5 --rate 100 --out " +
                         (dir_ / "traj.csv").string());
    EXPECT_EQ(t.code, 0) << t.err;
    const Result i = run("indent " + scenario() + " --noise --trajectory " +
                         (dir_ / "traj.csv").string() + " --out " + (dir_ / "ind.csv").string());
    EXPECT_EQ(i.code, 0) << i.err;
    std::ifstream in(dir_ / "ind.csv");
    std::ofstream out(dir_ / "data.csv");
    std::string line;
    while (std::getline(in, line)) {
      std::size_t cut = line.find(',');
      cut = line.find(',', cut + 1);
      cut = line.find(',', cut + 1);
      out << line.substr(0, cut) << "\n";
    }
    return dir_ / "data.csv";
  }

  void write(const fs::path& p, const std::string& text) const { std::ofstream(p) << text; }

  /// Fits `data`; expects failure with `message` in stderr and no output directory.
  void expect_rejected(const fs::path& data, const std::string& message) const {
    const fs::path out = dir_ / "out";
    const Result r = run("fit --no-plot --data " + data.string() + " --scenario " + scenario() +
                         " --out " + out.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "output written despite the error";
  }

  fs::path dir_;
};

TEST_F(CliFit, FitsSyntheticDataAndWritesResults) {
  const fs::path data = make_data();
  const fs::path out = dir_ / "out";
  const Result r =
      run("fit --data " + data.string() + " --scenario " + scenario() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Soil fit: CONVERGENCE"), std::string::npos) << r.out;
  const std::string json = slurp(out / "fit.json");
  for (const char* key : {"\"params\"", "\"std_error\"", "\"rms_residual_N\"", "\"termination\"",
                          "\"iterations\"", "\"c1\"", "\"c20\"", "\"c2p\"", "\"d\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  const std::string yaml = slurp(out / "soil.yaml");
  EXPECT_NE(yaml.find("soil:\n  c1: "), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  sigma_damp: 10000"), std::string::npos) << yaml;
  EXPECT_TRUE(fs::exists(out / "fit_series.csv"));
  // The plot is best effort: either it exists or the CLI said why not.
  EXPECT_TRUE(fs::exists(out / "fit.png") || r.err.find("plotting failed") != std::string::npos);
}

TEST_F(CliFit, RejectsMissingColumn) {
  write(dir_ / "bad.csv", "t,z\n0,0\n0.1,0.001\n");
  expect_rejected(dir_ / "bad.csv", "missing column 'F'");
}

TEST_F(CliFit, RejectsRepeatedTimeNamingTheLine) {
  write(dir_ / "bad.csv", "t,z,F\n0,0,0\n0.1,0.001,5\n0.1,0.002,9\n0.3,0.003,14\n");
  expect_rejected(dir_ / "bad.csv", "bad.csv:4: column 't' must increase strictly");
}

TEST_F(CliFit, RejectsUnsortedTimeNamingTheLine) {
  write(dir_ / "bad.csv", "t,z,F\n0,0,0\n0.2,0.001,5\n0.1,0.002,9\n0.3,0.003,14\n");
  expect_rejected(dir_ / "bad.csv", "bad.csv:4:");
}

TEST_F(CliFit, RejectsNaNNamingTheLine) {
  write(dir_ / "bad.csv", "t,z,F\n0,0,0\n0.1,0.001,nan\n0.2,0.002,9\n");
  expect_rejected(dir_ / "bad.csv", "bad.csv:3:");
}

TEST_F(CliFit, RejectsFewerSamplesThanParameters) {
  write(dir_ / "bad.csv", "t,z,F\n0,0.001,1\n0.1,0.002,5\n0.2,0.003,9\n");
  expect_rejected(dir_ / "bad.csv", "3 samples, need more than the 4 fitted parameters");
}

TEST_F(CliFit, RejectsATrajectoryThatNeverTouchesTheSoil) {
  std::string csv = "t,z,F\n";
  for (int i = 0; i < 20; ++i) csv += std::to_string(0.1 * i) + ",-0.01,0\n";
  write(dir_ / "bad.csv", csv);
  expect_rejected(dir_ / "bad.csv", "never touches the soil");
}

TEST_F(CliFit, RejectsBadOverrideBeforeFitting) {
  const fs::path data = make_data();
  const fs::path out = dir_ / "out";
  const Result r = run("fit --data " + data.string() + " --scenario " + scenario() +
                       " --set soil.sigma_damp=-1 --out " + out.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("sigma_damp"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliFit, TrajectoryPlansLoadingAndUnloading) {
  const Result r = run("trajectory " + scenario() + " --cycles 2 --rate 50 --hold 1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("t,z\n", 0), 0u);
  const Result bad = run("trajectory --cycles 0 --out " + (dir_ / "t.csv").string());
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("trajectory.cycles = 0"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "t.csv"));
}

}  // namespace
