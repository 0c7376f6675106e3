#include "terraforce/control/force_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "terraforce/core/error.hpp"

namespace terraforce::control {

namespace {

std::string sub_prefix(std::string_view prefix, std::string_view name) {
  if (prefix.empty()) return std::string(name);
  return std::string(prefix) + "." + std::string(name);
}

const ControllerParams& validated(const ControllerParams& p) {
  if (auto v = check(p)) throw ConfigError(v->key, v->message);
  return p;
}

StiffnessEstimatorParams estimator_params(const ControllerParams& p) {
  StiffnessEstimatorParams e;
  e.kind = p.aac.estimator;
  e.c0 = p.aac.c0;
  e.lambda = p.aac.lambda;
  e.surface_threshold = p.surface_threshold;
  return e;
}

// Beyond this magnitude an input is a corrupted sample, not a measurement (a sensor saturates
// orders of magnitude lower); rejecting it keeps every intermediate far from overflow.
constexpr double kInputLimit = 1.0e12;

bool usable(double v) noexcept { return std::abs(v) <= kInputLimit; }  // false for NaN too

bool valid(const ControlInput& in) noexcept {
  return usable(in.t) && usable(in.f_mea) && usable(in.f_des) && usable(in.z_robot) &&
         usable(in.omega_cur) && usable(in.omega_set);
}

}  // namespace

std::optional<Violation> check(const ControllerParams& p, std::string_view prefix) {
  Validator v(prefix);
  const std::string aac_key = sub_prefix(prefix, "type");
  v.require(p.type == ControllerType::kAc || p.type == ControllerType::kAac, "type",
            static_cast<double>(p.type), "must be ac or aac")
      .integer_range("order", p.order, 0, 2)
      .require(p.type != ControllerType::kAac || p.order == 0, "order", p.order,
               "must be 0 for " + aac_key + " = aac")
      .positive("A0", p.A0)
      .non_negative("A1", p.A1)
      .non_negative("A2", p.A2)
      .positive("derivative_tau", p.derivative_tau)
      .positive("max_step", p.max_step)
      .positive("max_correction", p.max_correction)
      .positive("f_abort", p.f_abort)
      .positive("cycle", p.cycle)
      .non_negative("lowpass_hz", p.lowpass_hz)
      .positive("surface_threshold", p.surface_threshold)
      .less("surface_threshold", p.surface_threshold, "f_abort", p.f_abort)
      .merge(check(p.aac, sub_prefix(prefix, "aac")));
  return v.violation();
}

ForceController::ForceController(const ControllerParams& params)
    : params_(validated(params)),
      estimator_(estimator_params(params)),
      lowpass_alpha_(params.lowpass_hz > 0.0
                         ? -std::expm1(-2.0 * std::numbers::pi * params.lowpass_hz * params.cycle)
                         : 1.0),
      deriv_a_(params.derivative_tau / (params.derivative_tau + params.cycle)),
      deriv_b_(1.0 / (params.derivative_tau + params.cycle)) {
  reset();
}

void ForceController::reset() noexcept {
  estimator_.reset();
  x_f_ = 0.0;
  integrator_ = 0.0;
  f_filtered_ = 0.0;
  prev_error_ = 0.0;
  derivative_ = 0.0;
  started_ = false;
  aborted_ = false;
  last_ = ControlOutput{};
  last_.A_gain = params_.A0;
  last_.c_est = estimator_.c_est();
}

ControlStatus ForceController::step(const ControlInput& in, ControlOutput& out) noexcept {
  if (!valid(in)) {
    out = last_;
    out.dx = 0.0;  // the last x_f is held
    return ControlStatus::kInvalidInput;
  }
  const ControllerParams& p = params_;

  // Force low-pass (first order, exact discretisation); starts at the first sample, no ramp.
  f_filtered_ = started_ ? f_filtered_ + lowpass_alpha_ * (in.f_mea - f_filtered_) : in.f_mea;
  const double e = in.f_des - f_filtered_;
  // Filtered derivative (backward Euler of s / (tau s + 1)); no kick on the first sample.
  derivative_ = started_ ? deriv_a_ * derivative_ + deriv_b_ * (e - prev_error_) : 0.0;
  prev_error_ = e;
  started_ = true;

  // The raw measurement drives the estimate (a low-pass lag would bias it).
  const double c_est = estimator_.update(in.f_mea, in.z_robot, in.setting_phase);
  GainFactors g;  // AC: neutral factors
  if (p.type == ControllerType::kAac) {
    g = aac_gain(e, in.f_des, in.omega_cur, in.omega_set, c_est, p.aac);
  }
  const double a_gain = g.k_gain * p.A0;

  ControlStatus status = ControlStatus::kOk;
  const double x_prev = x_f_;
  double x = x_prev;
  if (aborted_ || in.f_mea > p.f_abort) {
    // Never push further into the soil: retract while there is contact, then hold.
    aborted_ = true;
    status = ControlStatus::kAborted;
    if (f_filtered_ >= p.surface_threshold) x = x_prev - p.max_step;
    x = std::max(x, -p.max_correction);
  } else {
    const double integral_step = p.cycle * a_gain * e;  // [m]
    const double integrator_candidate = integrator_ + integral_step;
    double x_raw = integrator_candidate;
    if (p.order >= 1) x_raw += p.A1 * e;
    if (p.order >= 2) x_raw += p.A2 * derivative_;
    const double dx_raw = x_raw - x_prev;
    const double dx = std::clamp(dx_raw, -p.max_step, p.max_step);
    if (dx != dx_raw) status = ControlStatus::kStepLimited;
    x = x_prev + dx;
    if (std::abs(x) > p.max_correction) {
      x = std::clamp(x, -p.max_correction, p.max_correction);
      status = ControlStatus::kRangeLimited;
    }

    if (p.order == 0) {
      integrator_ = x;  // the integrator is x_f itself: it holds the clipped value
    } else {
      // Anti-windup: while clipped, the integral part follows the integration only up to the
      // clipped output (never beyond it, never pushed back below its last value), so it
      // neither winds up nor slows a rate-limited approach.
      const double clipped = x_raw - x;  // > 0: the output wanted more than allowed
      double next = integrator_candidate;
      if (clipped > 0.0) next = std::min(next, std::max(integrator_, x));
      if (clipped < 0.0) next = std::max(next, std::min(integrator_, x));
      integrator_ = next;
      integrator_ = std::clamp(integrator_, -p.max_correction, p.max_correction);
    }
  }
  x_f_ = x;

  out.x_f = x;
  out.dx = x - x_prev;
  out.error = e;
  out.f_filtered = f_filtered_;
  out.A_gain = a_gain;
  out.k_NFE = g.k_nfe;
  out.k_WMC = g.k_wmc;
  out.k_NST = g.k_nst;
  out.c_est = c_est;
  out.surface_found = estimator_.surface_found();
  last_ = out;
  return status;
}

}  // namespace terraforce::control
