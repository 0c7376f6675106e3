#pragma once
//! @file
//! Scenario files (YAML, INTERFACE.md): every key has a default, a file names only what it
//! changes; `--set KEY=VALUE` overrides by dotted path. Unknown keys, wrong types and values out
//! of range are errors naming file, line and key, e.g.
//! `scenario.yaml:4: soil.c1 = -5: must be > 0`.

#include <filesystem>
#include <string>
#include <vector>

#include "terraforce/sim/experiment.hpp"

namespace terraforce::io {

/// Everything one experiment needs (sections soil, wheel, motion -> plant; robot; sensor;
/// controller; experiment), with a name.
struct Scenario : sim::ExperimentConfig {
  std::string name;  //!< `name:` key, else the file's stem
  std::string description;
};

/// Loads `path` over the defaults, applies `overrides` ("key=value") in order, validates.
/// Throws ConfigError with "FILE:LINE: message" (or "--set KEY=VALUE: message").
Scenario load_scenario(const std::filesystem::path& path,
                       const std::vector<std::string>& overrides = {});

/// The defaults with `overrides` applied (no file), validated.
Scenario default_scenario(const std::vector<std::string>& overrides = {});

/// Every key as `key: value` YAML, fully expanded (what actually ran).
std::string to_yaml(const Scenario& scenario);

/// All dotted keys a scenario understands.
std::vector<std::string> scenario_keys();

/// Validates all sections; throws ConfigError(key, message) on the first violation.
void validate(const Scenario& scenario);

}  // namespace terraforce::io
