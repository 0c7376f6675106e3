#pragma once
//! @file
//! The gain schedule of the Adaptive Admittance Control (AAC, MODEL.md 6, paper eqs. 17-23 and
//! 25): the three characteristic lines NFE, WMC and NST as pure functions, and their parameters.
//! Everything here is real-time safe (noexcept, no allocation).

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

#include "terraforce/core/validation.hpp"

namespace terraforce::control {

/// How the soil stiffness `c_est` is estimated (MODEL.md 6).
enum class StiffnessEstimator {
  kSecant,      //!< paper eq. 24: `F_mea = c_est * (r_wh - r_sur)` (default)
  kIncremental  //!< tangent stiffness from increments `dF = c_est * dz` [extension]
};

/// AAC parameters (scenario keys `controller.aac.<name>`). The defaults are the project's
/// tuning; change them here only.
struct AacParams {
  // NFE (eqs. 18-19): thresholds on f_NFE = |e| / f_des [-] and the gains there [-].
  double g0 = 0.05;  //!< acceptable threshold: k_NFE = v0 for f_NFE <= g0
  double g1 = 0.5;   //!< unacceptable threshold: k_NFE = v1 for f_NFE >= g1
  double v0 = 2.5;   //!< lower limit of k_NFE [-]
  double v1 = 3.5;   //!< upper limit of k_NFE [-]
  // WMC (eqs. 20-21).
  double vm = 1.0;  //!< WMC gain: k_WMC = vm * min(|omega_cur / omega_set|, 1) [-]
  // NST (eqs. 22-23): thresholds on c_NST = c_est / c0 [-] and the saturation values [-].
  double gs = 0.32;      //!< soft soil threshold, in (0, 1)
  double vs = 3.5;       //!< k_NST for c_NST <= gs (soft soil: raise the gain)
  double gh = 8.0;       //!< hard soil threshold, > 1
  double vh = 0.285;     //!< k_NST for c_NST >= gh (hard soil: lower the gain)
  double c0 = 1.2e4;     //!< default (nominal) stiffness [N/m]; c_est before any estimate
  double lambda = 0.99;  //!< RLS forgetting factor, (0, 1]; memory ~ 1/(1 - lambda) updates
  StiffnessEstimator estimator = StiffnessEstimator::kSecant;
};

/// Validates AacParams; keys are `<prefix>.<name>` (e.g. `controller.aac.g0`).
[[nodiscard]] std::optional<Violation> check(const AacParams& params,
                                             std::string_view prefix = "controller.aac");

/// The three correction factors and their combination (eq. 25).
struct GainFactors {
  double k_nfe = 1.0;   //!< NFE correction factor [-]
  double k_wmc = 0.0;   //!< WMC correction factor [-]
  double k_nst = 1.0;   //!< NST correction factor [-]
  double k_gain = 1.0;  //!< (k_nfe + k_wmc) * k_nst [-]
};

/// Normalized force error f_NFE = |e| / |f_des| (eq. 18). A zero setpoint makes any non-zero
/// error "unacceptable" (+inf) and a zero error acceptable (0), instead of dividing by zero.
[[nodiscard]] inline double normalized_force_error(double error, double f_des) noexcept {
  const double num = std::abs(error);
  const double den = std::abs(f_des);
  if (den > 0.0) return num / den;
  return num > 0.0 ? HUGE_VAL : 0.0;
}

/// NFE characteristic line (eq. 19, Fig. 7): v0 up to g0, square-root transition to v1 at g1,
/// v1 beyond. Continuous; requires g0 < g1.
[[nodiscard]] inline double nfe_gain(double f_nfe, const AacParams& p) noexcept {
  if (!(f_nfe > p.g0)) return p.v0;  // also catches NaN (never produced by the controller)
  if (f_nfe >= p.g1) return p.v1;
  return p.v0 + (p.v1 - p.v0) * std::sqrt((f_nfe - p.g0) / (p.g1 - p.g0));
}

/// WMC ratio r_WMC = |omega_cur / omega_set| (eq. 20); 0 when omega_set = 0 (no rotation planned).
[[nodiscard]] inline double wmc_ratio(double omega_cur, double omega_set) noexcept {
  if (omega_set == 0.0) return 0.0;
  return std::abs(omega_cur / omega_set);
}

/// WMC characteristic line (eq. 21): vm * r for r < 1, vm for r >= 1.
[[nodiscard]] inline double wmc_gain(double r_wmc, const AacParams& p) noexcept {
  return p.vm * std::clamp(r_wmc, 0.0, 1.0);
}

/// NST characteristic line (eq. 23, Fig. 8) of c_NST = c_est / c0: vs up to gs, linear to 1 at
/// c_NST = 1, linear to vh at gh, vh beyond. Continuous; requires 0 < gs < 1 < gh.
[[nodiscard]] inline double nst_gain(double c_nst, const AacParams& p) noexcept {
  if (!(c_nst > p.gs)) return p.vs;
  if (c_nst >= p.gh) return p.vh;
  if (c_nst <= 1.0) return p.vs + (1.0 - p.vs) * (c_nst - p.gs) / (1.0 - p.gs);
  return 1.0 + (p.vh - 1.0) * (c_nst - 1.0) / (p.gh - 1.0);
}

/// All three factors and k_gain = (k_NFE + k_WMC) * k_NST (eq. 25) for one cycle.
[[nodiscard]] inline GainFactors aac_gain(double error, double f_des, double omega_cur,
                                          double omega_set, double c_est,
                                          const AacParams& p) noexcept {
  GainFactors g;
  g.k_nfe = nfe_gain(normalized_force_error(error, f_des), p);
  g.k_wmc = wmc_gain(wmc_ratio(omega_cur, omega_set), p);
  g.k_nst = nst_gain(c_est / p.c0, p);
  g.k_gain = (g.k_nfe + g.k_wmc) * g.k_nst;
  return g;
}

}  // namespace terraforce::control
