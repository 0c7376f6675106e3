#pragma once
//! @file
//! Online soil stiffness estimate for the AAC's NST subsystem (MODEL.md 6, paper eq. 24):
//! surface detection at the first force above a threshold in the setting phase, then scalar
//! recursive least squares (RLS) with exponential forgetting. Uses only what a real testbench
//! measures (force, robot position). Real-time safe: noexcept, no allocation.

#include <optional>
#include <string_view>

#include "terraforce/control/gain_schedule.hpp"
#include "terraforce/core/validation.hpp"

namespace terraforce::control {

/// Scalar RLS for `y = theta * phi + noise` with forgetting factor lambda in (0, 1].
/// P is bounded by its initial value p0 so that it cannot wind up without excitation.
class ScalarRls {
 public:
  /// @param theta0 initial estimate; @param p0 initial covariance (per unit noise variance,
  /// units 1/phi^2), > 0; @param lambda forgetting factor in (0, 1].
  ScalarRls(double theta0, double p0, double lambda) noexcept
      : theta_(theta0), p_(p0), p0_(p0), lambda_(lambda) {}

  /// One measurement; returns the new estimate.
  double update(double phi, double y) noexcept {
    const double denom = lambda_ + p_ * phi * phi;
    const double gain = p_ * phi / denom;
    theta_ += gain * (y - phi * theta_);
    p_ = p_ / denom;  // = (p - gain * phi * p) / lambda, always > 0
    if (p_ > p0_) p_ = p0_;
    return theta_;
  }

  /// Restarts from `theta0` with the initial covariance.
  void reset(double theta0) noexcept {
    theta_ = theta0;
    p_ = p0_;
  }
  /// Projects the estimate into [lo, hi] (used to keep a stiffness physical).
  void clamp(double lo, double hi) noexcept {
    if (theta_ < lo) theta_ = lo;
    if (theta_ > hi) theta_ = hi;
  }

  [[nodiscard]] double estimate() const noexcept { return theta_; }
  [[nodiscard]] double covariance() const noexcept { return p_; }

 private:
  double theta_;
  double p_;
  double p0_;
  double lambda_;
};

/// Parameters of the stiffness estimate. ForceController fills `kind`, `c0`, `lambda` from
/// AacParams and `surface_threshold` from ControllerParams; the rest are fixed internals.
struct StiffnessEstimatorParams {
  StiffnessEstimator kind = AacParams{}.estimator;
  double c0 = AacParams{}.c0;          //!< default stiffness [N/m], reported before an estimate
  double lambda = AacParams{}.lambda;  //!< RLS forgetting factor, (0, 1]
  double surface_threshold = 10.0;     //!< [N] first-contact force that fixes r_sur (paper: 10 N)
  /// Secant: below this deflection r_wh - r_sur [m] the regressor is too small to be
  /// informative, so c_est = c0 is reported and no update made. 50 um: a hard soil
  /// (2e6 N/m) carries 200 N at 0.1 mm, and its gain must be scheduled down from the start.
  double min_deflection = 0.05e-3;
  /// Incremental: increments are taken over a fixed interval of this many cycles (40 ms at
  /// 4 ms), not when a threshold is crossed: a threshold on the noisy dF (or on dz in a force
  /// loop) selects samples by their noise and biases the slope (-24 % seen on a hard soil).
  int increment_cycles = 10;
  /// Incremental: an interval with |dz| below this [m] carries no information beyond noise
  /// (1 um is 0.1 N on 1e5 N/m against 2.1 N differential noise) and is skipped.
  double dz_deadband = 1.0e-6;
  /// Initial RLS covariance [1/m^2]: 1e8 gives the first 0.1 mm increment (or the first
  /// 0.5 mm deflection, weight 25) about as much weight as the prior c0.
  double p0 = 1.0e8;
  double c_min_ratio = 1.0e-3;  //!< c_est >= c_min_ratio * c0 (guard against a bad estimate)
  double c_max_ratio = 1.0e3;   //!< c_est <= c_max_ratio * c0
};

/// Validates StiffnessEstimatorParams; keys are `<prefix>.<name>`.
[[nodiscard]] std::optional<Violation> check(const StiffnessEstimatorParams& params,
                                             std::string_view prefix = "stiffness");

/// Soil stiffness estimate from measured force and robot position.
///
/// kSecant (paper eq. 24): `F_mea = c_est * (r_wh - r_sur)`; `r_sur` = `r_wh` at the first sample
/// with `F_mea > surface_threshold` during the setting phase, kept until reset(). kIncremental:
/// `F_mea - F_a = c_est * (r_wh - r_a)` over intervals of `increment_cycles` cycles, skipped
/// when `|r_wh - r_a| < dz_deadband`, used only while in contact (force above the threshold) after
/// the surface was found. c_est is c0 until the first update and always in [c_min_ratio * c0,
/// c_max_ratio * c0].
class SoilStiffnessEstimator {
 public:
  /// Validates once; throws terraforce::ConfigError.
  explicit SoilStiffnessEstimator(const StiffnessEstimatorParams& params);

  /// One cycle: measured force [N, up positive], wheel position r_wh [m, down positive],
  /// whether the experiment is in its setting phase. Returns c_est [N/m].
  double update(double f_mea, double r_wh, bool setting_phase) noexcept;

  /// Back to the state before the first sample (surface unknown, c_est = c0).
  void reset() noexcept;

  [[nodiscard]] double c_est() const noexcept { return c_est_; }        //!< [N/m]
  [[nodiscard]] bool surface_found() const noexcept { return found_; }  //!< r_sur is fixed
  [[nodiscard]] double surface() const noexcept { return r_sur_; }      //!< r_sur [m] once found
  [[nodiscard]] const StiffnessEstimatorParams& params() const noexcept { return params_; }

 private:
  void bound() noexcept;

  StiffnessEstimatorParams params_;
  ScalarRls rls_;
  double c_min_;
  double c_max_;
  double c_est_;
  bool found_ = false;
  double r_sur_ = 0.0;
  bool anchor_valid_ = false;  // incremental: last used sample (r_a, F_a) is in contact
  int since_anchor_ = 0;       // cycles since the anchor
  double r_anchor_ = 0.0;
  double f_anchor_ = 0.0;
};

}  // namespace terraforce::control
