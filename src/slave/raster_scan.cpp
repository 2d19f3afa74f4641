#include "telenano/slave/raster_scan.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/slave/force_sensor.hpp"
#include "telenano/slave/piezo_stage.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::slave {

namespace {

constexpr double kDefaultContactForce = 10e-9;      // [N]
constexpr double kDefaultAmplitudeRatio = 0.8;      // A_sp / A0 [-]
constexpr double kContactBandwidth = 300.0;         // [Hz]
constexpr double kTappingBandwidthFraction = 0.25;  // of the amplitude's bandwidth [-]
constexpr double kMinSamplesPerBandwidth = 20.0;    // sample_rate >= 20 f_c: the loop's delay stays small

// The z loop: the tip over the world, the PI controller on the sensed signal.
class ZLoop {
 public:
  ZLoop(const surface::HeightMap& world, const SimulatedAfmParameters& inst, const ScanParameters& p,
        const PiezoStage& stage, double dt)
      : world_(world),
        stage_(stage),
        lever_(inst.cantilever),
        sensor_(inst.sensor, lever_),
        tapping_(p.mode == ScanMode::kTapping),
        dt_(dt),
        rng_(p.seed) {
    kz_ = lever_.kz();
    if (tapping_) {
      const TappingParameters& t = p.tapping;
      require_positive("tapping.free_amplitude", t.free_amplitude);
      require_positive("tapping.quality_factor", t.quality_factor);
      double f0 = t.resonance;
      if (f0 == 0.0) f0 = lever_.resonance_frequency().value_or(0.0);
      require_positive("tapping.resonance", f0);
      a0_ = t.free_amplitude;
      // A driven oscillator's amplitude settles with tau_A = 2 Q / omega_0
      // (Albrecht et al., J. Appl. Phys. 69:668, 1991): the loop sees it late.
      const double tau_a = t.quality_factor / (kPi * f0);
      amplitude_gain_ = -std::expm1(-dt / tau_a);
      amplitude_bandwidth_ = 1.0 / (2.0 * kPi * tau_a);
      const double ratio = p.setpoint == 0.0 ? kDefaultAmplitudeRatio : p.setpoint;
      require_open_interval("--setpoint", ratio, 0.0, 1.0);
      setpoint_ = ratio * a0_;
      amplitude_ = a0_;
    } else {
      const double force = p.setpoint == 0.0 ? kDefaultContactForce : p.setpoint;
      require_positive("--setpoint", force);
      setpoint_ = force / kz_;  // the deflection the loop holds [m]
    }
  }

  // The height offset from the tip's rest position to the world it follows:
  // + deflection in contact, - amplitude (the mean position above the surface) in tapping.
  double offset() const noexcept { return tapping_ ? -setpoint_ : setpoint_; }
  double amplitude_bandwidth() const noexcept { return amplitude_bandwidth_; }
  double setpoint_signal() const noexcept { return setpoint_; }
  // The error channel with the tip off the surface: no deflection, or the free amplitude.
  double free_error() const noexcept { return tapping_ ? a0_ - setpoint_ : -kz_ * setpoint_; }
  void set_gains(double kp, double ki) noexcept {
    kp_ = kp;
    ki_ = ki;
  }
  // Holds the z drive at `w` [m] of free stroke, the integrator with it.
  void hold(double w) noexcept {
    integral_ = w;
    z_cmd_ = w;
  }
  // The x-y servo: integral gain [1/s], 0 for open loop.
  void set_lateral_gain(double ki) noexcept { ki_xy_ = ki; }
  void set_z_range(double lo, double hi) noexcept {
    z_lo_ = lo;
    z_hi_ = hi;
  }

  // One loop sample with the x-y commands [m] (fine, from the stage origin).
  void step(PiezoStageState& s, double x_cmd, double y_cmd) noexcept {
    const std::array<PiezoAxisParameters, 3>& ax = stage_.parameters().axes;
    if (ki_xy_ > 0.0) {
      // The drive plus what the sensors say is missing, integrated: the
      // feedforward moves, the integral takes out hysteresis and creep.
      const Vec3 sensed = stage_.sensed_position(s);
      xi_ += ki_xy_ * (x_cmd - sensed.x()) * dt_;
      yi_ += ki_xy_ * (y_cmd - sensed.y()) * dt_;
    }
    const Vec3 u(ax[0].stiffness * (x_cmd + xi_), ax[1].stiffness * (y_cmd + yi_), ax[2].stiffness * z_cmd_);
    stage_.step(s, u, dt_, rng_);
    const Vec3 tip = stage_.base_position(s);
    const double x = std::clamp(tip.x(), 0.0, world_.xreal), y = std::clamp(tip.y(), 0.0, world_.yreal);
    const double under = surface::height_bilinear(world_, x, y);
    double signal = 0.0;
    if (tapping_) {
      // Intermittent contact: the swing reaches down to the surface, so the
      // amplitude settles at the gap, at most A0 (Garcia & Perez 2002, Sec. 4).
      const double target = std::clamp(tip.z() - under, 0.0, a0_);
      amplitude_ += (target - amplitude_) * amplitude_gain_;
      signal = sensor_.measure(amplitude_, 0.0, rng_).deflection;
      error_ = signal - setpoint_;
      // A small amplitude means too close: retract.
      integral_ -= ki_ * error_ * dt_;
      z_cmd_ = integral_ - kp_ * error_;
    } else {
      // A rigid contact: the lever takes all the overlap; off the surface it hangs free.
      const double deflection = std::max(under - tip.z(), 0.0);
      signal = sensor_.measure(deflection, 0.0, rng_).deflection;
      error_ = signal - setpoint_;
      integral_ += ki_ * error_ * dt_;
      z_cmd_ = integral_ + kp_ * error_;
    }
    // Anti-windup: the stroke ends where the piezo does.
    if (z_cmd_ > z_hi_ || z_cmd_ < z_lo_) {
      const double held = std::clamp(z_cmd_, z_lo_, z_hi_);
      integral_ += held - z_cmd_;
      z_cmd_ = held;
      ++clamps_;
    }
  }

  double z_command() const noexcept { return z_cmd_; }
  // Measured minus setpoint: [N] in contact, [m] of amplitude in tapping.
  double error_signal() const noexcept { return tapping_ ? error_ : kz_ * error_; }
  std::uint64_t clamps() const noexcept { return clamps_; }

 private:
  const surface::HeightMap& world_;
  const PiezoStage& stage_;
  physics::Cantilever lever_;  // the lever the sensor reads and the loop's k_z and f0 come from
  ForceSensor sensor_;
  bool tapping_;
  double dt_;
  Rng rng_;
  double kz_ = 0.0, a0_ = 0.0, amplitude_ = 0.0, amplitude_gain_ = 1.0, amplitude_bandwidth_ = 0.0;
  double setpoint_ = 0.0, kp_ = 0.0, ki_ = 0.0, integral_ = 0.0, z_cmd_ = 0.0, error_ = 0.0;
  double z_lo_ = -1.0, z_hi_ = 1.0;
  double ki_xy_ = 0.0, xi_ = 0.0, yi_ = 0.0;
  std::uint64_t clamps_ = 0;
};

// Per-pixel sums of one line direction.
struct LineSums {
  std::vector<double> height, error, zsensor;
  explicit LineSums(std::size_t n) : height(n, 0.0), error(n, 0.0), zsensor(n, 0.0) {}
  void clear() {
    std::fill(height.begin(), height.end(), 0.0);
    std::fill(error.begin(), error.end(), 0.0);
    std::fill(zsensor.begin(), zsensor.end(), 0.0);
  }
};

surface::HeightMap channel_like(const surface::HeightMap& world, int id, std::string title, std::string unit) {
  surface::HeightMap m = surface::make_height_map(world.xres, world.yres, world.xreal, world.yreal);
  m.id = id;
  m.title = std::move(title);
  m.z_unit = std::move(unit);
  m.xoff = world.xoff;
  m.yoff = world.yoff;
  return m;
}

}  // namespace

ScanResult raster_scan(const surface::HeightMap& world, const SimulatedAfmParameters& instrument,
                       const ScanParameters& p) {
  world.validate("scan world");
  require_positive("--line-rate", p.line_rate);
  require_non_negative("feedback.bandwidth", p.feedback.bandwidth);
  require_non_negative("feedback.proportional_gain", p.feedback.proportional_gain);
  require_positive("feedback.sample_rate", p.feedback.sample_rate);
  const std::size_t nx = world.xres, ny = world.yres;
  const double half_line = 0.5 / p.line_rate;  // trace or retrace [s]
  const auto spp =
      static_cast<std::size_t>(std::max(2.0, std::round(p.feedback.sample_rate * half_line / static_cast<double>(nx))));
  const std::size_t n_half = spp * nx;
  const double dt = half_line / static_cast<double>(n_half);

  // The stage's origin over the window's centre, at the world's mid height.
  const auto [z_lo, z_hi] = world.z_range();
  PiezoStageParameters sp = instrument.stage;
  const double cx = 0.5 * world.xreal, cy = 0.5 * world.yreal;
  sp.coarse.position = Vec3(cx, cy, 0.5 * (z_lo + z_hi));
  sp.coarse.travel_min = Vec3(-1.0, -1.0, -1.0);  // the coarse stage stays put: any window is reachable
  sp.coarse.travel_max = Vec3(1.0, 1.0, 1.0);
  const PiezoStage stage(sp);
  ZLoop loop(world, instrument, p, stage, dt);
  double fc = p.feedback.bandwidth;
  if (fc == 0.0) {
    fc = p.mode == ScanMode::kTapping ? kTappingBandwidthFraction * loop.amplitude_bandwidth() : kContactBandwidth;
  }
  if (fc * kMinSamplesPerBandwidth > 1.0 / dt) {
    throw InvalidParameter("feedback.bandwidth", fc,
                           fmt::format("needs a sample rate of at least {:g} per second (feedback.sample_rate), "
                                       "the loop runs at {:g}",
                                       kMinSamplesPerBandwidth * fc, 1.0 / dt));
  }
  const double kp = p.feedback.proportional_gain;
  loop.set_gains(kp, 2.0 * kPi * fc * (1.0 + kp));
  if (p.lateral.closed_loop) {
    const double fl = require_positive("lateral.bandwidth", p.lateral.bandwidth);
    if (fl * kMinSamplesPerBandwidth > 1.0 / dt) {
      throw InvalidParameter(
          "lateral.bandwidth", fl,
          fmt::format("needs a sample rate of at least {:g} per second", kMinSamplesPerBandwidth * fl));
    }
    loop.set_lateral_gain(2.0 * kPi * fl);
  }
  const PiezoAxisParameters& zax = sp.axes[2];
  loop.set_z_range(zax.travel_min, zax.travel_max);

  // Landing: the tip starts in the loop's equilibrium over the centre, its
  // integrator holding that z with the creep settled there (make_state's stroke).
  const double z_land = surface::height_bilinear(world, cx, cy) - loop.offset() - sp.coarse.position.z();
  PiezoStageState s = stage.make_state(Vec3(0.0, 0.0, z_land));
  loop.hold(z_land / (1.0 + zax.creep.gamma * static_cast<double>(zax.creep.decades)));
  ScanResult r;
  r.sample_rate = 1.0 / dt;
  r.bandwidth = fc;
  r.setpoint = loop.setpoint_signal();
  r.free_error = loop.free_error();
  const double x_left = -cx, y_top = cy - 0.5 * world.dy();
  // Then one line's time to move to the first line's start and settle.
  const std::size_t landing = 2 * n_half;
  for (std::size_t k = 0; k < landing; ++k) {
    const double f = std::min(1.0, 2.0 * static_cast<double>(k) / static_cast<double>(landing));
    loop.step(s, f * x_left, f * y_top);
  }

  const char* error_title = p.mode == ScanMode::kTapping ? "Amplitude error" : "Deflection error";
  const char* error_unit = p.mode == ScanMode::kTapping ? "m" : "N";
  r.channels = {channel_like(world, kHeightTrace, "Height (trace)", "m"),
                channel_like(world, kHeightRetrace, "Height (retrace)", "m"),
                channel_like(world, kErrorTrace, fmt::format("{} (trace)", error_title), error_unit),
                channel_like(world, kErrorRetrace, fmt::format("{} (retrace)", error_title), error_unit),
                channel_like(world, kZSensorTrace, "Z sensor (trace)", "m"),
                channel_like(world, kZSensorRetrace, "Z sensor (retrace)", "m")};
  LineSums sums(nx);
  const double z0 = sp.coarse.position.z() + loop.offset();
  const double inv = 1.0 / static_cast<double>(spp);
  for (std::size_t row = 0; row < ny; ++row) {
    const double y_cmd = y_top - static_cast<double>(row) * world.dy();
    for (int dir = 0; dir < 2; ++dir) {
      sums.clear();
      for (std::size_t k = 0; k < n_half; ++k) {
        const double f = (static_cast<double>(k) + 0.5) / static_cast<double>(n_half);
        const double x_cmd = x_left + (dir == 0 ? f : 1.0 - f) * world.xreal;
        loop.step(s, x_cmd, y_cmd);
        const std::size_t pix = dir == 0 ? k / spp : nx - 1 - k / spp;
        sums.height[pix] += z0 + loop.z_command();
        sums.error[pix] += loop.error_signal();
        sums.zsensor[pix] += z0 + stage.sensed_position(s).z();
      }
      const auto base = static_cast<std::size_t>(dir);
      for (std::size_t c = 0; c < nx; ++c) {
        r.channels[kHeightTrace + base].set(row, c, sums.height[c] * inv);
        r.channels[kErrorTrace + base].set(row, c, sums.error[c] * inv);
        r.channels[kZSensorTrace + base].set(row, c, sums.zsensor[c] * inv);
      }
    }
  }
  r.loop_steps = landing + 2 * n_half * ny;
  r.seconds_simulated = static_cast<double>(r.loop_steps) * dt;
  r.travel_clamps = loop.clamps();
  return r;
}

}  // namespace telenano::slave
