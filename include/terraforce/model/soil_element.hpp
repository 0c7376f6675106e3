#pragma once
//! @file
//! Elasto-plastic soil element with depth hardening, elastic unloading and creep
//! (paper II-A; MODEL.md section 1, [reconstructed]).
//!
//! Templated on the scalar type `T` so that the identification can differentiate through it
//! with Ceres Jets. Every function here is branch-wise smooth in the parameters.

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "terraforce/core/validation.hpp"

namespace terraforce::model {

/// Soil element parameters (SI). Defaults: a medium-dense planetary soil simulant, see
/// scenarios/ for the argued loose/compacted/hard sets.
template <typename T>
struct BasicSoilParams {
  T c1 = T(1.0e8);        //!< elastic stiffness [Pa/m] (unloading slope)
  T c20 = T(2.0e6);       //!< plastic stiffness at the surface [Pa/m]
  T c2p = T(1.5e7);       //!< plastic stiffness growth with depth (depth hardening) [Pa/m^2]
  T d = T(2.0e9);         //!< creep damping coefficient [Pa s/m] (d/c1 = 20 s)
  T sigma_damp = T(0.0);  //!< creep threshold stress [Pa]
  double z_g0 = 0.0;      //!< undisturbed soil surface height [m], z down positive
};
using SoilParams = BasicSoilParams<double>;

/// Checks the constraints of MODEL.md 1 (`c1 > 0, c20 >= 0, c2p >= 0, d > 0, sigma_damp >= 0`).
[[nodiscard]] std::optional<Violation> check(const SoilParams& params,
                                             std::string_view prefix = "soil");

/// Permanent deformations of the soil under the wheel [m], all >= 0.
template <typename T>
struct BasicSoilState {
  T p = T(0.0);  //!< plastic deformation
  T q = T(0.0);  //!< creep deformation
  T e = T(0.0);  //!< excavation (slip sinkage extension, else 0)

  /// d_tot = p + q + e: the current surface under the wheel lies at z_g0 + d_tot.
  [[nodiscard]] T permanent() const { return p + q + e; }
};
using SoilState = BasicSoilState<double>;

/// The soil element: plastic projection (closed form), implicit creep, stress.
template <typename T>
class BasicSoilElement {
 public:
  using Params = BasicSoilParams<T>;
  using State = BasicSoilState<T>;

  explicit BasicSoilElement(const Params& params) : params_(params) {}

  [[nodiscard]] const Params& params() const noexcept { return params_; }

  /// Yield stress at permanent deformation d: sigma_y(d) = c20*d + c2p*d^2 [Pa].
  [[nodiscard]] T yield_stress(const T& d) const { return (params_.c20 + params_.c2p * d) * d; }

  /// Elastic stress for depth D below z_g0: c1 * max(D - d_tot, 0) [Pa] (no tension).
  [[nodiscard]] T stress(const State& s, const T& depth) const {
    const T w = depth - s.permanent();
    return w > T(0.0) ? params_.c1 * w : T(0.0);
  }

  /// Permanent deformation on the virgin curve at depth D: the positive root of
  /// c2p d^2 + (c20 + c1) d - c1 D = 0, written as 2 c1 D / (b + sqrt(b^2 + 4 c2p c1 D))
  /// with b = c20 + c1, which has no cancellation for any c2p >= 0 (and is exact at c2p = 0).
  [[nodiscard]] T virgin_permanent(const T& depth) const {
    using std::sqrt;
    const T b = params_.c20 + params_.c1;
    const T cd = params_.c1 * depth;
    return T(2.0) * cd / (b + sqrt(b * b + T(4.0) * params_.c2p * cd));
  }

  /// Plastic projection: if the elastic stress exceeds the yield stress, raise p until
  /// c1 (D - d_tot) = sigma_y(d_tot). Returns true when the soil yielded.
  bool project(State& s, const T& depth) const {
    const T d_tot = s.permanent();
    if (params_.c1 * (depth - d_tot) > yield_stress(d_tot)) {
      s.p += virgin_permanent(depth) - d_tot;
      return true;
    }
    return false;
  }

  /// Creep over dt at fixed depth D: dq/dt = (sigma - sigma_damp)/d with sigma = c1 (D - d_tot)
  /// depending on q. Over a step at fixed D this linear ODE has the exact solution
  /// sigma - sigma_damp ~ exp(-c1 t / d); using it is the limit of an implicit scheme: stable
  /// (and exact at held depth) for any dt, relaxing at most to sigma_damp, never past it.
  void creep(State& s, const T& depth, double dt) const {
    using std::expm1;
    const T excess = params_.c1 * (depth - s.permanent()) - params_.sigma_damp;
    if (excess > T(0.0)) {
      s.q += excess / params_.c1 * -expm1(-params_.c1 * T(dt) / params_.d);
    }
  }

  /// One step at depth D (metres below z_g0) of length dt [s]: plastic projection, creep,
  /// stress. The motion extensions (travel refresh, excavation) act on `s` before this call.
  /// Returns sigma [Pa].
  T step(State& s, const T& depth, double dt) const {
    project(s, depth);
    creep(s, depth, dt);
    return stress(s, depth);
  }

 private:
  Params params_;
};
using SoilElement = BasicSoilElement<double>;

}  // namespace terraforce::model
