#include "telenano/deformation/fuzzy_rules.hpp"

#include <algorithm>
#include <cmath>

#include "telenano/surface/sampling.hpp"

namespace telenano::deformation {
namespace {

// Spread in projection of a dent of spread q [m] on a side where the scan
// rises by `rise` [m] over q: the arc of length q spans q / sqrt(1 + g^2).
double projected_spread(double q, double rise) noexcept {
  const double g = rise / q;
  return q / std::sqrt(1.0 + g * g);
}

}  // namespace

double membership(double v, double p, double q) noexcept {
  const double t = (v - p) / q;
  return std::exp(-t * t);
}

RuleSet make_rules(const surface::HeightMap& scan, const TipContact& contact, const RuleParams& params) noexcept {
  const double a = contact.contact_radius;
  const double q_model = (a > 0.0) ? params.spread_per_contact_radius * a : 0.0;
  const double q = std::max(q_model, params.min_spread);

  // One-sided slopes of the scan over one spread: a ridge or a step beside
  // the contact shortens the dent on that side only.
  const double x0 = contact.x0, y0 = contact.y0;
  const double z0 = surface::height_bilinear(scan, x0, y0);
  const double q_right = projected_spread(q, surface::height_bilinear(scan, x0 + q, y0) - z0);
  const double q_left = projected_spread(q, surface::height_bilinear(scan, x0 - q, y0) - z0);
  const double q_up = projected_spread(q, surface::height_bilinear(scan, x0, y0 + q) - z0);
  const double q_down = projected_spread(q, surface::height_bilinear(scan, x0, y0 - q) - z0);

  RuleSet set;
  set.x0 = x0;
  set.y0 = y0;
  const double qx[4] = {q_right, q_left, q_left, q_right};
  const double qy[4] = {q_up, q_up, q_down, q_down};
  for (int i = 0; i < 4; ++i) {
    QuadrantRule& r = set.rules[static_cast<std::size_t>(i)];
    r.px = x0;
    r.py = y0;
    r.qx = qx[i];
    r.qy = qy[i];
    r.a = 0.0;
    r.b = 0.0;
    // The plane passes through -d0 at the contact point whatever a and b are.
    r.c = -contact.depth - r.a * x0 - r.b * y0;
  }
  return set;
}

double rule_output(const RuleSet& set, double x, double y) noexcept {
  const QuadrantRule& r = set.rules[static_cast<std::size_t>(quadrant_of(set, x, y))];
  const double w = membership(x, r.px, r.qx) * membership(y, r.py, r.qy);
  return w * r.consequent(x, y);
}

void apply_rules_full(const surface::HeightMap& scan, const RuleSet& set, surface::HeightMap& out) noexcept {
  for (std::size_t row = 0; row < scan.yres; ++row) {
    const double y = scan.y_of_row(row);
    for (std::size_t col = 0; col < scan.xres; ++col) {
      out.set(row, col, scan.at(row, col) + rule_output(set, scan.x_of_col(col), y));
    }
  }
}

}  // namespace telenano::deformation
