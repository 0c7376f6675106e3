#include "terraforce/sim/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace terraforce::sim {

namespace {

// Metrics over rows [begin, end) of one phase (or all).
PhaseMetrics phase_metrics(const std::vector<TimeseriesRow>& rows, std::size_t begin,
                           std::size_t end, double z_g0, bool with_setting_figures) {
  PhaseMetrics m;
  if (begin >= end) return m;
  double sum = 0.0, sum2 = 0.0;
  std::size_t within = 0;
  std::optional<std::size_t> last_outside;
  for (std::size_t i = begin; i < end; ++i) {
    const TimeseriesRow& r = rows[i];
    const double e = r.error;
    sum += e;
    sum2 += e * e;
    m.max_abs_error_N = std::max(m.max_abs_error_N, std::abs(e));
    m.max_force_N = std::max(m.max_force_N, r.F);
    if (std::abs(e) <= 0.05 * r.f_des) {
      ++within;
    } else {
      last_outside = i;
    }
  }
  const auto n = static_cast<double>(end - begin);
  m.mean_error_N = sum / n;
  m.rms_error_N = std::sqrt(sum2 / n);
  m.within_5pct_fraction = static_cast<double>(within) / n;
  const double t0 = rows[begin].t;
  if (!last_outside) {
    m.settling_time_s = 0.0;
  } else if (*last_outside + 1 < end) {
    m.settling_time_s = rows[*last_outside + 1].t - t0;
  }
  m.final_sinkage_m = rows[end - 1].z_w - z_g0;
  if (with_setting_figures) {
    m.overshoot_N = std::max(0.0, m.max_force_N - rows[begin].f_des);
    for (std::size_t i = begin; i < end; ++i) {
      if (rows[i].F > 0.0) {
        // The row holds the state at the cycle's start; contact began during the cycle before.
        m.impact_speed_mps = std::abs(rows[i].v_tcp);
        break;
      }
    }
  }
  return m;
}

}  // namespace

ExperimentMetrics compute_metrics(const std::vector<TimeseriesRow>& rows, double z_g0,
                                  bool aborted) {
  ExperimentMetrics out;
  out.aborted = aborted;
  auto bounds = [&](Phase p) {
    std::size_t b = 0;
    while (b < rows.size() && rows[b].phase != p) ++b;
    std::size_t e = b;
    while (e < rows.size() && rows[e].phase == p) ++e;
    return std::pair{b, e};
  };
  const auto [sb, se] = bounds(Phase::kSetting);
  const auto [db, de] = bounds(Phase::kDrive);
  const auto [pb, pe] = bounds(Phase::kStop);
  out.setting = phase_metrics(rows, sb, se, z_g0, true);
  out.drive = phase_metrics(rows, db, de, z_g0, false);
  out.stop = phase_metrics(rows, pb, pe, z_g0, false);
  out.overall = phase_metrics(rows, 0, rows.size(), z_g0, false);
  // Overshoot and impact are setting-phase figures (MODEL.md 7); overall reports the same.
  out.overall.overshoot_N = out.setting.overshoot_N;
  out.overall.impact_speed_mps = out.setting.impact_speed_mps;
  return out;
}

}  // namespace terraforce::sim
