#include "terraforce/io/results.hpp"

#include <fmt/format.h>

#include <cmath>

#include "terraforce/core/error.hpp"

namespace terraforce::io {

const char* const kTimeseriesHeader =
    "t,phase,z_tcp,z_w,F,F_mea,f_des,error,x_f,A_gain,k_NFE,k_WMC,k_NST,c_est,omega,v,p,q,e";

const char* phase_name(sim::Phase phase) {
  switch (phase) {
    case sim::Phase::kSetting:
      return "setting";
    case sim::Phase::kDrive:
      return "drive";
    case sim::Phase::kStop:
      return "stop";
  }
  return "?";
}

std::string timeseries_csv(const std::vector<sim::TimeseriesRow>& rows) {
  std::string out = kTimeseriesHeader;
  out += '\n';
  out.reserve(rows.size() * 240);
  for (const auto& r : rows) {
    const double v[] = {r.z_tcp, r.z_w,    r.F,     r.F_mea, r.f_des, r.error,
                        r.x_f,   r.A_gain, r.k_NFE, r.k_WMC, r.k_NST, r.c_est,
                        r.omega, r.v,      r.p,     r.q,     r.e};
    for (double x : v)
      if (!std::isfinite(x))
        throw NumericalError(fmt::format("non-finite value in the time series at t = {} s", r.t));
    fmt::format_to(std::back_inserter(out), "{},{}", r.t, phase_name(r.phase));
    for (double x : v) fmt::format_to(std::back_inserter(out), ",{}", x);
    out += '\n';
  }
  return out;
}

namespace {
nlohmann::json opt(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json to_json(const sim::PhaseMetrics& m) {
  return {{"rms_error_N", m.rms_error_N},
          {"max_abs_error_N", m.max_abs_error_N},
          {"mean_error_N", m.mean_error_N},
          {"within_5pct_fraction", m.within_5pct_fraction},
          {"settling_time_s", opt(m.settling_time_s)},
          {"overshoot_N", opt(m.overshoot_N)},
          {"impact_speed_mps", opt(m.impact_speed_mps)},
          {"final_sinkage_m", opt(m.final_sinkage_m)},
          {"max_force_N", m.max_force_N}};
}

nlohmann::json metrics_json(const sim::ExperimentMetrics& m, const std::string& controller,
                            const std::string& scenario) {
  nlohmann::json j;
  j["controller"] = controller;
  j["scenario"] = scenario;
  j["phases"] = {
      {"setting", to_json(m.setting)}, {"drive", to_json(m.drive)}, {"stop", to_json(m.stop)}};
  j["overall"] = to_json(m.overall);
  j["aborted"] = m.aborted;
  return j;
}

}  // namespace terraforce::io
