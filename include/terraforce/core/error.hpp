#pragma once
//! @file
//! Error types thrown at configuration time (never from a real-time step).

#include <stdexcept>
#include <string>

namespace terraforce {

/// A parameter or input violates a constraint. `key()` is the dotted parameter path
/// (e.g. `soil.c1`), empty when the problem is not tied to one key.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string key, const std::string& message)
      : std::runtime_error(message), key_(std::move(key)) {}
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}

  [[nodiscard]] const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

/// Numerical blow-up (NaN/inf) detected in results; they are reported, never written.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace terraforce
