// One soil + contact step of the lumped wheel-soil model (the plant's inner loop).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "terraforce/model/wheel_soil.hpp"

namespace {

using terraforce::model::WheelSoil;

void run_steps(benchmark::State& bench, const terraforce::model::WheelSoilParams& p) {
  const WheelSoil plant(p);
  WheelSoil::State s;
  terraforce::model::WheelSoilOutput out;
  // A loading/unloading oscillation with growing depth that crosses the yield, elastic and
  // creep branches; precomputed so the benchmark times the step, not std::sin.
  std::vector<double> depths(4096);
  for (std::size_t i = 0; i < depths.size(); ++i)
    depths[i] = 0.02 + 0.004 * std::sin(6.283185307179586 * static_cast<double>(i) / 1024.0) +
                1e-6 * static_cast<double>(i);
  std::size_t i = 0;
  for (auto _ : bench) {
    (void)plant.step(s, {depths[i], 0.4, 0.04}, 1e-3, out);
    i = (i + 1) & 4095;
    benchmark::DoNotOptimize(out.force);
  }
  bench.SetItemsProcessed(bench.iterations());
}

void BM_SoilContactStep_PaperModel(benchmark::State& bench) {
  run_steps(bench, terraforce::model::WheelSoilParams{});
}
BENCHMARK(BM_SoilContactStep_PaperModel);

void BM_SoilContactStep_AllExtensions(benchmark::State& bench) {
  terraforce::model::WheelSoilParams p;
  p.motion.travel_refresh = true;
  p.motion.slip_sinkage_k = 0.05;
  run_steps(bench, p);
}
BENCHMARK(BM_SoilContactStep_AllExtensions);

}  // namespace
