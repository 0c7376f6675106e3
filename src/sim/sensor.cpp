#include "terraforce/sim/sensor.hpp"

#include "terraforce/core/error.hpp"

namespace terraforce::sim {

std::optional<Violation> check(const SensorParams& p, std::string_view prefix) {
  Validator v(prefix);
  v.non_negative("noise_std", p.noise_std).finite("bias", p.bias);
  return v.violation();
}

ForceSensor::ForceSensor(const SensorParams& params) : params_(params), rng_(params.seed) {
  if (auto v = check(params)) throw ConfigError(v->key, v->message);
}

}  // namespace terraforce::sim
