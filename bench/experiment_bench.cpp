// One whole benchmark experiment (35 s of testbench time: 35,000 plant steps, 8,750 RSI
// cycles), with the time series kept in memory as `run` does; reports the real-time factor.
#include <benchmark/benchmark.h>

#include "terraforce/io/scenario.hpp"
#include "terraforce/sim/experiment.hpp"

namespace {

void run(benchmark::State& bench, const char* file, terraforce::control::ControllerType type) {
  terraforce::io::Scenario sc =
      terraforce::io::load_scenario(std::string(TERRAFORCE_SOURCE_DIR) + "/scenarios/benchmark/" + file);
  sc.controller.type = type;
  for (auto _ : bench) {
    auto rows = terraforce::sim::run_experiment(sc);
    benchmark::DoNotOptimize(rows.data());
  }
  // simulated seconds per wall-clock second
  bench.counters["realtime_factor"] = benchmark::Counter(
      sc.experiment.duration() * static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

void BM_Experiment_Compacted_AC(benchmark::State& s) {
  run(s, "compacted.yaml", terraforce::control::ControllerType::kAc);
}
void BM_Experiment_Compacted_AAC(benchmark::State& s) {
  run(s, "compacted.yaml", terraforce::control::ControllerType::kAac);
}
void BM_Experiment_LooseHighSlip_AAC(benchmark::State& s) {
  run(s, "loose_high_slip.yaml", terraforce::control::ControllerType::kAac);
}
BENCHMARK(BM_Experiment_Compacted_AC)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Experiment_Compacted_AAC)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Experiment_LooseHighSlip_AAC)->Unit(benchmark::kMillisecond);

}  // namespace
