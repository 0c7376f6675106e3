#include "terraforce/sim/robot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "terraforce/core/error.hpp"

namespace terraforce::sim {

std::optional<Violation> check(const RobotParams& p, std::string_view prefix) {
  Validator v(prefix);
  v.in_range("cycle", p.cycle, 1e-4, 1.0)
      .integer_range("delay_cycles", p.delay_cycles, 0, Robot::kMaxDelayCycles)
      .positive("f_n", p.f_n)
      .positive("zeta", p.zeta)
      .positive("v_max", p.v_max);
  return v.violation();
}

Robot::Robot(const RobotParams& params, double z0)
    : params_(params), omega_n_(2.0 * std::numbers::pi * params.f_n), state_{z0, 0.0} {
  if (auto v = check(params)) throw ConfigError(v->key, v->message);
  queue_.fill(z0);
  active_ = z0;
}

void Robot::command(double z_cmd) noexcept {
  // queue_ holds the last n_d + 1 commands; the oldest becomes active now.
  const int n = params_.delay_cycles + 1;
  queue_[static_cast<std::size_t>(head_)] = z_cmd;
  head_ = (head_ + 1) % n;
  active_ = queue_[static_cast<std::size_t>(head_)];
}

void Robot::step(double dt) noexcept {
  // z'' = w^2 (z_cmd - z) - 2 zeta w z', semi-implicit Euler (stable for w dt < 2).
  const double w = omega_n_;
  const double a = w * w * (active_ - state_.z) - 2.0 * params_.zeta * w * state_.v;
  state_.v = std::clamp(state_.v + a * dt, -params_.v_max, params_.v_max);
  state_.z += state_.v * dt;
}

}  // namespace terraforce::sim
