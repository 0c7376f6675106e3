#include "terraforce/core/validation.hpp"

#include <charconv>
#include <cmath>

#include "terraforce/core/error.hpp"

namespace terraforce {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc{} ? std::string(buf, end) : std::string("?");
}

Validator::Validator(std::string_view prefix) : prefix_(prefix) {}

std::string Validator::full_key(std::string_view key) const {
  if (prefix_.empty()) return std::string(key);
  return prefix_ + "." + std::string(key);
}

void Validator::fail(std::string_view key, std::string value_text, std::string_view constraint) {
  if (violation_) return;
  std::string k = full_key(key);
  violation_ = Violation{k, k + " = " + value_text + ": " + std::string(constraint)};
}

Validator& Validator::require(bool ok, std::string_view key, double value,
                              std::string_view constraint) {
  if (!ok) fail(key, format_number(value), constraint);
  return *this;
}

Validator& Validator::finite(std::string_view key, double value) {
  return require(std::isfinite(value), key, value, "must be finite");
}

Validator& Validator::positive(std::string_view key, double value) {
  return require(std::isfinite(value) && value > 0, key, value, "must be > 0");
}

Validator& Validator::non_negative(std::string_view key, double value) {
  return require(std::isfinite(value) && value >= 0, key, value, "must be >= 0");
}

Validator& Validator::in_range(std::string_view key, double value, double lo, double hi) {
  return require(std::isfinite(value) && value >= lo && value <= hi, key, value,
                 "must be in [" + format_number(lo) + ", " + format_number(hi) + "]");
}

Validator& Validator::in_open_closed(std::string_view key, double value, double lo, double hi) {
  return require(std::isfinite(value) && value > lo && value <= hi, key, value,
                 "must be in (" + format_number(lo) + ", " + format_number(hi) + "]");
}

Validator& Validator::less(std::string_view key_a, double a, std::string_view key_b, double b) {
  return require(a < b, key_a, a, "must be < " + full_key(key_b) + " = " + format_number(b));
}

Validator& Validator::integer_range(std::string_view key, long value, long lo, long hi) {
  if (value < lo || value > hi)
    fail(key, std::to_string(value),
         "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return *this;
}

Validator& Validator::merge(const std::optional<Violation>& other) {
  if (!violation_ && other) violation_ = other;
  return *this;
}

bool Validator::is_valid(std::string* error) const {
  if (violation_ && error != nullptr) *error = violation_->message;
  return ok();
}

void Validator::throw_if_invalid() const {
  if (violation_) throw ConfigError(violation_->key, violation_->message);
}

}  // namespace terraforce
