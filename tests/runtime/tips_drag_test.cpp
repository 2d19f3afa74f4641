#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::runtime {
namespace {

struct Drag {
  double peak_sensed = 0.0;  // max |sensed F| in contact [N]
  double peak_true = 0.0;    // max |true F| in contact [N]
  double jitter = 0.0;       // RMS tick-to-tick change of the sensed F in contact [N]
  double jitter_true = 0.0;  // ... of the true F at the tick's last substep [N]
  int contact_ticks = 0;
};

// The hand rolls the tip down onto the highest tip of synthetic:tips (20 nm
// clearance, 10 nm more to press) and drags it 17 nm in x while in contact,
// as by hand in the GUI (the device's x is the sample's x, its y the sample's z).
Drag drag_over_the_apex(slave::FrictionLaw law, bool virtual_device) {
  StackConfig c;
  if (virtual_device) c.device = "virtual";
  c.surface = "synthetic:tips,xres=256,yres=256";
  c.start = StartPoint::kHighest;
  c.afm.interaction.friction.law = law;
  const double a = c.position_scale;
  const Vec3 down(0.0, -30e-9 / a, 0.0), dragged(17e-9 / a, -30e-9 / a, 0.0);
  c.waypoints = {{0.0, Vec3::Zero(), master::kButtonDeadman},
                 {1.0, down, master::kButtonDeadman},
                 {1.2, down, master::kButtonDeadman},
                 {2.2, dragged, master::kButtonDeadman},
                 {2.5, dragged, master::kButtonDeadman}};
  TeleopStack stack(c);
  Drag d;
  double sum2 = 0.0, sum2_true = 0.0;
  Vec3 last = Vec3::Zero(), last_true = Vec3::Zero();
  bool was = false;
  for (int i = 0; i < 2500; ++i) {
    if (virtual_device) {
      // The GUI's cursor, as the wheel and the mouse move it at 60 frames/s.
      const double t = static_cast<double>(i / 16 * 16) * 1e-3;
      const Vec3 p = t < 1.0 ? t * down : t < 1.2 ? down : t < 2.2 ? down + (t - 1.2) * (dragged - down) : dragged;
      stack.virtual_device()->set_cursor(p);
    }
    stack.session().tick();
    const SessionSnapshot& s = stack.session().latest();
    const Vec3 f = s.sensed.f_T_S, f_true = stack.afm().truth().tip->f_T_S;
    if (s.sensed.in_contact) {
      ++d.contact_ticks;
      d.peak_sensed = std::max(d.peak_sensed, f.norm());
      d.peak_true = std::max(d.peak_true, f_true.norm());
      if (was) {
        sum2 += (f - last).squaredNorm();
        sum2_true += (f_true - last_true).squaredNorm();
      }
    }
    was = s.sensed.in_contact;
    last = f;
    last_true = f_true;
  }
  const double n = d.contact_ticks > 1 ? d.contact_ticks - 1 : 1;
  d.jitter = std::sqrt(sum2 / n);
  d.jitter_true = std::sqrt(sum2_true / n);
  return d;
}

// The drag's force is the press plus the friction, as smooth as the stage
// makes it: the regularised law's chatter (its sign flipping with the
// stage's velocity noise) no longer shows as spikes of many pull-offs.
TEST(TipsDrag, DraggingOverAnApexStaysNearThePressAndFriction) {
  for (bool virt : {false, true}) {
    const Drag lugre = drag_over_the_apex(slave::FrictionLaw::kLuGre, virt);
    const Drag coulomb = drag_over_the_apex(slave::FrictionLaw::kRegularizedCoulomb, virt);
    std::printf(
        "peak sensed / true, jitter sensed / true [nN]: lugre %.1f / %.1f, %.2f / %.2f; coulomb %.1f / %.1f, %.2f / "
        "%.2f\n",
        1e9 * lugre.peak_sensed, 1e9 * lugre.peak_true, 1e9 * lugre.jitter, 1e9 * lugre.jitter_true,
        1e9 * coulomb.peak_sensed, 1e9 * coulomb.peak_true, 1e9 * coulomb.jitter, 1e9 * coulomb.jitter_true);
    ASSERT_GT(lugre.contact_ticks, 1000);
    // 10 nm of press on 8.7 N/m plus the 80.7 nN pull-off, and the friction mu (f_n + A) on top.
    const double press = 10e-9 * 8.7 + 80.7e-9;
    EXPECT_LT(lugre.peak_true, 1.3 * press + 0.3 * (press + 80.7e-9));
    EXPECT_LT(lugre.peak_sensed, 1.3 * press + 0.3 * (press + 80.7e-9));
    // The regularised law flips with the stage's velocity noise from substep
    // to substep (2 to 4x the bristle's figure here); the bristle follows the
    // stage's jitter only.
    EXPECT_LT(lugre.jitter_true, 0.6 * coulomb.jitter_true);
    // The reading, a tick's mean, carries the lateral channel's noise (3.5 nN
    // RMS, sqrt(2) of it from tick to tick) and the jitter through the
    // stuck bristle, a fraction of the true force's.
    EXPECT_LT(lugre.jitter, 2.0 * 3.5e-9 + lugre.jitter_true);
  }
}

}  // namespace
}  // namespace telenano::runtime
