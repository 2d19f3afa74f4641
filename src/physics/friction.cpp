#include "telenano/physics/friction.hpp"

#include <cmath>

#include "telenano/core/constants.hpp"

namespace telenano::physics {

double amontons_friction(double mu, double normal_load, double adhesion_force) noexcept {
  const double load = normal_load + adhesion_force;
  if (!(load > 0.0) || !(mu > 0.0)) return 0.0;  // NaN fails both tests
  return mu * load;
}

double shear_strength_friction(double shear_strength, double contact_radius) noexcept {
  if (!(contact_radius > 0.0) || !(shear_strength > 0.0)) return 0.0;
  return shear_strength * kPi * contact_radius * contact_radius;
}

void friction_vector(double magnitude, double vx, double vy, double stick_speed, double& fx, double& fy) noexcept {
  const double speed = std::hypot(vx, vy);
  if (!(speed > stick_speed) || !std::isfinite(speed) || !std::isfinite(magnitude)) {
    fx = 0.0;
    fy = 0.0;
    return;
  }
  fx = -magnitude * vx / speed;
  fy = -magnitude * vy / speed;
}

}  // namespace telenano::physics
