#include "telenano/objects/pushing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace telenano::objects {
namespace {

constexpr double kPushInf = std::numeric_limits<double>::infinity();
// Israelachvili's "universal" cut-off distance D0 [m] (3rd ed., Sec. 13.6).
constexpr double kCutoffD0 = 0.165e-9;

}  // namespace

std::string_view mode_name(PushMode mode) noexcept {
  switch (mode) {
    case PushMode::kStuck: return "stuck";
    case PushMode::kSliding: return "sliding";
    case PushMode::kRolling: return "rolling";
    case PushMode::kSpinning: return "spinning";
    case PushMode::kRotating: return "rotating";
    case PushMode::kBending: return "bending";
    case PushMode::kBroken: return "broken";
  }
  return "unknown";
}

double dmt_pull_off(double work_of_adhesion, double reduced_radius_m) noexcept {
  return 2.0 * std::numbers::pi * work_of_adhesion * reduced_radius_m;
}

double reduced_radius(double r1, double r2) noexcept {
  if (std::isinf(r2)) return r1;
  if (std::isinf(r1)) return r2;
  return r1 * r2 / (r1 + r2);
}

double substrate_load(double weight, double adhesion, double push_down) noexcept {
  return std::max(0.0, weight + adhesion + push_down);
}

double dmt_contact_radius(double radius, double load, double reduced_modulus) noexcept {
  const double K = 4.0 / 3.0 * reduced_modulus;
  return std::cbrt(radius * std::max(0.0, load) / K);
}

double slide_threshold(double friction, double load) noexcept { return friction * load; }

double roll_threshold(double rolling_distance, double load, double push_height, double tip_friction, double tip_load,
                      double particle_radius) noexcept {
  if (!(push_height > 0.0)) return kPushInf;
  return (rolling_distance * load + tip_friction * tip_load * particle_radius) / push_height;
}

double spin_threshold(double friction, double load, double contact_radius, double arm) noexcept {
  const double e = std::abs(arm);
  if (!(e > 0.0)) return kPushInf;
  return 3.0 * std::numbers::pi / 16.0 * friction * load * contact_radius / e;
}

PushMode lowest_sphere_mode(const SphereThresholds& t) noexcept {
  // Ties go to the simpler motion: slide, then roll, then spin.
  if (t.slide <= t.roll && t.slide <= t.spin) return PushMode::kSliding;
  if (t.roll <= t.spin) return PushMode::kRolling;
  return PushMode::kSpinning;
}

double lowest_sphere_threshold(const SphereThresholds& t) noexcept { return std::min({t.slide, t.roll, t.spin}); }

double rod_rotation_threshold(double friction_per_length, double length, double arm) noexcept {
  const double e = std::abs(arm);
  return friction_per_length * (std::sqrt(length * length + 4.0 * e * e) - 2.0 * e);
}

double rod_pivot(double friction_per_length, double push) noexcept { return -push / (2.0 * friction_per_length); }

double tube_second_moment(double outer_radius, double inner_radius) noexcept {
  const double ro2 = outer_radius * outer_radius, ri2 = inner_radius * inner_radius;
  return std::numbers::pi * (ro2 * ro2 - ri2 * ri2) / 4.0;
}

double rod_peak_strain(double push, double length, double outer_radius, double youngs_modulus,
                       double second_moment) noexcept {
  return push * length * outer_radius / (8.0 * youngs_modulus * second_moment);
}

double rod_push_peak_moment(double push, double length, double arm) noexcept {
  const double half = 0.5 * length;
  const double e = std::min(std::abs(arm), half);
  // The rotation threshold per unit friction, P_thr / f = 2 |c| (A.2).
  const double span = std::sqrt(length * length + 4.0 * e * e) - 2.0 * e;
  if (!(span > 0.0)) return 0.0;
  const double q0 = push / span;
  // From the free end x = -L/2: V = q0 (x + L/2), M = q0 (x + L/2)^2 / 2 up
  // to the pivot, x = -L/2 + s; past it V = q0 (2 s - (x + L/2)), zero at
  // x + L/2 = 2 s, where M = q0 s^2. Under the push and beyond, only the
  // -q0 on [e, L/2] acts from the other free end: M(e) = -q0 (L/2 - e)^2 / 2.
  const double s = half - 0.5 * span;
  const double tail = half - e;
  return q0 * std::max(s * s, 0.5 * tail * tail);
}

double rod_push_peak_strain(double push, double length, double arm, double outer_radius, double youngs_modulus,
                            double second_moment) noexcept {
  return rod_push_peak_moment(push, length, arm) * outer_radius / (youngs_modulus * second_moment);
}

double cylinder_adhesion_per_length(double hamaker, double radius) noexcept {
  return hamaker * std::sqrt(radius) / (8.0 * std::numbers::sqrt2 * std::pow(kCutoffD0, 2.5));
}

}  // namespace telenano::objects
