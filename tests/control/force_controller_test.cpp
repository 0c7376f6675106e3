#include "terraforce/control/force_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "support/alloc_counter.hpp"
#include "terraforce/core/error.hpp"

namespace terraforce::control {
namespace {

constexpr double kTs = 0.004;  // RSI cycle [s]
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool all_finite(const ControlOutput& o) {
  return std::isfinite(o.x_f) && std::isfinite(o.dx) && std::isfinite(o.error) &&
         std::isfinite(o.f_filtered) && std::isfinite(o.A_gain) && std::isfinite(o.k_NFE) &&
         std::isfinite(o.k_WMC) && std::isfinite(o.k_NST) && std::isfinite(o.c_est);
}

// Closed loop on a linear spring F = k (z - z_s) (both signs, so the loop stays linear) with a
// robot that reaches each commanded x_f after `delay` extra cycles: the measurement in cycle i
// sees x_f[i - 1 - delay]. Noise-free unless `noise_std` > 0.
struct SpringLoop {
  ForceController controller;
  double k;
  double z_s = 0.0;
  int delay = 0;
  double noise_std = 0.0;
  std::mt19937_64 rng{12345};
  std::deque<double> pipeline;  // commanded positions on their way to the robot
  double z = 0.0;               // current robot position [m]
  double t = 0.0;
  ControlOutput out{};

  SpringLoop(const ControllerParams& p, double stiffness, int delay_cycles = 0)
      : controller(p), k(stiffness), delay(delay_cycles), pipeline(delay_cycles, 0.0) {}

  double force() {
    double f = k * (z - z_s);
    if (noise_std > 0.0) f += std::normal_distribution<double>(0.0, noise_std)(rng);
    return f;
  }

  ControlStatus step(double f_des, double omega_cur = 0.0, double omega_set = 0.0,
                     bool setting = true) {
    ControlInput in{t, force(), f_des, z, omega_cur, omega_set, setting};
    const ControlStatus s = controller.step(in, out);
    pipeline.push_back(out.x_f);
    z = pipeline.front();
    pipeline.pop_front();
    t += kTs;
    return s;
  }
};

// ---------------------------------------------------------------- parameters

TEST(ControllerParamsCheck, DefaultsAreValid) {
  EXPECT_FALSE(check(ControllerParams{}).has_value());
  ControllerParams aac;
  aac.type = ControllerType::kAac;
  EXPECT_FALSE(check(aac).has_value());
  EXPECT_NO_THROW(ForceController{aac});
}

TEST(ControllerParamsCheck, ViolationsNameTheKey) {
  ControllerParams p;
  p.A0 = -1.0;
  EXPECT_EQ(check(p)->message, "controller.A0 = -1: must be > 0");
  p = ControllerParams{};
  p.aac.g0 = 0.6;
  EXPECT_EQ(check(p)->message, "controller.aac.g0 = 0.6: must be < controller.aac.g1 = 0.5");
  p = ControllerParams{};
  p.order = 3;
  EXPECT_EQ(check(p)->message, "controller.order = 3: must be an integer in [0, 2]");
  p = ControllerParams{};
  p.type = ControllerType::kAac;
  p.order = 1;
  EXPECT_EQ(check(p)->message, "controller.order = 1: must be 0 for controller.type = aac");
  p = ControllerParams{};
  p.max_step = 0.0;
  EXPECT_EQ(check(p)->message, "controller.max_step = 0: must be > 0");
  p = ControllerParams{};
  p.lowpass_hz = -5.0;
  EXPECT_EQ(check(p)->key, "controller.lowpass_hz");
  p = ControllerParams{};
  p.f_abort = 5.0;
  EXPECT_EQ(check(p)->message,
            "controller.surface_threshold = 10: must be < controller.f_abort = 5");
  p = ControllerParams{};
  p.cycle = kNan;
  EXPECT_EQ(check(p, "ctl")->message, "ctl.cycle = nan: must be > 0");
  p = ControllerParams{};
  p.aac.lambda = 1.01;
  EXPECT_EQ(check(p, "")->message, "aac.lambda = 1.01: must be in (0, 1]");
}

TEST(ForceController, ConstructorThrowsConfigErrorWithKey) {
  ControllerParams p;
  p.aac.c0 = 0.0;
  try {
    ForceController c(p);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "controller.aac.c0");
    EXPECT_STREQ(e.what(), "controller.aac.c0 = 0: must be > 0");
  }
}

// ---------------------------------------------------------------- AC dynamics

// Order 0 on a spring, robot without delay: e[i] = (1 - K)^i e[0], K = A0 k T_s, the discrete
// form of the first-order lag with tau = 1 / (A0 k) = 0.5 s (A0 = 2e-5, k = 1e5).
TEST(ForceControllerAc, ReachesSetpointWithTimeConstantOneOverA0k) {
  ControllerParams p;  // defaults: A0 = 2e-5, T_s = 4 ms
  const double k = 1.0e5;
  const double f_des = 100.0;
  const double tau = 1.0 / (p.A0 * k);
  const double kk = p.A0 * k * kTs;  // 0.008
  SpringLoop loop(p, k);
  const int n_tau = static_cast<int>(std::lround(tau / kTs));  // 125 cycles
  double f_at_tau = 0.0;
  double f_at_3tau = 0.0;
  for (int i = 0; i <= 3 * n_tau; ++i) {
    const double f = loop.force();  // the force measured in cycle i
    // Exact discrete response (tight check of the integrator gain).
    ASSERT_NEAR(f, f_des * (1.0 - std::pow(1.0 - kk, i)), 1e-9) << i;
    if (i == n_tau) f_at_tau = f;
    if (i == 3 * n_tau) f_at_3tau = f;
    EXPECT_EQ(loop.step(f_des), ControlStatus::kOk);
  }
  // Continuous-time view: (1 - K)^n vs exp(-K n) differ by ~ K n^... = exp(-1) * K / 2 = 0.15 %
  // of f_des at t = tau; 0.5 % tolerance still rejects a gain off by 2 % or more.
  EXPECT_NEAR(f_at_tau / f_des, 1.0 - std::exp(-1.0), 0.005);
  EXPECT_NEAR(f_at_3tau / f_des, 1.0 - std::exp(-3.0), 0.005);
}

struct Windows {
  double early;  // |e| in the first cycle (the initial error)
  double late;   // max |e| over the last 200 cycles
  bool limited;  // a step or range limit was hit
};

// Closed loop with a pure delay of n cycles at loop gain K = ratio * K_crit,
// K_crit = 2 sin(pi / (2 (2n + 1))), the stability limit of z^n (z - 1) + K = 0.
Windows run_delayed_loop(int n, double ratio, int cycles) {
  const double k = 1.0e5;
  const double k_crit = 2.0 * std::sin(std::numbers::pi / (2.0 * (2.0 * n + 1.0)));
  ControllerParams p;
  p.A0 = ratio * k_crit / (k * kTs);
  p.max_step = 1.0;         // the linear loop only; the range limit stops a divergence
  p.max_correction = 0.01;  // 1000 N on the spring
  p.f_abort = 1.0e9;
  SpringLoop loop(p, k, n);
  Windows w{0.0, 0.0, false};
  for (int i = 0; i < cycles; ++i) {
    const ControlStatus s = loop.step(100.0);
    if (s == ControlStatus::kStepLimited || s == ControlStatus::kRangeLimited) w.limited = true;
    const double e = std::abs(loop.out.error);
    if (i == 0) w.early = e;
    if (i >= cycles - 200) w.late = std::max(w.late, e);
  }
  return w;
}

TEST(ForceControllerAc, DelayedLoopStableBelowCriticalGain) {
  for (int n : {0, 1, 3, 5}) {
    const Windows w = run_delayed_loop(n, 0.8, 6000);
    EXPECT_FALSE(w.limited) << n;
    EXPECT_NEAR(w.early, 100.0, 1e-9) << n;  // the initial error
    EXPECT_LT(w.late, 1e-3 * w.early) << "n = " << n;
  }
}

TEST(ForceControllerAc, DelayedLoopDivergesAboveCriticalGain) {
  for (int n : {0, 1, 3, 5}) {
    const Windows w = run_delayed_loop(n, 1.2, 6000);
    EXPECT_TRUE(w.limited) << n;            // grew until the range limit
    EXPECT_GT(w.late, 5.0 * w.early) << n;  // a sustained oscillation at the limits
  }
}

// Sharper: the boundary is where the formula puts it (here n = 3, K_crit = 0.445).
TEST(ForceControllerAc, DelayedLoopBoundaryIsSharp) {
  EXPECT_LT(run_delayed_loop(3, 0.95, 20000).late, 1e-2);
  EXPECT_TRUE(run_delayed_loop(3, 1.05, 20000).limited);
}

TEST(ForceControllerAc, ProportionalAndDerivativeTerms) {
  ControllerParams p;
  p.order = 1;
  p.A0 = 1e-5;
  p.A1 = 1e-6;
  {
    ForceController c(p);
    ControlOutput out{};
    for (int i = 0; i < 100; ++i) {
      // Constant error 10 N: x_f = A0 T_s (i + 1) e + A1 e.
      EXPECT_EQ(c.step({i * kTs, 90.0, 100.0, 0.0, 0.0, 0.0, true}, out), ControlStatus::kOk);
      EXPECT_NEAR(out.x_f, p.A0 * kTs * (i + 1) * 10.0 + p.A1 * 10.0, 1e-15) << i;
    }
  }
  p.order = 2;
  p.A2 = 2e-7;
  ForceController c(p);
  ControlOutput out{};
  const double rate = 50.0;  // error ramps at 50 N/s
  double sum_e = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double e = 10.0 + rate * i * kTs;
    sum_e += e;
    EXPECT_EQ(c.step({i * kTs, 100.0 - e, 100.0, 0.0, 0.0, 0.0, true}, out), ControlStatus::kOk);
  }
  // The filtered derivative of a ramp settles at its slope (transient exp(-4 s / 0.02 s) = 0).
  const double e_last = 10.0 + rate * 999 * kTs;
  EXPECT_NEAR((out.x_f - p.A0 * kTs * sum_e - p.A1 * e_last) / p.A2, rate, 1e-6);
}

TEST(ForceController, LowPassFiltersTheMeasuredForce) {
  ControllerParams p;
  p.lowpass_hz = 10.0;
  ForceController c(p);
  ControlOutput out{};
  (void)c.step({0.0, 0.0, 0.0, 0.0, 0.0, 0.0, true}, out);  // starts the filter at 0 N
  const double wc = 2.0 * std::numbers::pi * p.lowpass_hz;
  for (int i = 1; i <= 50; ++i) {
    (void)c.step({i * kTs, 100.0, 0.0, 0.0, 0.0, 0.0, true}, out);
    EXPECT_NEAR(out.f_filtered, 100.0 * (1.0 - std::exp(-wc * kTs * i)), 1e-9) << i;
    EXPECT_NEAR(out.error, -out.f_filtered, 1e-12);  // the error uses the filtered force
  }
}

// ---------------------------------------------------------------- AAC

TEST(ForceControllerAac, GainIsTheProductOfTheScheduleAndActsOnTheIntegral) {
  ControllerParams p;
  p.type = ControllerType::kAac;
  ForceController c(p);
  ControlOutput out{};
  double x_prev = 0.0;
  // Approach, contact, and sweep through all NFE and WMC regions (noise-free spring 1e5 N/m).
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> f_mea(0.0, 400.0);
  for (int i = 0; i < 2000; ++i) {
    const double omega_cur = std::min(1.0, i / 1000.0);
    const ControlInput in{i * kTs, f_mea(rng), 200.0, 0.001 + 1e-6 * i, omega_cur, 1.0, i < 500};
    const ControlStatus s = c.step(in, out);
    ASSERT_TRUE(s == ControlStatus::kOk || s == ControlStatus::kStepLimited);
    const GainFactors g = aac_gain(out.error, 200.0, omega_cur, 1.0, out.c_est, p.aac);
    ASSERT_EQ(out.k_NFE, g.k_nfe);
    ASSERT_EQ(out.k_WMC, g.k_wmc);
    ASSERT_EQ(out.k_NST, g.k_nst);
    ASSERT_DOUBLE_EQ(out.A_gain, (g.k_nfe + g.k_wmc) * g.k_nst * p.A0);
    const double dx = std::clamp(kTs * out.A_gain * out.error, -p.max_step, p.max_step);
    ASSERT_NEAR(out.x_f, x_prev + dx, 1e-15) << i;
    x_prev = out.x_f;
  }
  EXPECT_TRUE(out.surface_found);
}

TEST(ForceControllerAc, ReportsNeutralFactors) {
  ForceController c(ControllerParams{});
  ControlOutput out{};
  (void)c.step({0.0, 50.0, 200.0, 0.0, 0.5, 1.0, true}, out);
  EXPECT_EQ(out.A_gain, ControllerParams{}.A0);
  EXPECT_EQ(out.k_NFE, 1.0);
  EXPECT_EQ(out.k_WMC, 0.0);
  EXPECT_EQ(out.k_NST, 1.0);
  EXPECT_DOUBLE_EQ(out.x_f, kTs * 2e-5 * 150.0);
}

// On a soft soil (c = c0 / 20) AC is slow; the NST factor (vs = 5) and NFE (v1 = 3) speed
// AAC up, and it still settles on the setpoint under sensor noise.
TEST(ForceControllerAac, SettlesFasterThanAcOnSoftSoil) {
  auto settle_time = [](ControllerType type) {
    ControllerParams p;
    p.type = type;
    SpringLoop loop(p, 5.0e3, 3);
    loop.z_s = 0.002;  // the wheel starts 2 mm above the surface, as in the setting phase
    loop.noise_std = 1.5;
    double last_outside = 0.0;
    for (int i = 0; i < 15000; ++i) {
      const auto s = loop.step(200.0);
      EXPECT_NE(s, ControlStatus::kAborted);
      if (std::abs(loop.out.error) > 10.0) last_outside = loop.t;  // +-5 % band
    }
    EXPECT_LT(std::abs(loop.out.error), 10.0);
    return last_outside;
  };
  const double t_ac = settle_time(ControllerType::kAc);
  const double t_aac = settle_time(ControllerType::kAac);
  EXPECT_LT(t_aac, 0.5 * t_ac) << "AC " << t_ac << " s, AAC " << t_aac << " s";
}

// ---------------------------------------------------------------- limits, abort, input

TEST(ForceController, StepAndRangeLimitsHoldWithoutWindup) {
  for (int order : {0, 1}) {
    ControllerParams p;
    p.order = order;
    p.A0 = 1e-3;  // wants 4e-4 m per cycle at 100 N: twice max_step
    p.A1 = order == 1 ? 1e-6 : 0.0;
    ForceController c(p);
    ControlOutput out{};
    // No contact: the wheel is lowered at max_step until the range limit, for 40 s.
    int range_limited = 0;
    for (int i = 0; i < 10000; ++i) {
      const ControlStatus s = c.step({i * kTs, 0.0, 100.0, 0.0, 0.0, 0.0, true}, out);
      if (i < 1400) {
        ASSERT_EQ(s, ControlStatus::kStepLimited) << i;
        ASSERT_NEAR(out.dx, p.max_step, 1e-15);
      }
      ASSERT_LE(std::abs(out.dx), p.max_step * (1.0 + 1e-12));  // up to rounding of x_f
      ASSERT_LE(std::abs(out.x_f), p.max_correction);
      if (s == ControlStatus::kRangeLimited) ++range_limited;
    }
    EXPECT_GT(range_limited, 8000) << order;
    EXPECT_EQ(out.x_f, p.max_correction);
    // The error reverses: the correction leaves the limit at once (no wound-up integrator).
    const ControlStatus s = c.step({40.0, 110.0, 100.0, 0.3, 0.0, 0.0, false}, out);
    EXPECT_NE(s, ControlStatus::kRangeLimited) << order;
    EXPECT_LT(out.x_f, p.max_correction) << order;
  }
}

TEST(ForceController, AbortLatchesRetractsUntilForceIsLowThenHolds) {
  ControllerParams p;  // f_abort 1000 N, max_step 0.2 mm
  p.A0 = 2e-4;
  SpringLoop loop(p, 1.0e5);
  // A setpoint beyond the force limit drives the wheel in until the abort.
  int i = 0;
  ControlStatus s = ControlStatus::kOk;
  for (; i < 5000 && s != ControlStatus::kAborted; ++i) s = loop.step(2000.0);
  ASSERT_EQ(s, ControlStatus::kAborted);
  EXPECT_TRUE(loop.controller.aborted());
  EXPECT_GT(loop.out.f_filtered, 1000.0);  // the measurement that triggered it
  // Retraction: exactly max_step per cycle while the force is above 10 N.
  int retract = 0;
  int hold = 0;
  for (int j = 0; j < 400; ++j) {
    const double f = loop.force();
    EXPECT_EQ(loop.step(2000.0), ControlStatus::kAborted);
    if (f >= p.surface_threshold) {
      EXPECT_NEAR(loop.out.dx, -p.max_step, 1e-15);
      ++retract;
    } else {
      EXPECT_EQ(loop.out.dx, 0.0);
      ++hold;
    }
  }
  EXPECT_GT(retract, 40);  // >= 1000 N / (1e5 N/m * 0.2 mm)
  EXPECT_GT(hold, 100);
  EXPECT_LT(loop.force(), p.surface_threshold);
  // Only reset() clears it.
  loop.controller.reset();
  EXPECT_FALSE(loop.controller.aborted());
  EXPECT_EQ(loop.step(50.0), ControlStatus::kOk);
}

TEST(ForceController, NonFiniteInputIsRejectedAndTheLastCorrectionHeld) {
  ForceController c(ControllerParams{});
  ControlOutput out{};
  // Before any valid sample: x_f = 0 and everything finite.
  EXPECT_EQ(c.step({0.0, kNan, 100.0, 0.0, 0.0, 0.0, true}, out), ControlStatus::kInvalidInput);
  EXPECT_EQ(out.x_f, 0.0);
  EXPECT_TRUE(all_finite(out));
  for (int i = 0; i < 10; ++i) (void)c.step({i * kTs, 0.0, 100.0, 0.0, 0.0, 0.0, true}, out);
  const ControlOutput good = out;
  const ControlInput bad[] = {
      {kNan, 0.0, 100.0, 0.0, 0.0, 0.0, true},  {1.0, kNan, 100.0, 0.0, 0.0, 0.0, true},
      {1.0, 0.0, kInf, 0.0, 0.0, 0.0, true},    {1.0, 0.0, 100.0, -kInf, 0.0, 0.0, true},
      {1.0, 0.0, 100.0, 0.0, kNan, 0.0, true},  {1.0, 0.0, 100.0, 0.0, 0.0, kInf, true},
      {1.0, 1e300, 100.0, 0.0, 0.0, 0.0, true},
  };
  for (const ControlInput& in : bad) {
    EXPECT_EQ(c.step(in, out), ControlStatus::kInvalidInput);
    EXPECT_EQ(out.x_f, good.x_f);
    EXPECT_EQ(out.dx, 0.0);
    EXPECT_TRUE(all_finite(out));
  }
  // The state was not touched: the next valid step continues the integration.
  (void)c.step({1.0, 0.0, 100.0, 0.0, 0.0, 0.0, true}, out);
  EXPECT_NEAR(out.x_f, good.x_f + kTs * 2e-5 * 100.0, 1e-15);
}

TEST(ForceController, ResetReproducesTheRunBitForBit) {
  ControllerParams p;
  p.type = ControllerType::kAac;
  p.lowpass_hz = 20.0;
  SpringLoop loop(p, 1.0e5, 3);
  loop.noise_std = 1.5;
  std::vector<double> first;
  for (int i = 0; i < 500; ++i) {
    (void)loop.step(200.0);
    first.push_back(loop.out.x_f);
  }
  loop.controller.reset();
  ForceController fresh(p);
  ControlOutput a{}, b{};
  for (int i = 0; i < 500; ++i) {
    const ControlInput in{i * kTs, 1e5 * first[static_cast<std::size_t>(i)],
                          200.0,   first[static_cast<std::size_t>(i)],
                          0.0,     0.0,
                          true};
    (void)loop.controller.step(in, a);
    (void)fresh.step(in, b);
    ASSERT_EQ(a.x_f, b.x_f);
    ASSERT_EQ(a.c_est, b.c_est);
  }
}

// ---------------------------------------------------------------- real-time contract

TEST(ForceController, StepIsNoexceptAndAllocatesNothing) {
  static_assert(noexcept(std::declval<ForceController&>().step(std::declval<const ControlInput&>(),
                                                               std::declval<ControlOutput&>())));
  static_assert(noexcept(std::declval<ForceController&>().reset()));
  ControllerParams variants[4];
  variants[1].type = ControllerType::kAac;
  variants[2].type = ControllerType::kAac;
  variants[2].aac.estimator = StiffnessEstimator::kIncremental;
  variants[2].lowpass_hz = 30.0;
  variants[3].order = 2;
  variants[3].A1 = 1e-7;
  variants[3].A2 = 1e-9;
  for (const ControllerParams& p : variants) {
    ForceController c(p);
    ControlOutput out{};
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 1.5);
    const double inputs_nan = kNan;
    double z = 0.0;
    testing::AllocationGuard guard;
    for (int i = 0; i < 20000; ++i) {
      const double f = (z > 0.001 ? 1e5 * (z - 0.001) : 0.0) + noise(rng);
      const ControlInput in{i * kTs, i % 997 == 0 ? inputs_nan : f, i < 12000 ? 200.0 : 1500.0,
                            z,       std::min(1.0, i * 1e-4),       1.0,
                            i < 5000};
      (void)c.step(in, out);
      z = out.x_f;
    }
    c.reset();
    EXPECT_EQ(guard.count(), 0u);
    EXPECT_TRUE(c.aborted() == false);
  }
}

}  // namespace
}  // namespace terraforce::control
