// Acceptance of the controllers on the benchmark suite and on soils beyond it (issue 3):
// AAC settles faster than AC in the setting phase, its drive-phase RMS force error is no worse
// than AC's (within 5 %), summed over the runs it is clearly lower, and nothing hits f_abort.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "terraforce/io/benchmark_run.hpp"

namespace terraforce::io {
namespace {

namespace fs = std::filesystem;

double settle(const RunResult& r) {
  return r.metrics.setting.settling_time_s.value_or(std::numeric_limits<double>::infinity());
}

struct Totals {
  double ac = 0, aac = 0;
};

void check_pair(const Scenario& sc, Totals& totals) {
  const RunResult ac = run_benchmark(with_controller(sc, control::ControllerType::kAc));
  const RunResult aac = run_benchmark(with_controller(sc, control::ControllerType::kAac));
  SCOPED_TRACE(sc.name);
  EXPECT_LT(settle(aac), settle(ac));
  EXPECT_LE(aac.metrics.drive.rms_error_N, 1.05 * ac.metrics.drive.rms_error_N);
  for (const RunResult* r : {&ac, &aac}) {
    EXPECT_FALSE(r->metrics.aborted) << r->controller;
    EXPECT_LT(r->metrics.overall.max_force_N, sc.controller.f_abort) << r->controller;
  }
  totals.ac += ac.metrics.drive.rms_error_N;
  totals.aac += aac.metrics.drive.rms_error_N;
}

TEST(BenchmarkAcceptance, SuiteScenarios) {
  Totals totals;
  int n = 0;
  for (const auto& e :
       fs::directory_iterator(fs::path(TERRAFORCE_SOURCE_DIR) / "scenarios/benchmark")) {
    if (e.path().extension() != ".yaml") continue;
    check_pair(load_scenario(e.path()), totals);
    ++n;
  }
  EXPECT_GE(n, 4);
  EXPECT_LT(totals.aac, 0.8 * totals.ac);
}

// Soils between and beyond the suite's (geometric blends of loose, compacted and hard), at
// other loads and slips: the one tuning must not be fitted to the suite's exact parameters.
TEST(BenchmarkAcceptance, SoilsBeyondTheSuite) {
  const std::vector<std::vector<std::string>> cases = {
      {"name=between_loose_compacted", "soil.c1=3.16e7", "soil.c20=6.3e5", "soil.c2p=8.7e6",
       "soil.d=4.5e8", "experiment.f_des=250", "experiment.slip=0.4"},
      {"name=between_compacted_hard", "soil.c1=3.16e8", "soil.c20=1e7", "soil.c2p=1.2e8",
       "soil.d=1e10", "soil.sigma_damp=7e3", "experiment.f_des=80", "experiment.slip=0.1"},
      {"name=looser_than_loose", "soil.c1=3.16e6", "soil.c20=6.3e4", "soil.c2p=2.9e6",
       "soil.d=2.2e7", "experiment.f_des=120", "experiment.slip=0.3"},
  };
  Totals totals;
  for (auto sets : cases) {
    for (const char* s : {"motion.travel_refresh=true", "motion.slip_sinkage_k=0.05",
                          "wheel.grousers.count=20", "wheel.grousers.height=0.005"})
      sets.emplace_back(s);
    check_pair(default_scenario(sets), totals);
  }
  EXPECT_LT(totals.aac, 0.8 * totals.ac);
}

}  // namespace
}  // namespace terraforce::io
