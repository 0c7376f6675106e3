#include "terraforce/model/wheel_soil.hpp"

namespace terraforce::model {

std::optional<Violation> check(const MotionParams& p, std::string_view prefix) {
  Validator v(prefix);
  v.positive("l_min", p.l_min).non_negative("slip_sinkage_k", p.slip_sinkage_k);
  return v.violation();
}

std::optional<Violation> check(const WheelSoilParams& p) {
  Validator v;
  v.merge(check(p.soil)).merge(check(p.wheel)).merge(check(p.motion));
  return v.violation();
}

}  // namespace terraforce::model
