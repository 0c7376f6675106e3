#include "terraforce/sim/experiment_params.hpp"

namespace terraforce::sim {

std::optional<Violation> check(const ExperimentParams& p, std::string_view prefix) {
  Validator v(prefix);
  v.positive("f_des", p.f_des)
      .non_negative("h0", p.h0)
      .positive("t_set", p.t_set)
      .non_negative("t_ramp", p.t_ramp)
      .non_negative("t_drive", p.t_drive)
      .non_negative("t_hold", p.t_hold)
      .finite("omega_set", p.omega_set)
      .in_range("slip", p.slip, -1.0, 1.0)
      .in_range("dt", p.dt, 1e-6, 0.1)
      .require(p.duration() / p.dt <= 1e9, "dt", p.dt, "too small for the experiment's duration");
  return v.violation();
}

}  // namespace terraforce::sim
