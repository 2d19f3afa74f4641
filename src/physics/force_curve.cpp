#include "telenano/physics/force_curve.hpp"

#include <algorithm>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::physics {

std::vector<ForceCurveSample> approach_retract(const MaugisDugdaleContact& model, double start, double end,
                                               std::size_t points) {
  require_finite("start", start);
  require_finite("end", end);
  if (!(end < start)) throw InvalidParameter("end", end, "must be below start");
  if (points < 2) throw InvalidParameter("points", static_cast<double>(points), "must be >= 2");
  std::vector<ForceCurveSample> out;
  out.reserve(2 * points);
  MdContactState state;
  const double step = (end - start) / static_cast<double>(points - 1);
  for (int leg = 0; leg < 2; ++leg) {
    for (std::size_t i = 0; i < points; ++i) {
      const double k = static_cast<double>(leg == 0 ? i : points - 1 - i);
      const double s = start + step * k;
      const ContactForce f = model.force(s, state);
      out.push_back({s, f.force, f.contact_radius, f.attached, leg == 0});
    }
  }
  return out;
}

ForceCurveSummary summarize(const std::vector<ForceCurveSample>& curve) noexcept {
  ForceCurveSummary s;
  bool seen_in = false;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const auto& c = curve[i];
    s.max_repulsive_force = std::max(s.max_repulsive_force, c.force);
    if (c.approach && c.attached && !seen_in) {
      s.jump_in_separation = c.separation;
      seen_in = true;
    }
    if (!c.approach) {
      s.pull_off_force = std::min(s.pull_off_force, c.force);
      if (c.attached) s.jump_off_separation = c.separation;
    }
    // Trapezoid of F ds: the approach leg runs towards -s, the retract leg towards
    // +s, so the closed-loop integral of -F ds is the energy dissipated.
    if (i > 0 && curve[i - 1].approach == c.approach)
      s.hysteresis_energy -= 0.5 * (c.force + curve[i - 1].force) * (c.separation - curve[i - 1].separation);
  }
  return s;
}

}  // namespace telenano::physics
