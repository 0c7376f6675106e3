#pragma once
//! @file
//! Parameter validation in the style of Ceres' `Options::IsValid(std::string*)`:
//! each Params struct checks itself once, at configuration, and reports the first violation
//! as `key = value: constraint` (e.g. `soil.c1 = -5: must be > 0`).

#include <optional>
#include <string>
#include <string_view>

namespace terraforce {

/// The first violated constraint of a parameter set.
struct Violation {
  std::string key;      //!< dotted parameter path, e.g. `soil.c1`
  std::string message;  //!< full message, e.g. `soil.c1 = -5: must be > 0`
};

/// Collects the first violation; later checks are skipped once one has failed.
class Validator {
 public:
  /// @param prefix prepended to every key with a dot (e.g. "soil"), may be empty.
  explicit Validator(std::string_view prefix = {});

  Validator& positive(std::string_view key, double value);      //!< value > 0, finite
  Validator& non_negative(std::string_view key, double value);  //!< value >= 0, finite
  Validator& finite(std::string_view key, double value);        //!< finite
  Validator& in_range(std::string_view key, double value, double lo, double hi);  //!< lo<=v<=hi
  Validator& in_open_closed(std::string_view key, double value, double lo,
                            double hi);  //!< lo<v<=hi
  Validator& less(std::string_view key_a, double a, std::string_view key_b, double b);  //!< a < b
  Validator& integer_range(std::string_view key, long value, long lo, long hi);
  /// Generic check: `ok` or fail with `key = value: constraint`.
  Validator& require(bool ok, std::string_view key, double value, std::string_view constraint);
  /// Merge a sub-validator's result (first violation wins).
  Validator& merge(const std::optional<Violation>& other);

  [[nodiscard]] bool ok() const noexcept { return !violation_.has_value(); }
  [[nodiscard]] const std::optional<Violation>& violation() const noexcept { return violation_; }

  /// Ceres-style: returns ok(); writes the message into `*error` when not ok.
  bool is_valid(std::string* error) const;
  /// Throws ConfigError(key, message) when not ok.
  void throw_if_invalid() const;

 private:
  void fail(std::string_view key, std::string value_text, std::string_view constraint);
  [[nodiscard]] std::string full_key(std::string_view key) const;

  std::string prefix_;
  std::optional<Violation> violation_;
};

/// Shortest round-trip text of a double (as the user would have written it).
std::string format_number(double value);

}  // namespace terraforce
