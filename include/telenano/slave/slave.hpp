// The slave site behind one interface: what the bilateral controller and the
// runtime's Session talk to, whether the nano world is the simulated AFM
// (simulated_afm.hpp) or, later, a real instrument.
//
// Per haptic tick (runtime):
//   slave.read(sensed)               -> control::SlaveSensed for the controller
//   controller.step(..., sensed, dt, out)
//   slave.command(out.stage)         checked: finite (else held, counted), clamped, rate-limited
//   slave.step(dt)                   advances the slave by dt in its substeps
// Frames and units as in control/teleop_types.hpp: sample frame S, SI.
//
// Real-time contract: command(), step(), read(), reading() and status() are
// noexcept, allocate nothing, take no lock and do no I/O; problems are
// reported in SlaveStatus (bits and counters), never thrown. Construction and
// reset are setup (may allocate and throw telenano::InvalidParameter).
// One owner per instrument: not copyable, not movable.
#pragma once

#include <cstdint>

#include "telenano/control/teleop_types.hpp"
#include "telenano/core/math.hpp"

namespace telenano::slave {

// Bits of SlaveStatus::flags (state this tick).
namespace status_flags {
inline constexpr std::uint32_t kContact = 1u << 0;          // tip attached to the sample
inline constexpr std::uint32_t kForceWarning = 1u << 1;     // |F| above the warning fraction of Fz_max
inline constexpr std::uint32_t kProbeBroken = 1u << 2;      // |F| passed Fz_max: latched fault
inline constexpr std::uint32_t kStageLimit = 1u << 3;       // a setpoint or stroke was clamped to the travel
inline constexpr std::uint32_t kRateLimited = 1u << 4;      // a setpoint change was cut to the speed limit
inline constexpr std::uint32_t kCommandRejected = 1u << 5;  // a non-finite command was held at the last valid one
inline constexpr std::uint32_t kSensorSaturated = 1u << 6;  // the bridge ADC hit its full scale
inline constexpr std::uint32_t kBadTimeStep = 1u << 7;      // step(dt) with dt not finite or <= 0: nothing done
inline constexpr std::uint32_t kMeniscus = 1u << 8;         // a water meniscus bridges tip and sample
inline constexpr std::uint32_t kModeUnresolved = 1u << 9;   // substeps too coarse for the cantilever's dynamic mode
}  // namespace status_flags

enum class SlaveFault : std::uint8_t {
  kNone = 0,
  kProbeBroken = 1,  // the contact force passed Fz_max (eq. 3); motion towards the sample stopped
};
const char* to_string(SlaveFault fault) noexcept;

// Counters of substeps or calls on which a problem or a limiter acted (never reset by step()).
struct SlaveWarnings {
  std::uint64_t rejected_commands = 0;      // non-finite commands held
  std::uint64_t stage_clamps = 0;           // setpoints or strokes clamped to the travel
  std::uint64_t rate_limits = 0;            // setpoint changes cut
  std::uint64_t force_warnings = 0;         // substeps above the warning threshold
  std::uint64_t sensor_saturations = 0;     // ADC full-scale readings
  std::uint64_t bad_time_steps = 0;         // step() calls refused
  std::uint64_t blocked_motions = 0;        // substeps in which motion towards the sample was blocked (fault)
  std::uint64_t unresolved_mode_steps = 0;  // step() calls whose substep did not resolve the cantilever mode
};

struct SlaveStatus {
  std::uint32_t flags = 0;               // status_flags::k* of the last step
  SlaveFault fault = SlaveFault::kNone;  // latched until clear_fault()
  double max_force = 0.0;                // Fz_max in use [N]
  double peak_force = 0.0;               // largest |F| estimated so far [N]
  SlaveWarnings warnings;
  bool ok() const noexcept { return fault == SlaveFault::kNone; }
};

// What the slave's sensors give (a real instrument has exactly these).
struct SlaveReading {
  double t = 0.0;                   // slave time [s]
  std::uint64_t sequence = 0;       // advances with every step()
  Vec3 p_ST = Vec3::Zero();         // sensed stage (undeflected tip) position in S [m]
  Vec3 v_ST = Vec3::Zero();         // its sensed rate [m/s]
  double bridge_voltage = 0.0;      // normal bridge output [V]
  double lateral_voltage = 0.0;     // lateral bridge output [V]
  double deflection = 0.0;          // measured d_theta [m]
  double lateral_deflection = 0.0;  // measured d_y [m]
  Vec3 f_T_S = Vec3::Zero();        // estimated force on the tip in S [N] (> 0 z repulsive)
  bool in_contact = false;          // the tip touches the surface or an object
};

// Where and how deep the tip indents the sample, for the deformation display
// (deformation::TipContact). Only a slave that models the contact knows it.
struct TipIndentation {
  double x0 = 0.0;              // contact point x in S [m]
  double y0 = 0.0;              // contact point y in S [m]
  double depth = 0.0;           // indentation d0 [m], > 0 into the surface
  double contact_radius = 0.0;  // contact radius a [m]
};

class Slave {
 public:
  Slave() = default;
  Slave(const Slave&) = delete;
  Slave& operator=(const Slave&) = delete;
  Slave(Slave&&) = delete;
  Slave& operator=(Slave&&) = delete;
  virtual ~Slave() = default;

  // Real-time: the command for the coming step(s). Non-finite fields are
  // refused (the last valid command is kept and counted); the setpoint is
  // clamped to the stage travel and rate-limited as the stage moves.
  virtual void command(const control::StageCommand& cmd) noexcept = 0;
  // Real-time: advance by dt [s] > 0 (in the slave's substeps).
  virtual const SlaveStatus& step(double dt) noexcept = 0;
  // Real-time: the latest sensor reading.
  virtual const SlaveReading& reading() const noexcept = 0;
  virtual const SlaveStatus& status() const noexcept = 0;
  // Real-time: the reading as the controller consumes it. valid is false
  // while a fault is latched (a broken probe gives no trustworthy force).
  void read(control::SlaveSensed& out) const noexcept {
    const SlaveReading& r = reading();
    out.t = r.t;
    out.sequence = r.sequence;
    out.valid = status().ok();
    out.p_ST = r.p_ST;
    out.v_ST = r.v_ST;
    out.f_T_S = r.f_T_S;
    out.deflection = r.deflection;
    out.in_contact = r.in_contact;
  }
  // Setup: acknowledge a fault after the probe was replaced (not real-time).
  virtual void clear_fault() = 0;
  // Real-time: the tip's indentation after the last step; false when the slave
  // has no contact model (a real instrument) or the tip is not in contact.
  virtual bool indentation(TipIndentation& out) const noexcept {
    (void)out;
    return false;
  }
  // Real-time: time of one tip-sample force calculation in the last step()
  // [ns], for the loop-time table; -1 when the slave does not measure it.
  virtual std::int64_t force_calculation_ns() const noexcept { return -1; }
};

}  // namespace telenano::slave
