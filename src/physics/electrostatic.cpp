#include "telenano/physics/electrostatic.hpp"

#include <cmath>

#include "telenano/core/constants.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::physics {

ElectrostaticSpherePlane::ElectrostaticSpherePlane(const ElectrostaticParameters& params) : p_(params) {
  require_positive("radius", p_.radius);
  require_finite("voltage", p_.voltage);
  require_finite("contact_potential", p_.contact_potential);
  require_positive("relative_permittivity", p_.relative_permittivity);
  require_positive("min_gap", p_.min_gap);
}

double ElectrostaticSpherePlane::force(double gap) const noexcept {
  if (std::isnan(gap)) return 0.0;
  const double d = gap > p_.min_gap ? gap : p_.min_gap;
  const double u = p_.voltage - p_.contact_potential;
  return -kPi * kVacuumPermittivity * p_.relative_permittivity * p_.radius * p_.radius * u * u / (d * (d + p_.radius));
}

}  // namespace telenano::physics
