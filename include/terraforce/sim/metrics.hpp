#pragma once
//! @file
//! Figures of merit of the benchmark experiment (MODEL.md section 7), per phase and overall.
//! Errors are of the true soil force (the simulation knows it; the measured force adds the
//! sensor noise on top): e = f_des - F.

#include <optional>
#include <vector>

#include "terraforce/sim/experiment.hpp"

namespace terraforce::sim {

struct PhaseMetrics {
  double rms_error_N = 0.0;
  double max_abs_error_N = 0.0;
  double mean_error_N = 0.0;
  double within_5pct_fraction = 0.0;  //!< fraction of cycles with |e| <= 5 % f_des
  /// Time from the phase start after which |e| stays within 5 % to the phase's end; null if
  /// the error is outside the band at the end.
  std::optional<double> settling_time_s;
  std::optional<double> overshoot_N;       //!< setting phase: max(F) - f_des, at least 0
  std::optional<double> impact_speed_mps;  //!< wheel speed at first contact (setting phase)
  std::optional<double> final_sinkage_m;   //!< z_w - z_g0 at the phase's end
  double max_force_N = 0.0;                //!< largest true force (abort safety)
};

struct ExperimentMetrics {
  PhaseMetrics setting, drive, stop, overall;
  bool aborted = false;  //!< the controller hit f_abort
};

/// Computes the figures of merit from a run's rows. `z_g0` is the undisturbed surface.
ExperimentMetrics compute_metrics(const std::vector<TimeseriesRow>& rows, double z_g0,
                                  bool aborted);

}  // namespace terraforce::sim
