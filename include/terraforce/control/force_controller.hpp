#pragma once
//! @file
//! The vertical force controller of the testbench (MODEL.md 6, paper III): admittance control
//! (AC) or adaptive admittance control (AAC), with correction limits, a force abort and an
//! optional force low-pass. It turns one RSI cycle's measurements into a position correction.
//!
//! It knows nothing of the soil model or the simulation: the same object runs against a real
//! robot, so step() is noexcept, allocates nothing and never logs.

#include <optional>
#include <string_view>

#include "terraforce/control/gain_schedule.hpp"
#include "terraforce/control/stiffness_estimator.hpp"
#include "terraforce/core/validation.hpp"

namespace terraforce::control {

/// Controller family (scenario key `controller.type`: `ac` | `aac`).
enum class ControllerType {
  kAc,  //!< admittance control, fixed gain (eqs. 15-16)
  kAac  //!< adaptive admittance control (eqs. 17-25)
};

/// Controller parameters (scenario keys `controller.<name>`; `cycle` comes from `robot.cycle`
/// and `lowpass_hz` from `sensor.lowpass_hz`). The defaults are the project's tuning; change
/// them here only.
struct ControllerParams {
  ControllerType type = ControllerType::kAc;
  /// Order of A(s) = A0 + A1 s + A2 s^2 on the force error: 0 = I (paper), 1 = PI, 2 = PID.
  /// AAC requires 0 (its gain schedule adapts the integral action only).
  int order = 0;
  double A0 = 2.0e-5;            //!< admittance [m/(N s)]: 1/(A0 k) = 0.5 s closed loop on 1e5 N/m
  double A1 = 0.0;               //!< proportional admittance [m/N] (order >= 1)
  double A2 = 0.0;               //!< derivative admittance [m s/N] (order 2)
  double derivative_tau = 0.02;  //!< time constant of the derivative's first-order filter [s]
  double max_step = 2.0e-4;      //!< max |x_f[k] - x_f[k-1]| [m] (0.05 m/s at 4 ms)
  double max_correction = 0.3;   //!< max |x_f| [m]
  double f_abort = 1000.0;       //!< measured force [N] above which the controller retracts
  double cycle = 0.004;          //!< T_s [s] (KUKA RSI: 4 or 12 ms)
  double lowpass_hz = 0.0;       //!< first-order force low-pass cut-off [Hz], 0 = off
  double surface_threshold = 10.0;  //!< [N] first contact (r_sur) and end of an abort retraction
  AacParams aac;
};

/// Validates ControllerParams (including `aac`); keys are `<prefix>.<name>`, e.g. message
/// `controller.A0 = -1: must be > 0`.
[[nodiscard]] std::optional<Violation> check(const ControllerParams& params,
                                             std::string_view prefix = "controller");

/// One RSI cycle's measurements (only what a real testbench measures).
struct ControlInput {
  double t = 0.0;              //!< time [s] (only checked for finiteness; the cycle is fixed)
  double f_mea = 0.0;          //!< measured vertical force [N], up positive
  double f_des = 0.0;          //!< force setpoint [N]
  double z_robot = 0.0;        //!< measured wheel-centre vertical position r_wh [m], down positive
  double omega_cur = 0.0;      //!< wheel angular speed (current setpoint) [rad/s]
  double omega_set = 0.0;      //!< steady-state angular speed setpoint [rad/s]
  bool setting_phase = false;  //!< surface detection happens only in the setting phase
};

/// One cycle's result. For AC the factors are neutral: k_NFE = 1, k_WMC = 0, k_NST = 1 and
/// A_gain = A0; the stiffness estimate runs for both types (informative for AC).
struct ControlOutput {
  double x_f = 0.0;            //!< position correction [m], positive lowers the wheel
  double dx = 0.0;             //!< x_f[k] - x_f[k-1] [m]
  double error = 0.0;          //!< e = f_des - F_filtered [N]
  double f_filtered = 0.0;     //!< low-passed measured force [N] (= f_mea when the filter is off)
  double A_gain = 0.0;         //!< integral admittance used this cycle [m/(N s)]
  double k_NFE = 1.0;          //!< NFE correction factor [-]
  double k_WMC = 0.0;          //!< WMC correction factor [-]
  double k_NST = 1.0;          //!< NST correction factor [-]
  double c_est = 0.0;          //!< estimated soil stiffness [N/m]
  bool surface_found = false;  //!< r_sur has been detected
};

/// Result of one step (never an exception in the loop). Precedence when several apply:
/// kInvalidInput > kAborted > kRangeLimited > kStepLimited > kOk.
enum class [[nodiscard]] ControlStatus{
    kOk,
    kStepLimited,   //!< |dx| was clipped to max_step
    kRangeLimited,  //!< |x_f| was clipped to max_correction
    kAborted,       //!< the force exceeded f_abort: retracting / holding until reset()
    kInvalidInput   //!< a non-finite (or |v| > 1e12) input: nothing updated, last x_f held
};

/// The force controller: AC or AAC (MODEL.md 6).
///
/// Per cycle: F = low-pass(f_mea); e = f_des - F. Order 0: x_f[k] = x_f[k-1] + T_s * A * e with
/// A = A0 (AC) or A_gain = (k_NFE + k_WMC) * k_NST * A0 (AAC). Orders 1/2:
/// x_f = A0 * sum(T_s e) + A1 e + A2 D, D the derivative of e through 1/(derivative_tau s + 1).
/// Then |dx| <= max_step and |x_f| <= max_correction; the integrator is not wound beyond the
/// clipped value (anti-windup). f_mea > f_abort latches the abort: every cycle x_f decreases by
/// max_step while F >= surface_threshold, else holds; only reset() clears it.
class ForceController {
 public:
  /// Validates once; throws terraforce::ConfigError naming the key.
  explicit ForceController(const ControllerParams& params);

  /// One RSI cycle. No allocation, no throw, no logging; `out` is always finite.
  ControlStatus step(const ControlInput& in, ControlOutput& out) noexcept;

  /// Back to the initial state (x_f = 0, filters empty, surface unknown, abort cleared).
  void reset() noexcept;

  [[nodiscard]] const ControllerParams& params() const noexcept { return params_; }
  [[nodiscard]] bool aborted() const noexcept { return aborted_; }
  [[nodiscard]] const SoilStiffnessEstimator& estimator() const noexcept { return estimator_; }

 private:
  ControllerParams params_;
  SoilStiffnessEstimator estimator_;
  double lowpass_alpha_;  // 1 - exp(-2 pi f_c T_s); 1 = filter off
  double deriv_a_;        // derivative filter: D[k] = deriv_a_ D[k-1] + deriv_b_ (e[k] - e[k-1])
  double deriv_b_;

  double x_f_ = 0.0;         // last correction [m]
  double integrator_ = 0.0;  // integral part of x_f [m] (= x_f for order 0)
  double f_filtered_ = 0.0;
  double prev_error_ = 0.0;
  double derivative_ = 0.0;  // filtered de/dt [N/s]
  bool started_ = false;     // first valid sample seen (filters initialised)
  bool aborted_ = false;
  ControlOutput last_;  // held on invalid input
};

}  // namespace terraforce::control
