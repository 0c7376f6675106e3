#pragma once
//! @file
//! The lumped wheel-soil plant: soil element + contact model + wheel motion effects
//! (MODEL.md sections 1-3). One `step()` per plant time step; real-time safe.

#include <cmath>
#include <optional>
#include <string_view>
#include <type_traits>

#include "terraforce/core/error.hpp"
#include "terraforce/model/contact.hpp"
#include "terraforce/model/soil_element.hpp"
#include "terraforce/model/wheel.hpp"

namespace terraforce::model {

/// Switches and parameters of the wheel motion effects (MODEL.md 3, [extension]); all off by
/// default gives the pure paper model. Grousers are switched in WheelParams.
struct MotionParams {
  bool travel_refresh = false;  //!< replace soil under the patch with virgin soil when driving
  double l_min = 1.0e-3;        //!< lower bound of the refresh length [m]
  double slip_sinkage_k = 0.0;  //!< k_s [-], excavation per slip distance (0 = off)
};

[[nodiscard]] std::optional<Violation> check(const MotionParams& params,
                                             std::string_view prefix = "motion");

/// Wheel motion seen by the soil in one step.
struct WheelSoilInput {
  double depth = 0.0;  //!< D: depth of the wheel's lowest point below z_g0 [m], down positive
  double omega = 0.0;  //!< wheel angular speed [rad/s]
  double v = 0.0;      //!< horizontal wheel speed over the soil [m/s]
};

template <typename T>
struct BasicWheelSoilOutput {
  T force = T(0.0);  //!< vertical soil reaction on the wheel [N], up positive
  T sigma = T(0.0);  //!< sigma_max [Pa]
  ContactGeometry geometry;
};

/// Result code of a plant step (never an exception in the loop).
enum class [[nodiscard]] PlantStatus{kOk, kNonFinite};

template <typename T>
struct BasicWheelSoilParams {
  BasicSoilParams<T> soil;
  WheelParams wheel;
  MotionParams motion;
};
using WheelSoilParams = BasicWheelSoilParams<double>;

[[nodiscard]] std::optional<Violation> check(const WheelSoilParams& params);

/// Soil element under a wheel, with the contact model and the motion effects.
template <typename T>
class BasicWheelSoil {
 public:
  using Params = BasicWheelSoilParams<T>;
  using State = BasicSoilState<T>;
  using Output = BasicWheelSoilOutput<T>;

  /// For `T = double` the parameters are validated here (throws ConfigError), once.
  explicit BasicWheelSoil(const Params& params) : params_(params), soil_(params.soil) {
    if constexpr (std::is_same_v<T, double>) {
      if (auto v = check(params)) throw ConfigError(v->key, v->message);
    }
  }

  [[nodiscard]] const Params& params() const noexcept { return params_; }
  [[nodiscard]] const BasicSoilElement<T>& soil() const noexcept { return soil_; }

  /// One plant step of length dt [s]. Order (MODEL.md 1): motion extensions, plastic
  /// projection, creep, stress; then the closed-form contact force.
  PlantStatus step(State& s, const WheelSoilInput& in, double dt, Output& out) const noexcept {
    using std::exp;
    const WheelParams& w = params_.wheel;
    out.geometry = contact_geometry(in.depth, w.radius, w.width);
    const MotionParams& m = params_.motion;
    if (m.travel_refresh && in.v != 0.0) {
      // Fraction of the patch still holding the deformed soil after moving |v| dt.
      const double keep = exp(-std::abs(in.v) * dt / std::max(out.geometry.length, m.l_min));
      s.p *= keep;
      s.q *= keep;
      s.e *= keep;
    }
    if (m.slip_sinkage_k > 0.0 && T(in.depth) > s.permanent()) {
      // Only a wheel touching the current surface (z_g0 + d_tot) digs.
      s.e += T(m.slip_sinkage_k * std::abs(w.radius * in.omega - in.v) * dt);
    }
    const T depth(in.depth);
    out.sigma = soil_.step(s, depth, dt);
    out.force = contact_force(out.geometry, out.sigma);
    using std::isfinite;
    return isfinite(out.force) && isfinite(s.permanent()) ? PlantStatus::kOk
                                                          : PlantStatus::kNonFinite;
  }

 private:
  Params params_;
  BasicSoilElement<T> soil_;
};
using WheelSoil = BasicWheelSoil<double>;
using WheelSoilOutput = BasicWheelSoilOutput<double>;

}  // namespace terraforce::model
