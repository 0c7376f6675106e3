#pragma once
//! @file
//! The wheel-soil plant under a prescribed motion (`terraforce indent`, and the identification's
//! forward model): the plant steps at most `dt` apart, with depth, wheel speed and travel speed
//! interpolated linearly between the given samples; one result per sample.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "terraforce/model/wheel_soil.hpp"

namespace terraforce::model {

/// Samples of a prescribed motion. `omega` and `v` are either empty (0) or as long as `t`.
struct PrescribedMotion {
  std::vector<double> t;      //!< [s], strictly increasing
  std::vector<double> z;      //!< depth of the wheel's lowest point below z_g0 [m], down positive
  std::vector<double> omega;  //!< wheel angular speed [rad/s] (optional)
  std::vector<double> v;      //!< horizontal speed [m/s] (optional)
};

/// The number of plant steps run_prescribed() takes for `motion` at `dt`, and the sample that
/// ends the longest interval, so callers can refuse a motion that would run for ages.
struct SubstepCount {
  double total = 0.0;       //!< plant steps in all
  std::size_t widest = 0;   //!< index of the sample ending the longest interval
};

inline SubstepCount count_substeps(const PrescribedMotion& motion, double dt) {
  SubstepCount c;
  double widest = 0.0;
  for (std::size_t i = 1; i < motion.t.size(); ++i) {
    const double steps = std::max(1.0, std::ceil((motion.t[i] - motion.t[i - 1]) / dt - 1e-9));
    c.total += steps;
    if (steps > widest) {
      widest = steps;
      c.widest = i;
    }
  }
  return c;
}

/// Upper bound on the plant steps of one prescribed-motion run (about 10 s of computing).
inline constexpr double kMaxPrescribedSubsteps = 1e8;

/// Runs `plant` from a virgin state along `motion`, calling `sink(i, output, state)` at every
/// sample i. Between samples the interval is cut into ceil(dt_i / dt) equal sub-steps.
/// Returns kNonFinite (and stops) on numerical blow-up.
template <typename T, typename Sink>
PlantStatus run_prescribed(const BasicWheelSoil<T>& plant, const PrescribedMotion& motion,
                           double dt, Sink&& sink) {
  typename BasicWheelSoil<T>::State state;
  typename BasicWheelSoil<T>::Output out;
  const std::size_t n = motion.t.size();
  auto omega = [&](std::size_t i) { return motion.omega.empty() ? 0.0 : motion.omega[i]; };
  auto speed = [&](std::size_t i) { return motion.v.empty() ? 0.0 : motion.v[i]; };
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0) {
      // The first sample: the soil takes the initial depth instantly (no creep time).
      if (plant.step(state, {motion.z[0], omega(0), speed(0)}, 0.0, out) != PlantStatus::kOk)
        return PlantStatus::kNonFinite;
    } else {
      const double span = motion.t[i] - motion.t[i - 1];
      const auto steps = static_cast<long>(std::ceil(span / dt - 1e-9));
      const long m = steps < 1 ? 1 : steps;
      const double h = span / static_cast<double>(m);
      for (long k = 1; k <= m; ++k) {
        const double a = static_cast<double>(k) / static_cast<double>(m);
        const WheelSoilInput in{motion.z[i - 1] + a * (motion.z[i] - motion.z[i - 1]),
                                omega(i - 1) + a * (omega(i) - omega(i - 1)),
                                speed(i - 1) + a * (speed(i) - speed(i - 1))};
        if (plant.step(state, in, h, out) != PlantStatus::kOk) return PlantStatus::kNonFinite;
      }
    }
    sink(i, out, state);
  }
  return PlantStatus::kOk;
}

}  // namespace terraforce::model
