#pragma once
//! @file
//! Result files of INTERFACE.md: timeseries.csv, metrics.json, comparison.json.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "terraforce/sim/experiment.hpp"
#include "terraforce/sim/metrics.hpp"

namespace terraforce::io {

/// The header line of timeseries.csv (without newline).
extern const char* const kTimeseriesHeader;

/// timeseries.csv content: one row per controller cycle, shortest round-trip numbers (the
/// same run gives the same bytes). Throws NumericalError if any value is not finite.
std::string timeseries_csv(const std::vector<sim::TimeseriesRow>& rows);

/// One phase's figures (`null` where a figure does not apply).
nlohmann::json to_json(const sim::PhaseMetrics& m);

/// metrics.json: {"controller", "scenario", "phases": {setting, drive, stop}, "overall"}.
nlohmann::json metrics_json(const sim::ExperimentMetrics& m, const std::string& controller,
                            const std::string& scenario);

/// Phase name as written in timeseries.csv and metrics.json.
const char* phase_name(sim::Phase phase);

}  // namespace terraforce::io
