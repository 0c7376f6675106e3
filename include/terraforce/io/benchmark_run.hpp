#pragma once
//! @file
//! One benchmark experiment of a scenario, and AC-vs-AAC comparisons: the work behind
//! `terraforce run` and `terraforce compare`, kept out of the CLI so tests and sweeps use it.

#include <filesystem>
#include <string>
#include <vector>

#include "terraforce/io/scenario.hpp"
#include "terraforce/sim/metrics.hpp"

namespace terraforce::io {

struct RunResult {
  std::string scenario;
  std::string controller;  //!< "ac" | "aac"
  std::vector<sim::TimeseriesRow> rows;
  sim::ExperimentMetrics metrics;
};

/// Simulates `scenario` (its controller.type decides AC/AAC). Throws NumericalError.
RunResult run_benchmark(const Scenario& scenario);

/// `scenario` with controller.type set.
Scenario with_controller(Scenario scenario, control::ControllerType type);

const char* controller_name(control::ControllerType type);

/// Writes DIR/timeseries.csv, DIR/metrics.json, DIR/scenario.yaml (what ran), each atomically;
/// all content is formatted (and checked finite) before the first file is written.
void write_run(const RunResult& run, const Scenario& scenario, const std::filesystem::path& dir);

/// The comparison table printed by `compare` (and `make demo`).
std::string comparison_table(const std::vector<std::pair<RunResult, RunResult>>& pairs);

}  // namespace terraforce::io
