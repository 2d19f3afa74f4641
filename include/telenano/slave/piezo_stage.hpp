// The fine XYZ piezo stage of the slave site (paper Sec. 2, Fig. 1: range ~
// micrometres, pm resolution, 0.01-100 kHz bandwidth, closed-loop sensors)
// and the coarse long-range stage that carries it.
//
// Per axis a of the stage, in the stage's own coordinate q (q = +p for a
// probe-moving stage, q = -p for a sample-moving one, p the fine position of
// the tip relative to the sample in frame S), a second-order flexure
//   m q'' + b q' + k q = k e,   m = k / (2 pi f_n)^2, b = 2 zeta sqrt(k m),
// driven by the actuation u [N] of paper eq. 10 through the piezo's
// nonlinearities: the free stroke w = u / k [m] (clamped to the travel), a
// Bouc-Wen hysteresis h(w) and a logarithmic creep c(t):
//   e = (w - h) + c.
// Without hysteresis and creep e = u / k, the linear plant the controller's
// gains (control::PdGains::for_stage) are designed for. The flexure is
// integrated exactly for an input held over the substep (zero-order hold), so
// any substep is stable. The tip-sample force acting back on the stage is
// neglected: the flexure (~1e6 N/m) is 1e5 times stiffer than the cantilever.
//
// Thermal drift moves the sample relative to the probe at a constant rate;
// the stage's position sensors cannot see it (that is what makes it drift).
//
// Model (read-only parameters) and state (preallocated, plain data) apart:
// PiezoStage::step(state, ...) is real-time safe (noexcept, no allocation).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "telenano/core/math.hpp"
#include "telenano/slave/rng.hpp"

namespace telenano::slave {

// Bouc-Wen rate-independent hysteresis with exponent n = 1 (Bouc 1967, Wen
// 1976; for piezo stacks e.g. Low & Guo 1995, Rakotondrabe 2011):
//   dh/dt = alpha dw/dt - beta |dw/dt| h - gamma (dw/dt) |h|.
// On a monotonic rise of w the loop term approaches alpha / (beta + gamma)
// exponentially, h = hs + (h0 - hs) exp(-(beta + gamma) (w - w0)) for h >= 0
// (beta - gamma in place of beta + gamma for h < 0); the update below uses
// these closed forms, so it is exact for w linear within a substep.
// The defaults give a loop whose half-width saturates at 2 um on a 20 um
// stroke (alpha/(beta+gamma) = 10 % of the stroke, the order reported for
// open-loop stacks); identify the stage at hand to replace them.
struct BoucWenParameters {
  double alpha = 0.2;  // hysteresis gain [-], >= 0 (0 switches hysteresis off)
  double beta = 5e4;   // shape parameter [1/m], >= 0
  double gamma = 5e4;  // shape parameter [1/m], |gamma| <= beta (bounded loop)
};

// Hysteresis state h [m] after the free stroke changes by dw [m] (exact for n = 1).
// Real-time safe.
double bouc_wen_update(const BoucWenParameters& p, double h, double dw) noexcept;

// Logarithmic creep after a step of the drive (Physik Instrumente's piezo
// model): x(t) = x0 (1 + gamma lg(t / t0)), gamma ~ 0.01-0.02 per decade,
// t0 = 0.1 s. Realised as `decades` first-order elements with time constants
// t0 10^(i + 0.75), i = 0 .. decades - 1, each of gain gamma: their sum follows
// gamma x0 lg(t/t0) within +-0.02 gamma x0 for 10 t0 <= t <= 10^(decades-1) t0,
// stays bounded (the state is fixed-size) and tends to gamma x0 decades.
inline constexpr std::size_t kMaxCreepDecades = 10;
struct CreepParameters {
  double gamma = 0.015;     // creep per time decade [-], >= 0 (0 switches creep off)
  double t0 = 0.1;          // reference time t0 [s], > 0
  std::size_t decades = 6;  // elements (time decades covered) [-], 1 .. kMaxCreepDecades
};

// One axis of the fine stage.
struct PiezoAxisParameters {
  double travel_min = -10e-6;        // lower end of the stroke, fine position p [m]
  double travel_max = 10e-6;         // upper end of the stroke [m], > travel_min
  double stiffness = 1e6;            // flexure stiffness k [N/m], > 0
  double resonance = 1.5e3;          // loaded resonance f_n [Hz], > 0
  double damping_ratio = 0.1;        // zeta [-], in (0, 1): piezo flexures are lightly damped
  double max_speed = 1e-3;           // setpoint rate limit [m/s], > 0
  double sensor_noise = 0.05e-9;     // capacitive sensor noise, RMS [m], >= 0
  double sensor_resolution = 1e-12;  // sensor quantisation step [m], >= 0 (0: none)
  double drift_rate = 0.0;           // thermal drift of the sample relative to the probe [m/s]
                                     // (1 nm/min = 1.667e-11 m/s)
  BoucWenParameters hysteresis;      // piezo hysteresis (alpha = 0: none)
  CreepParameters creep;             // piezo creep (gamma = 0: none)
};

enum class StageConfiguration : std::uint8_t {
  kProbeMoving = 0,   // the stage carries the cantilever: q = +p
  kSampleMoving = 1,  // the stage carries the sample: q = -p (same relative motion, mirrored stage)
};

// The coarse long-range stage (stepper or stick-slip positioner) that places
// the fine stage over a region of the sample. It moves at `speed` towards its
// target and is not part of the teleoperation loop.
struct CoarseStageParameters {
  Vec3 travel_min{0.0, 0.0, -1e-3};     // lower corner of its range in S [m]
  Vec3 travel_max{25e-3, 25e-3, 1e-3};  // upper corner [m], > travel_min on each axis
  double speed = 1e-4;                  // positioning speed [m/s], > 0
  Vec3 position{5e-6, 5e-6, 1e-6};      // start position in S [m]: the fine stage's origin
};

struct PiezoStageParameters {
  std::array<PiezoAxisParameters, 3> axes{};  // x, y, z of S
  StageConfiguration configuration = StageConfiguration::kProbeMoving;
  double velocity_filter = 20e3;  // cut-off of the sensed-velocity low-pass [Hz], > 0
  CoarseStageParameters coarse;
};

// State of one axis (stage coordinate q of the file comment).
struct PiezoAxisState {
  double q = 0.0;                                // flexure position [m]
  double qdot = 0.0;                             // its rate [m/s]
  double w = 0.0;                                // free stroke after the clamp [m]
  double h = 0.0;                                // Bouc-Wen hysteresis [m]
  std::array<double, kMaxCreepDecades> creep{};  // creep elements [m]
  double sensed = 0.0;                           // last sensor reading of p [m]
  double sensed_velocity = 0.0;                  // low-passed rate of the reading [m/s]
};

// Mutable state of the whole stage (preallocated, plain data).
struct PiezoStageState {
  std::array<PiezoAxisState, 3> axes{};
  Vec3 drift = Vec3::Zero();          // accumulated drift offset of the sample [m]
  Vec3 coarse = Vec3::Zero();         // coarse stage position in S [m]
  Vec3 coarse_target = Vec3::Zero();  // where the coarse stage is going [m]
  double t = 0.0;                     // stage time [s]
  bool primed = false;                // sensors have a previous reading
  // Discretisation cache for the substep in use (recomputed when it changes).
  double cached_h = -1.0;
  std::array<std::array<double, 4>, 3> phi{};                        // flexure transition (yy, yv, vy, vv) per axis
  std::array<std::array<double, kMaxCreepDecades>, 3> creep_gain{};  // 1 - exp(-h/tau_i) per axis
  double velocity_alpha = 1.0;                                       // low-pass gain of the sensed velocity
  std::uint64_t travel_clamps = 0;  // substeps in which a free stroke hit the travel end
};

class PiezoStage {
 public:
  // Validates (throws InvalidParameter naming e.g. "stage.z.resonance",
  // "stage.x.travel_max", "stage.y.hysteresis.gamma", "stage.coarse.speed").
  explicit PiezoStage(const PiezoStageParameters& params);

  const PiezoStageParameters& parameters() const noexcept { return p_; }
  // Mass m = k / (2 pi f_n)^2 [kg] and damping b = 2 zeta sqrt(k m) [N s/m] of an axis.
  double mass(int axis) const noexcept { return mass_[static_cast<std::size_t>(axis)]; }
  double damping(int axis) const noexcept { return damping_[static_cast<std::size_t>(axis)]; }
  // +1 probe-moving, -1 sample-moving.
  double sign() const noexcept { return sign_; }

  // A state at rest at fine position p [m] in S (each axis clamped to its
  // travel), coarse stage at its start. Not real-time (allocates nothing, but
  // meant for setup).
  PiezoStageState make_state(const Vec3& p_fine = Vec3::Zero()) const noexcept;

  // Advances by h [s] > 0 with actuation u_S [N] per axis of S held constant
  // (eq. 10's tau_s), then takes a sensor reading with noise from `rng`.
  // Real-time safe. Returns true when a free stroke was clamped to the travel.
  bool step(PiezoStageState& s, const Vec3& u_S, double h, Rng& rng) const noexcept;

  // The true fine position p of the tip relative to the stage origin in S [m]
  // (no drift) and its rate [m/s]. Real-time safe.
  Vec3 fine_position(const PiezoStageState& s) const noexcept;
  Vec3 fine_velocity(const PiezoStageState& s) const noexcept;
  // The sensed fine position and rate (closed-loop sensors: noise,
  // quantisation; drift unseen) [m], [m/s]. Real-time safe.
  Vec3 sensed_position(const PiezoStageState& s) const noexcept;
  Vec3 sensed_velocity(const PiezoStageState& s) const noexcept;
  // The tip's true position relative to the sample, without the cantilever
  // deflection: coarse + fine + drift, in S [m]. Real-time safe.
  Vec3 base_position(const PiezoStageState& s) const noexcept { return s.coarse + fine_position(s) + s.drift; }

  // Static free stroke that actuation u gives on an axis: u / k [m]. Real-time safe.
  double stroke_of(int axis, double u) const noexcept { return u / p_.axes[static_cast<std::size_t>(axis)].stiffness; }

 private:
  void discretise(PiezoStageState& s, double h) const noexcept;

  PiezoStageParameters p_;
  std::array<double, 3> mass_{};
  std::array<double, 3> damping_{};
  std::array<std::array<double, kMaxCreepDecades>, 3> tau_{};  // creep time constants [s]
  double sign_ = 1.0;
};

}  // namespace telenano::slave
