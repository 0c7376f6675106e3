#include "terraforce/fit/soil_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "terraforce/core/error.hpp"
#include "terraforce/fit/trajectory.hpp"

namespace terraforce::fit {
namespace {

// The soil the synthetic data are made with: medium soil, creep time constant d/c1 = 0.5 s,
// creep threshold 10 kPa (a quarter of the peak stress, so that holds keep a force).
model::WheelSoilParams truth() {
  model::WheelSoilParams p;
  p.soil.c1 = 1.0e8;
  p.soil.c20 = 1.0e6;
  p.soil.c2p = 5.0e7;
  p.soil.d = 5.0e7;
  p.soil.sigma_damp = 1.0e4;
  p.wheel.radius = 0.125;
  p.wheel.width = 0.10;
  return p;
}

constexpr double kNoiseN = 1.5;  // sensor noise [N], the scenario default

LoadingTrajectoryOptions plan(double rate) {
  LoadingTrajectoryOptions o;
  o.cycles = 3;
  o.max_depth = 0.02;
  o.hold = 1.0;
  o.rate = rate;
  return o;
}

/// Synthetic measurement: the model's force along `motion` plus seeded Gaussian noise.
PressInData synthesize(const model::PrescribedMotion& motion, std::uint64_t seed,
                       const model::WheelSoilParams& soil = truth()) {
  PressInData d;
  d.t = motion.t;
  d.z = motion.z;
  d.F.resize(motion.t.size());
  const model::WheelSoil plant(soil);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, kNoiseN);
  const auto status = model::run_prescribed(
      plant, motion, 1e-3, [&](std::size_t i, const model::WheelSoilOutput& out, const auto&) {
        d.F[i] = out.force + noise(rng);
      });
  EXPECT_EQ(status, model::PlantStatus::kOk);
  return d;
}

SoilFitSummary fit(const PressInData& data, const model::WheelSoilParams& fixed = truth()) {
  const SoilFitProblem problem(data, fixed);
  SoilFitOptions options;
  SoilFitSummary summary;
  Solve(options, problem, &summary);
  return summary;
}

TEST(SoilFit, RecoversKnownParametersWithinTheirStandardErrors) {
  const auto data = synthesize(make_loading_trajectory(plan(200.0), truth()), 7);
  const SoilFitSummary s = fit(data);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.BriefReport();
  EXPECT_EQ(s.termination, "CONVERGENCE") << s.BriefReport();
  ASSERT_TRUE(s.covariance_ok) << s.BriefReport();
  EXPECT_TRUE(s.warnings.empty()) << s.BriefReport();
  const auto got = s.params.to_array();
  const auto err = s.std_error.to_array();
  const auto want = SoilFitParams{1.0e8, 1.0e6, 5.0e7, 5.0e7}.to_array();
  for (std::size_t k = 0; k < got.size(); ++k) {
    // 4 standard errors: a false alarm once in ~16000 per parameter, and the standard error
    // itself must be meaningful (a few percent, not a free parameter).
    EXPECT_NEAR(got[k], want[k], 4.0 * err[k]) << SoilFitParams::names()[k] << "\n"
                                               << s.BriefReport();
    EXPECT_LT(err[k], 0.1 * want[k]) << SoilFitParams::names()[k];
  }
  // The residual is the sensor noise.
  EXPECT_NEAR(s.rms_residual_N, kNoiseN, 0.1 * kNoiseN);
  ASSERT_EQ(s.fitted_force.size(), data.F.size());
}

TEST(SoilFit, StandardErrorsShrinkWithMoreData) {
  const auto few = fit(synthesize(make_loading_trajectory(plan(100.0), truth()), 11));
  const auto many = fit(synthesize(make_loading_trajectory(plan(400.0), truth()), 11));
  ASSERT_TRUE(few.covariance_ok && many.covariance_ok);
  const auto a = few.std_error.to_array();
  const auto b = many.std_error.to_array();
  for (std::size_t k = 0; k < a.size(); ++k) {
    // 4x the samples: 1/2 the standard error for independent noise; allow up to 0.7.
    EXPECT_LT(b[k], 0.7 * a[k]) << SoilFitParams::names()[k];
    EXPECT_GT(b[k], 0.3 * a[k]) << SoilFitParams::names()[k];
  }
}

TEST(SoilFit, StartsFromAGuessMadeFromTheData) {
  const auto data = synthesize(make_loading_trajectory(plan(200.0), truth()), 3);
  const SoilFitProblem problem(data, truth());
  const SoilFitParams g = problem.initial_guess();
  // Within an order of magnitude of the truth for the parameters the data show directly.
  EXPECT_GT(g.c1, 1.0e7);
  EXPECT_LT(g.c1, 1.0e9);
  EXPECT_GT(g.c20 + g.c2p * 0.02, 0.3 * (1.0e6 + 5.0e7 * 0.02));
  EXPECT_LT(g.c20 + g.c2p * 0.02, 3.0 * (1.0e6 + 5.0e7 * 0.02));
}

TEST(SoilFit, WarnsThatC1IsNotIdentifiableWithoutUnloading) {
  model::PrescribedMotion m;  // monotonic loading at 10 mm/s with holds, never going back
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 0.01;
    m.t.push_back(t);
    const double phase = std::fmod(t, 2.0);
    m.z.push_back(0.004 * std::floor(t / 2.0) + 0.004 * std::min(phase / 0.4, 1.0));
  }
  const SoilFitProblem problem(synthesize(m, 5), truth());
  EXPECT_FALSE(problem.has_unloading());
  EXPECT_TRUE(problem.has_hold(0.5));
  SoilFitSummary s;
  Solve(SoilFitOptions{}, problem, &s);
  bool warned = false;
  for (const auto& w : s.warnings) warned |= w.rfind("c1 is not identifiable", 0) == 0;
  EXPECT_TRUE(warned) << s.BriefReport();
}

TEST(SoilFit, WarnsThatDIsNotIdentifiableWithoutHold) {
  LoadingTrajectoryOptions o = plan(200.0);
  o.hold = 0.0;
  const SoilFitProblem problem(synthesize(make_loading_trajectory(o, truth()), 5), truth());
  EXPECT_TRUE(problem.has_unloading());
  EXPECT_FALSE(problem.has_hold(0.5));
  SoilFitSummary s;
  Solve(SoilFitOptions{}, problem, &s);
  bool warned = false;
  for (const auto& w : s.warnings) warned |= w.rfind("d is not identifiable", 0) == 0;
  EXPECT_TRUE(warned) << s.BriefReport();
}

TEST(SoilFit, BriefReportNamesParametersAndResidual) {
  const SoilFitSummary s = fit(synthesize(make_loading_trajectory(plan(100.0), truth()), 1));
  const std::string r = s.BriefReport();
  for (const char* key : {"c1 = ", "c20 = ", "c2p = ", "d = ", "RMS residual", "CONVERGENCE"})
    EXPECT_NE(r.find(key), std::string::npos) << key << "\n" << r;
}

TEST(SoilFitOptions, DefaultsAreValidAndViolationsNamed) {
  std::string why;
  EXPECT_TRUE(SoilFitOptions{}.IsValid(&why)) << why;
  SoilFitOptions o;
  o.num_starts = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("fit.num_starts"), std::string::npos) << why;
  o = SoilFitOptions{};
  o.lower_bound.c1 = 1e13;  // above the upper bound
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("c1"), std::string::npos) << why;
  o = SoilFitOptions{};
  o.max_step = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  SoilFitSummary s;
  const auto data = synthesize(make_loading_trajectory(plan(50.0), truth()), 1);
  EXPECT_THROW(Solve(o, SoilFitProblem(data, truth()), &s), ConfigError);
}

PressInData small_data() {
  PressInData d;
  d.source = "d.csv";
  for (int i = 0; i < 10; ++i) {
    d.t.push_back(0.1 * i);
    d.z.push_back(0.001 * i);
    d.F.push_back(10.0 * i);
    d.lines.push_back(i + 2);
  }
  return d;
}

std::string rejection(const PressInData& d) {
  try {
    const SoilFitProblem p(d, truth());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SoilFitProblem, AcceptsGoodData) { EXPECT_EQ(rejection(small_data()), "accepted"); }

TEST(SoilFitProblem, RejectsNaNNamingTheLine) {
  auto d = small_data();
  d.F[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rejection(d), "d.csv:5: column 'F' is not finite");
}

TEST(SoilFitProblem, RejectsUnsortedAndRepeatedTimes) {
  auto d = small_data();
  d.t[4] = d.t[3];
  EXPECT_NE(rejection(d).find("d.csv:6: column 't' must increase strictly"), std::string::npos)
      << rejection(d);
  d = small_data();
  d.t[6] = 0.0;
  EXPECT_NE(rejection(d).find("d.csv:8:"), std::string::npos) << rejection(d);
}

TEST(SoilFitProblem, RejectsFewerSamplesThanParameters) {
  auto d = small_data();
  d.t.resize(4);
  d.z.resize(4);
  d.F.resize(4);
  EXPECT_NE(rejection(d).find("4 samples, need more than the 4 fitted parameters"),
            std::string::npos)
      << rejection(d);
}

TEST(SoilFitProblem, RejectsATrajectoryThatNeverTouchesTheSoil) {
  auto d = small_data();
  for (auto& z : d.z) z = -0.01 + z * 0.1;
  EXPECT_NE(rejection(d).find("never touches the soil"), std::string::npos) << rejection(d);
  // Touching, but in contact for fewer samples than parameters.
  d = small_data();
  for (auto& z : d.z) z -= 0.0065;
  EXPECT_NE(rejection(d).find("only 3 samples in contact"), std::string::npos) << rejection(d);
}

TEST(SoilFitProblem, RejectsColumnsOfDifferentLength) {
  auto d = small_data();
  d.F.pop_back();
  EXPECT_NE(rejection(d).find("differ in length"), std::string::npos) << rejection(d);
}

TEST(SoilFitProblem, DepthIsMeasuredFromZg0) {
  auto plant = truth();
  plant.soil.z_g0 = 0.002;  // the true surface lies 2 mm below the measured one
  const SoilFitProblem p(small_data(), plant);
  EXPECT_DOUBLE_EQ(p.motion().z[5], 0.005 - 0.002);
}

}  // namespace
}  // namespace terraforce::fit
