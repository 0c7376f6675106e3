#pragma once
//! @file
//! Soil parameter identification (paper II-C, issue 4): fits the soil element's c1, c20, c2p and
//! d to a measured loading/unloading experiment by nonlinear least squares on the force residual,
//! with Ceres, differentiating through the templated forward model (automatic differentiation).
//!
//! Shaped like Ceres' own API:
//! @code
//!   fit::SoilFitProblem problem(data, scenario.plant);   // validates the data
//!   fit::SoilFitOptions options;                         // defaults; options.IsValid(&why)
//!   options.max_step = scenario.experiment.dt;
//!   fit::SoilFitSummary summary;
//!   fit::Solve(options, problem, &summary);
//!   std::cout << summary.BriefReport() << "\n";
//! @endcode
//!
//! The parameters are fitted as logarithms (positivity, and the four span 1e4..1e11 in SI), with
//! the bounds of the options on them; sigma_damp, z_g0, the wheel and the motion switches are
//! fixed (taken from the plant parameters given to the problem).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "terraforce/model/prescribed_motion.hpp"
#include "terraforce/model/wheel_soil.hpp"

namespace terraforce::fit {

/// A measured press-in experiment: one sample per row of `t,z,F`.
struct PressInData {
  std::vector<double> t;   //!< time [s], strictly increasing
  std::vector<double> z;   //!< depth of the wheel's lowest point below the measured surface [m]
  std::vector<double> F;   //!< measured vertical force [N], up positive
  std::string source;      //!< where the data came from (file name), for messages; may be empty
  std::vector<int> lines;  //!< file line of each sample (1-based) for messages; may be empty
};

/// The four fitted soil parameters (SI).
struct SoilFitParams {
  double c1 = 0.0;   //!< elastic stiffness [Pa/m]
  double c20 = 0.0;  //!< plastic stiffness at the surface [Pa/m]
  double c2p = 0.0;  //!< depth hardening [Pa/m^2]
  double d = 0.0;    //!< creep damping [Pa s/m]

  static constexpr int kCount = 4;
  /// Names in the order of to_array(): "c1", "c20", "c2p", "d".
  static const std::array<const char*, kCount>& names();
  [[nodiscard]] std::array<double, kCount> to_array() const { return {c1, c20, c2p, d}; }
  static SoilFitParams from_array(const std::array<double, kCount>& a) {
    return {a[0], a[1], a[2], a[3]};
  }
};

/// Solver settings. Every field has a default; check with IsValid() (Solve() does).
struct SoilFitOptions {
  int max_num_iterations = 200;        //!< per start
  double function_tolerance = 1e-10;   //!< Ceres: relative cost change at convergence
  double gradient_tolerance = 1e-12;   //!< Ceres: max-norm of the projected gradient
  double parameter_tolerance = 1e-10;  //!< Ceres: relative step size
  /// Starts of the local optimisation: the guess from the data with the creep time constant
  /// d/c1 spread log-uniformly over [1e-2, 1e2] s (1 start: the guess alone). Best cost wins.
  int num_starts = 5;
  /// Largest sub-step of the forward model [s] (the scenario's experiment.dt).
  double max_step = 1.0e-3;
  SoilFitParams lower_bound{1.0e3, 1.0, 1.0, 1.0e2};          //!< box on the parameters
  SoilFitParams upper_bound{1.0e12, 1.0e11, 1.0e13, 1.0e14};  //!< box on the parameters
  /// Start here instead of the guess from the data (then creep spread around its d/c1).
  std::optional<SoilFitParams> initial_guess;
  /// A hold: in contact, depth within max(1 um, 0.5 % of the deepest depth) for this long [s].
  double hold_min_duration = 0.5;
  /// Warn that a parameter is not identifiable when its standard error exceeds this fraction of
  /// its value (or its covariance cannot be computed).
  double max_relative_std_error = 0.5;
  bool minimizer_progress_to_stdout = false;  //!< Ceres' per-iteration log

  /// Ceres style: true when valid, else writes the first violation into `*error`.
  bool IsValid(std::string* error) const;
};

/// The data, checked, and the fixed parts of the model. Immutable once built.
class SoilFitProblem {
 public:
  /// Validates `data` (equal lengths, finite, strictly increasing t, more samples than
  /// parameters, some in contact) and `plant` (its soil gives sigma_damp and z_g0; c1..d are
  /// ignored). Throws ConfigError naming the problem and the sample's file line (or index).
  SoilFitProblem(PressInData data, const model::WheelSoilParams& plant);

  [[nodiscard]] const PressInData& data() const noexcept { return data_; }
  [[nodiscard]] const model::WheelSoilParams& plant() const noexcept { return plant_; }
  /// The model's depth D = z - z_g0 of each sample [m].
  [[nodiscard]] const model::PrescribedMotion& motion() const noexcept { return motion_; }
  [[nodiscard]] std::size_t size() const noexcept { return data_.t.size(); }

  /// Initial guess from the data: c20, c2p from the loading envelope (stress over depth), c1
  /// from the unloading slopes (else 20 x the loading stiffness), d = c1 x 1 s.
  [[nodiscard]] SoilFitParams initial_guess() const;
  /// Does the depth go back by more than the tolerance while in contact?
  [[nodiscard]] bool has_unloading() const;
  /// Is there a hold (depth within tolerance while in contact) of at least `min_duration` [s]?
  [[nodiscard]] bool has_hold(double min_duration) const;

  /// Forward model: the force at every sample with the soil parameters `p` [N].
  /// Throws NumericalError on a non-finite force.
  [[nodiscard]] std::vector<double> predict(const SoilFitParams& p, double max_step) const;
  /// The plant parameters with `p` inserted.
  [[nodiscard]] model::WheelSoilParams with(const SoilFitParams& p) const;

 private:
  [[nodiscard]] double depth_tolerance() const;

  PressInData data_;
  model::WheelSoilParams plant_;
  model::PrescribedMotion motion_;
  double max_depth_ = 0.0;  // [m]
};

/// What Solve() did.
struct SoilFitSummary {
  SoilFitParams initial;  //!< the start that won
  SoilFitParams params;   //!< the fit
  /// Standard errors from the covariance at the optimum, scaled by the residual variance [SI];
  /// NaN when the covariance could not be computed (rank deficient Jacobian).
  SoilFitParams std_error;
  bool covariance_ok = false;
  double rms_residual_N = 0.0;          //!< sqrt(mean((F_model - F)^2)) at the fit [N]
  double initial_rms_residual_N = 0.0;  //!< the same at the winning start [N]
  double max_abs_residual_N = 0.0;      //!< [N]
  std::string termination;              //!< Ceres' termination type, e.g. "CONVERGENCE"
  std::string message;                  //!< Ceres' message of the winning start
  int iterations = 0;                   //!< iterations of the winning start
  int total_iterations = 0;             //!< over all starts
  int num_starts = 0;
  int best_start = -1;
  int num_samples = 0;
  double total_time_s = 0.0;  //!< wall time of Solve() [s]
  bool has_unloading = false;
  bool has_hold = false;
  bool success = false;               //!< a start converged (or hit the iteration limit) usably
  std::vector<std::string> warnings;  //!< identifiability and bound warnings
  std::vector<double> fitted_force;   //!< model force at every sample at the fit [N]

  /// One paragraph: parameters +- standard errors, RMS residual, termination, warnings.
  [[nodiscard]] std::string BriefReport() const;
  [[nodiscard]] bool IsSolutionUsable() const { return success; }
};

/// Fits the problem. Throws ConfigError when the options are invalid; never throws for a fit
/// that failed to converge (see summary->success, termination).
void Solve(const SoilFitOptions& options, const SoilFitProblem& problem, SoilFitSummary* summary);

}  // namespace terraforce::fit
