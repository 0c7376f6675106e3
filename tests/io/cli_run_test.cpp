// terraforce run / compare end to end through the built CLI.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "terraforce/io/files.hpp"

namespace terraforce::testing {
namespace {

namespace fs = std::filesystem;

const std::string kShort =
    "experiment:\n  t_set: 3\n  t_ramp: 0.5\n  t_drive: 2\n  t_hold: 0.5\n"
    "wheel:\n  grousers: {count: 12, height: 0.004}\nmotion:\n  travel_refresh: true\n";

TEST(CliRun, WritesTheInterfaceFilesAndTheSameBytesForTheSameSeed) {
  const fs::path dir = temp_dir("run_ok");
  write_text(dir / "s.yaml", kShort);
  const std::string base =
      "run " + (dir / "s.yaml").string() + " --controller aac --no-plot --out ";
  ASSERT_EQ(run_cli(base + (dir / "a").string()).exit_code, 0);
  ASSERT_EQ(run_cli(base + (dir / "b").string()).exit_code, 0);
  const auto r = run_cli(base + (dir / "c").string() + " --set sensor.seed=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string a = read_text(dir / "a/timeseries.csv");
  EXPECT_EQ(a, read_text(dir / "b/timeseries.csv"));
  EXPECT_NE(a, read_text(dir / "c/timeseries.csv"));
  EXPECT_EQ(
      a.substr(0, a.find('\n')),
      "t,phase,z_tcp,z_w,F,F_mea,f_des,error,x_f,A_gain,k_NFE,k_WMC,k_NST,c_est,omega,v,p,q,e");
  const io::CsvTable t = [&] {
    // phase is text; check the numeric columns by reading a copy without it
    std::string numeric;
    std::size_t pos = 0;
    while (pos < a.size()) {
      const std::size_t end = a.find('\n', pos);
      std::string line = a.substr(pos, end - pos);
      const std::size_t c1 = line.find(','), c2 = line.find(',', c1 + 1);
      numeric += line.substr(0, c1) + line.substr(c2) + "\n";
      pos = end + 1;
    }
    write_text(dir / "numeric.csv", numeric);
    return io::read_csv(dir / "numeric.csv");
  }();
  EXPECT_EQ(t.rows.size(), 1626u);  // one row per RSI cycle over 3 + 0.5 + 2 + 0.5 + 0.5 s
  const auto m = nlohmann::json::parse(read_text(dir / "a/metrics.json"));
  EXPECT_EQ(m["controller"], "aac");
  EXPECT_EQ(m["scenario"], "s");
  for (const char* phase : {"setting", "drive", "stop"})
    for (const char* key :
         {"rms_error_N", "max_abs_error_N", "mean_error_N", "within_5pct_fraction",
          "settling_time_s", "overshoot_N", "impact_speed_mps", "final_sinkage_m"})
      EXPECT_TRUE(m["phases"][phase].contains(key)) << phase << " " << key;
  EXPECT_TRUE(m["phases"]["drive"]["overshoot_N"].is_null());
  EXPECT_TRUE(m["overall"]["rms_error_N"].is_number());
  EXPECT_TRUE(fs::exists(dir / "a/scenario.yaml"));
}

TEST(CliCompare, TableComparisonJsonAndPerRunResults) {
  const fs::path dir = temp_dir("compare_ok");
  write_text(dir / "one.yaml", kShort);
  write_text(dir / "two.yaml", kShort + "soil:\n  c1: 1e7\n  c20: 2e5\n  c2p: 5e6\n");
  const auto r =
      run_cli("compare " + (dir / "one.yaml").string() + " " + (dir / "two.yaml").string() +
              " --no-plot --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("drive RMS"), std::string::npos);
  const auto c = nlohmann::json::parse(read_text(dir / "out/comparison.json"));
  ASSERT_EQ(c["scenarios"].size(), 2u);
  EXPECT_EQ(c["scenarios"][1]["scenario"], "two");
  EXPECT_EQ(c["scenarios"][1]["ac"]["controller"], "ac");
  EXPECT_EQ(c["scenarios"][1]["aac"]["controller"], "aac");
  EXPECT_EQ(c["scenarios"][0]["aac"],
            nlohmann::json::parse(read_text(dir / "out/one/aac/metrics.json")));
}

TEST(CliRun, BadScenarioWritesNothing) {
  const fs::path dir = temp_dir("run_bad");
  write_text(dir / "s.yaml", "controller:\n  A0: -1\n");
  auto r =
      run_cli("run " + (dir / "s.yaml").string() + " --no-plot --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("s.yaml:2: controller.A0 = -1: must be > 0"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  r = run_cli("compare " + (dir / "s.yaml").string() + " --no-plot --out " +
              (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "out"));
  r = run_cli("run " + (dir / "s.yaml").string() + " --controller pid");
  EXPECT_NE(r.exit_code, 0);
}

TEST(CliRun, NumericalBlowUpIsReportedAndNothingWritten) {
  const fs::path dir = temp_dir("run_nan");
  write_text(dir / "s.yaml", kShort + "sensor:\n  bias: 1e300\n");
  const auto r =
      run_cli("run " + (dir / "s.yaml").string() + " --no-plot --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("non-finite"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace terraforce::testing
