#include "telenano/physics/capillary.hpp"

#include <cmath>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::physics {

CapillarySpherePlane::CapillarySpherePlane(const CapillaryParameters& params) : p_(params) {
  require_positive("radius", p_.radius);
  // RH = 1 would be a bulk-water meniscus of infinite radius, RH = 0 no water.
  require_open_interval("relative_humidity", p_.relative_humidity, 0.0, 1.0);
  if (!(p_.contact_angle >= 0.0 && p_.contact_angle < 0.5 * kPi))
    throw InvalidParameter("contact_angle", p_.contact_angle, "must lie in [0, pi/2) rad (a wetting meniscus)");
  require_positive("surface_tension", p_.surface_tension);
  require_positive("molar_volume", p_.molar_volume);
  require_positive("temperature", p_.temperature);
  kelvin_radius_ =
      p_.surface_tension * p_.molar_volume / (kGasConstant * p_.temperature * std::log(p_.relative_humidity));
  max_gap_ = 2.0 * std::fabs(kelvin_radius_) * std::cos(p_.contact_angle);
}

double CapillarySpherePlane::force(double gap) const noexcept {
  if (std::isnan(gap) || gap >= max_gap_) return 0.0;
  const double d = gap > 0.0 ? gap : 0.0;
  const double x2 = 2.0 * p_.radius * (max_gap_ - d);
  const double x = std::sqrt(x2);
  const double laplace = -kPi * x2 * p_.surface_tension / std::fabs(kelvin_radius_);
  const double tension = -2.0 * kPi * x * p_.surface_tension * std::sin(p_.contact_angle + x / p_.radius);
  return laplace + tension;
}

}  // namespace telenano::physics
