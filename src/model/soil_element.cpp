#include "terraforce/model/soil_element.hpp"

namespace terraforce::model {

std::optional<Violation> check(const SoilParams& p, std::string_view prefix) {
  Validator v(prefix);
  v.positive("c1", p.c1)
      .non_negative("c20", p.c20)
      .non_negative("c2p", p.c2p)
      .positive("d", p.d)
      .non_negative("sigma_damp", p.sigma_damp)
      .finite("z_g0", p.z_g0);
  return v.violation();
}

}  // namespace terraforce::model
