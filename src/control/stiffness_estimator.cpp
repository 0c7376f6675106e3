#include "terraforce/control/stiffness_estimator.hpp"

#include <cmath>

#include "terraforce/core/error.hpp"

namespace terraforce::control {

std::optional<Violation> check(const StiffnessEstimatorParams& p, std::string_view prefix) {
  Validator v(prefix);
  v.require(p.kind == StiffnessEstimator::kSecant || p.kind == StiffnessEstimator::kIncremental,
            "kind", static_cast<double>(p.kind), "must be secant or incremental")
      .positive("c0", p.c0)
      .in_open_closed("lambda", p.lambda, 0.0, 1.0)
      .positive("surface_threshold", p.surface_threshold)
      .positive("min_deflection", p.min_deflection)
      .positive("dz_deadband", p.dz_deadband)
      .integer_range("increment_cycles", p.increment_cycles, 1, 1000000)
      .positive("p0", p.p0)
      .positive("c_min_ratio", p.c_min_ratio)
      .finite("c_max_ratio", p.c_max_ratio)
      .less("c_min_ratio", p.c_min_ratio, "c_max_ratio", p.c_max_ratio);
  return v.violation();
}

namespace {
const StiffnessEstimatorParams& validated(const StiffnessEstimatorParams& p) {
  if (auto v = check(p)) throw ConfigError(v->key, v->message);
  return p;
}
}  // namespace

SoilStiffnessEstimator::SoilStiffnessEstimator(const StiffnessEstimatorParams& params)
    : params_(validated(params)),
      rls_(params.c0, params.p0, params.lambda),
      c_min_(params.c_min_ratio * params.c0),
      c_max_(params.c_max_ratio * params.c0),
      c_est_(params.c0) {}

void SoilStiffnessEstimator::reset() noexcept {
  rls_.reset(params_.c0);
  c_est_ = params_.c0;
  found_ = false;
  r_sur_ = 0.0;
  anchor_valid_ = false;
  since_anchor_ = 0;
  r_anchor_ = 0.0;
  f_anchor_ = 0.0;
}

void SoilStiffnessEstimator::bound() noexcept {
  // A non-finite estimate can only come from non-finite input; start over from the prior.
  if (!std::isfinite(rls_.estimate())) rls_.reset(params_.c0);
  rls_.clamp(c_min_, c_max_);
}

double SoilStiffnessEstimator::update(double f_mea, double r_wh, bool setting_phase) noexcept {
  if (!std::isfinite(f_mea) || !std::isfinite(r_wh)) return c_est_;
  const bool contact = f_mea > params_.surface_threshold;
  if (!found_) {
    if (!(setting_phase && contact)) return c_est_;  // = c0 before the surface is known
    found_ = true;
    r_sur_ = r_wh;
  }
  if (params_.kind == StiffnessEstimator::kSecant) {
    const double deflection = r_wh - r_sur_;
    if (deflection < params_.min_deflection) {
      c_est_ = params_.c0;  // MODEL.md 6: c0 while r_wh - r_sur is small; the RLS state is kept
      return c_est_;
    }
    rls_.update(deflection, f_mea);
    bound();
    c_est_ = rls_.estimate();
    return c_est_;
  }
  // Incremental (tangent) estimate over fixed intervals of in-contact samples.
  if (!contact) {
    anchor_valid_ = false;  // out of contact dF = 0 says nothing about the soil
    return c_est_;
  }
  if (!anchor_valid_ || ++since_anchor_ >= params_.increment_cycles) {
    const double dz = r_wh - r_anchor_;
    const bool use = anchor_valid_ && std::abs(dz) >= params_.dz_deadband;
    if (use) {
      rls_.update(dz, f_mea - f_anchor_);
      bound();
      c_est_ = rls_.estimate();
    }
    anchor_valid_ = true;
    since_anchor_ = 0;
    r_anchor_ = r_wh;
    f_anchor_ = f_mea;
  }
  return c_est_;
}

}  // namespace terraforce::control
