// A simulated operator holding the stylus, for offline stability checks.
//
// The hand is a mass-spring-damper (Hogan's impedance model of the human arm):
// the stylus point M of mass `mass` is held by a grip spring `stiffness` and
// damper `damping` to the hand's intended position, which follows a
// Trajectory (or stays where set_intent() puts it). The force commanded to the
// device pushes the mass, so the loop closes through the hand exactly as it
// does through a real operator. Typical human figures (Hogan 1989; Kuchenbecker
// et al. 2003 for a stylus grip): mass 0.1-0.5 kg, stiffness 100-1000 N/m,
// damping 1-10 N s/m; a light, loose grip (low damping) is the hardest case
// for stability. Frame D.
#pragma once

#include <optional>

#include "telenano/master/haptic_device.hpp"
#include "telenano/master/scripted_device.hpp"

namespace telenano::master {

struct HandParams {
  double mass = 0.2;         // hand + stylus mass [kg]
  double stiffness = 200.0;  // grip stiffness [N/m]
  double damping = 2.0;      // grip damping [N s/m]
};

class SimulatedHand final : public HapticDevice {
 public:
  // The hand starts at rest at the trajectory's first point (or at p0_DM
  // when there is no trajectory). Throws InvalidParameter for a non-positive
  // mass, negative stiffness/damping or a bad spec.
  SimulatedHand(const HandParams& hand, std::optional<Trajectory> intent, const Vec3& p0_DM = Vec3::Zero(),
                const DeviceSpec& spec = scripted_device_spec());

  // Real-time: moves the intended position (ignored while a trajectory
  // drives the hand). Buttons are set with set_buttons().
  void set_intent(const Vec3& p_DM_intent) noexcept;
  void set_buttons(std::uint32_t buttons) noexcept { buttons_ = buttons; }

  // Real-time: the intended position now [m] and the hand's kinetic plus grip
  // spring energy [J] relative to the intent (for stability tests).
  const Vec3& intent() const noexcept { return intent_; }
  double energy() const noexcept;
  const HandParams& hand() const noexcept { return params_; }

 private:
  void do_open() override;
  DeviceStatus do_read(double dt, DeviceState& out) noexcept override;
  DeviceStatus do_write_force(const Vec3& f_DM) noexcept override;

  HandParams params_;
  std::optional<Trajectory> trajectory_;
  Vec3 p0_;
  Vec3 intent_ = Vec3::Zero();
  Vec3 force_ = Vec3::Zero();
  std::uint32_t buttons_ = kButtonDeadman;
  double t_ = 0.0;
  std::uint64_t sequence_ = 0;
  struct Body {
    Vec3 p = Vec3::Zero();
    Vec3 v = Vec3::Zero();
  } body_;
};

}  // namespace telenano::master
