// Private: a point mass held by a spring-damper to a reference, pushed by the
// device force. Shared by the simulated operator hand and the virtual device
// (whose "hand" is the spring between the mouse cursor and the stylus).
#pragma once

#include <algorithm>
#include <cmath>

#include "telenano/core/math.hpp"

namespace telenano::master::detail {

struct HandDynamics {
  double mass = 0.0;       // hand + stylus mass [kg]
  double stiffness = 0.0;  // grip stiffness towards the reference [N/m]
  double damping = 0.0;    // grip damping [N s/m]
  Vec3 p = Vec3::Zero();   // position [m]
  Vec3 v = Vec3::Zero();   // velocity [m/s]

  // Advances by dt [s] under the constant device force f [N], the reference
  // moving linearly from p_ref0 to p_ref1 with velocity v_ref. Semi-implicit
  // Euler with substeps of at most 1/20 of the fastest period (and <= 100 us),
  // so that the integration itself adds no energy. Real-time safe.
  void step(double dt, const Vec3& p_ref0, const Vec3& p_ref1, const Vec3& v_ref, const Vec3& f) noexcept {
    if (!(dt > 0.0)) return;
    const double omega = std::sqrt(stiffness / mass) + damping / mass;
    const double h_max = std::min(1e-4, 0.05 * 2.0 * 3.141592653589793 / std::max(omega, 1e-9));
    const int n = std::clamp(static_cast<int>(std::ceil(dt / h_max)), 1, 10000);
    const double h = dt / n;
    for (int i = 0; i < n; ++i) {
      const double s = (i + 1.0) / n;
      const Vec3 p_ref = p_ref0 + s * (p_ref1 - p_ref0);
      const Vec3 a = (stiffness * (p_ref - p) + damping * (v_ref - v) + f) / mass;
      v += h * a;
      p += h * v;
    }
  }
};

}  // namespace telenano::master::detail
