#include "terraforce/control/gain_schedule.hpp"

namespace terraforce::control {

std::optional<Violation> check(const AacParams& p, std::string_view prefix) {
  Validator v(prefix);
  v.non_negative("g0", p.g0)
      .finite("g1", p.g1)
      .less("g0", p.g0, "g1", p.g1)
      .non_negative("v0", p.v0)
      .positive("v1", p.v1)  // a zero gain for large errors would never correct them
      .non_negative("vm", p.vm)
      .require(std::isfinite(p.gs) && p.gs > 0.0 && p.gs < 1.0, "gs", p.gs, "must be in (0, 1)")
      .positive("vs", p.vs)
      .require(std::isfinite(p.gh) && p.gh > 1.0, "gh", p.gh, "must be > 1")
      .positive("vh", p.vh)
      .positive("c0", p.c0)
      .in_open_closed("lambda", p.lambda, 0.0, 1.0)
      .require(p.estimator == StiffnessEstimator::kSecant ||
                   p.estimator == StiffnessEstimator::kIncremental,
               "estimator", static_cast<double>(p.estimator), "must be secant or incremental");
  return v.violation();
}

}  // namespace terraforce::control
