// Google Benchmark of one controller cycle (ForceController::step), AC and AAC, on a linear
// spring with sensor noise so that every branch of the gain schedule is exercised.

#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <random>

#include "terraforce/control/force_controller.hpp"

namespace {

using terraforce::control::ControlInput;
using terraforce::control::ControllerParams;
using terraforce::control::ControllerType;
using terraforce::control::ControlOutput;
using terraforce::control::ControlStatus;
using terraforce::control::ForceController;

void BM_ControlStep(benchmark::State& state, ControllerType type) {
  ControllerParams params;
  params.type = type;
  ForceController controller(params);
  // Pre-drawn noise so that the generator is not part of the measurement.
  std::array<double, 1024> noise{};
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n(0.0, 1.5);
  for (double& v : noise) v = n(rng);

  constexpr double k = 1.0e5;  // spring stiffness [N/m]
  ControlInput in{};
  in.f_des = 200.0;
  in.omega_set = 0.5;
  in.setting_phase = true;
  ControlOutput out{};
  std::size_t i = 0;
  double z = 0.0;
  for (auto _ : state) {
    in.t += params.cycle;
    in.z_robot = z;
    in.f_mea = (z > -0.001 ? k * (z + 0.001) : 0.0) + noise[i++ & 1023];
    in.omega_cur = in.t > 2.0 ? 0.5 : 0.25 * in.t;
    in.setting_phase = in.t < 2.0;
    const ControlStatus s = controller.step(in, out);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(out);
    z = out.x_f;       // robot follows the correction
    if (in.t > 8.0) {  // restart the transient now and then
      controller.reset();
      in.t = 0.0;
      z = 0.0;
    }
  }
}

BENCHMARK_CAPTURE(BM_ControlStep, Ac, ControllerType::kAc);
BENCHMARK_CAPTURE(BM_ControlStep, Aac, ControllerType::kAac);

}  // namespace
