#include "telenano/physics/contact_hertz_dmt_jkr.hpp"

#include <cmath>
#include <string>

#include "telenano/core/constants.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::physics {

double reduced_modulus(const ElasticBody& body1, const ElasticBody& body2, const char* name1, const char* name2) {
  const std::string n1(name1);
  const std::string n2(name2);
  const double e1 = require_positive(n1 + ".E", body1.youngs_modulus);
  const double v1 = require_open_interval(n1 + ".nu", body1.poisson, -1.0, 0.5);
  const double e2 = require_positive(n2 + ".E", body2.youngs_modulus);
  const double v2 = require_open_interval(n2 + ".nu", body2.poisson, -1.0, 0.5);
  return 1.0 / ((1.0 - v1 * v1) / e1 + (1.0 - v2 * v2) / e2);
}

AdhesiveUnits adhesive_units(double radius, double work_of_adhesion, double K) {
  require_positive("radius", radius);
  require_positive("work_of_adhesion", work_of_adhesion);
  require_positive("K", K);
  AdhesiveUnits u;
  u.radius = std::cbrt(kPi * work_of_adhesion * radius * radius / K);
  u.force = kPi * work_of_adhesion * radius;
  u.displacement = std::cbrt(kPi * kPi * work_of_adhesion * work_of_adhesion * radius / (K * K));
  return u;
}

double hertz_radius(double load, double radius, double K) noexcept {
  return load > 0.0 ? std::cbrt(radius * load / K) : 0.0;
}

double hertz_load(double indentation, double radius, double K) noexcept {
  return indentation > 0.0 ? K * std::sqrt(radius) * indentation * std::sqrt(indentation) : 0.0;
}

double dmt_contact_radius_bar(double load_bar) noexcept { return load_bar > -2.0 ? std::cbrt(load_bar + 2.0) : 0.0; }

double dmt_force_bar(double indentation_bar, double h0_bar) noexcept {
  if (indentation_bar >= 0.0) return indentation_bar * std::sqrt(indentation_bar) - 2.0;
  if (!(indentation_bar > -h0_bar)) return 0.0;  // also catches NaN: no force
  return -2.0 * (1.0 + indentation_bar / h0_bar);
}

double jkr_load_bar(double contact_radius_bar) noexcept {
  const double a3 = contact_radius_bar * contact_radius_bar * contact_radius_bar;
  return a3 - std::sqrt(6.0 * a3);
}

double jkr_indentation_bar(double contact_radius_bar) noexcept {
  return contact_radius_bar * contact_radius_bar - 2.0 / 3.0 * std::sqrt(6.0 * contact_radius_bar);
}

double jkr_contact_radius_bar(double load_bar) noexcept {
  const double disc = load_bar > -1.5 ? 6.0 + 4.0 * load_bar : 0.0;
  const double a32 = 0.5 * (std::sqrt(6.0) + std::sqrt(disc));
  return std::cbrt(a32 * a32);
}

}  // namespace telenano::physics
