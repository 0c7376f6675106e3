#include "terraforce/fit/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "terraforce/core/error.hpp"
#include "terraforce/core/validation.hpp"

namespace terraforce::fit {
namespace {

/// Piecewise-linear depth over time, sampled at `rate` (the last breakpoint included).
model::PrescribedMotion sample(const std::vector<std::pair<double, double>>& knots, double rate) {
  model::PrescribedMotion m;
  const double end = knots.back().first;
  const auto n = static_cast<std::size_t>(std::floor(end * rate + 1e-9));
  std::size_t k = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / rate;
    while (k + 2 < knots.size() && knots[k + 1].first <= t) ++k;
    const auto [ta, za] = knots[k];
    const auto [tb, zb] = knots[k + 1];
    const double a = tb > ta ? std::clamp((t - ta) / (tb - ta), 0.0, 1.0) : 1.0;
    m.t.push_back(t);
    m.z.push_back(za + a * (zb - za));
  }
  if (m.t.back() < end - 1e-9 / rate) {
    m.t.push_back(end);
    m.z.push_back(knots.back().second);
  }
  return m;
}

}  // namespace

bool LoadingTrajectoryOptions::IsValid(std::string* error) const {
  Validator v("trajectory");
  v.integer_range("cycles", cycles, 1, 1000)
      .positive("max_depth", max_depth)
      .non_negative("start_height", start_height)
      .positive("load_speed", load_speed)
      .positive("unload_speed", unload_speed)
      .finite("unload_depth", unload_depth)
      .in_open_closed("unload_fraction", unload_fraction, 0.0, 1.0)
      .non_negative("hold", hold)
      .positive("rate", rate);
  return v.is_valid(error);
}

model::PrescribedMotion make_loading_trajectory(const LoadingTrajectoryOptions& o,
                                                const model::WheelSoilParams& plant) {
  std::string error;
  if (!o.IsValid(&error)) throw ConfigError(error);
  const model::WheelSoil soil(plant);  // validates the plant
  const double max_step = std::min(1.0e-3, 1.0 / o.rate);
  std::vector<std::pair<double, double>> knots{{0.0, -o.start_height}};
  auto go_to = [&](double depth, double speed) {
    const auto [t, z] = knots.back();
    knots.emplace_back(t + std::abs(depth - z) / speed, depth);
  };
  auto hold = [&] {
    if (o.hold > 0.0) knots.emplace_back(knots.back().first + o.hold, knots.back().second);
  };
  go_to(0.0, o.load_speed);
  for (int k = 1; k <= o.cycles; ++k) {
    const double depth = o.max_depth * k / o.cycles;
    go_to(depth, o.load_speed);
    hold();
    double unload = o.unload_depth;
    if (unload <= 0.0) {
      // The elastic deflection D - d_tot the soil shows at the end of this hold.
      double permanent = 0.0;
      const auto status =
          model::run_prescribed(soil, sample(knots, o.rate), max_step,
                                [&](std::size_t, const model::WheelSoilOutput&,
                                    const model::SoilState& s) { permanent = s.permanent(); });
      if (status != model::PlantStatus::kOk)
        throw NumericalError("trajectory: the model produced a non-finite force");
      unload = o.unload_fraction * std::max(depth - permanent, 0.0);
    }
    go_to(std::max(depth - unload, 0.0), o.unload_speed);
    hold();
  }
  return sample(knots, o.rate);
}

}  // namespace terraforce::fit
