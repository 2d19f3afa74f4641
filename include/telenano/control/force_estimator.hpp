// The force fed back to the hand: an estimate of the tip force from the
// sensor's noisy readings, taken before the force scaling so that the force
// limiter and the passivity observer see the filtered path.
//
// Model (docs/control.md, "The force path to the hand"): per axis of S, the
// sensed force f_T_S (a linear map of the deflection and torsion channels) is
// a measurement z = f + w of a force moving with nearly constant rate,
//   state (f, df/dt), F = [1 T; 0 1], discrete white noise of the force's
//   second derivative with RMS sigma_a (Gamma = [T^2/2, T]),
//   w white with RMS sigma_w, the sensor's noise in newtons on that axis.
// The Kalman filter (Kalman, J. Basic Eng. 82:35, 1960) on this model
// converges to the alpha-beta filter whose gains Kalata (IEEE TAES 20(2):174,
// 1984) gives from the tracking index lambda = sigma_a T^2 / sigma_w (Bar-Shalom,
// Li & Kirubarajan, "Estimation with Applications to Tracking and
// Navigation", 2001, Sec. 6.5). The process noise is set through lambda:
// sigma_a = lambda sigma_w / T^2 for the tick T in use, so that the filter's
// gains, and hence its delay in ticks, are the same at every rate. The
// default lambda = 0.55 keeps the steady-state group delay at most 0.94 tick
// up to 100 Hz at 1 kHz (0.52 tick up to 50 Hz); it is zero at DC (a ramp is
// tracked without lag). The filter starts, and restarts, with the steady
// state's covariance, so its gains are the settled ones from the first tick.
//
// Steps: a real jump of the force (jump-in, pull-off, slip) is passed on in
// the same tick by re-initialising the axis on the measurement (force = z,
// rate 0) when its innovation passes `gate` times its predicted RMS
// sqrt(P- + R), and every axis when the slave's contact flag changes.
//
// Real-time safe: update() is noexcept, allocates nothing, takes no lock.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "telenano/core/math.hpp"

namespace telenano::control {

enum class ForceFilter : std::uint8_t {
  kOff = 0,     // the sensed force is fed back as it is
  kKalman = 1,  // the Kalman estimate of the model above
};

const char* to_string(ForceFilter mode) noexcept;
// "off" or "kalman"; throws InvalidParameter naming `name` otherwise.
ForceFilter parse_force_filter(const std::string& name, const std::string& text);

inline constexpr double kDefaultTrackingIndex = 0.55;  // lambda [-] (see above)
inline constexpr double kDefaultForceGate = 5.0;       // innovation gate [RMS]
// lambda of the lateral axes (x, y of S) out of contact [-]: with neither the
// surface nor an object touched, no friction or contact force acts sideways,
// only the long-range force's slope component, which changes over the
// approach (~0.1 s), so the sensor's noise need not pass (docs/control.md).
inline constexpr double kDefaultFreeLateralTrackingIndex = 0.01;

struct ForceEstimatorParams {
  ForceFilter mode = ForceFilter::kOff;
  // sigma_w per axis of S [N], each > 0 with kKalman: the sensor's noise on
  // the force it estimates (the stack sets it from the sensor model).
  Vec3 measurement_noise = Vec3::Zero();
  double tracking_index = kDefaultTrackingIndex;  // lambda = sigma_a T^2 / sigma_w [-], > 0
  double gate = kDefaultForceGate;                // re-initialise past this many RMS of the innovation; 0: never
  // lambda of x and y out of contact [-], > 0; 0: tracking_index there too.
  double free_lateral_tracking_index = kDefaultFreeLateralTrackingIndex;
  bool reset_on_contact_change = true;  // re-initialise when the contact flag changes
};

// Throws InvalidParameter ("force_filter.measurement_noise.x", ...,
// "force_filter.tracking_index", "force_filter.gate",
// "force_filter.free_lateral_tracking_index").
void validate(const ForceEstimatorParams& params);

// The steady-state gains of the filter: the alpha-beta filter
//   x(k) = x-(k) + alpha r(k), T v(k) = T v(k-1) + beta r(k), r = z - x-.
struct AlphaBeta {
  double alpha = 0.0;
  double beta = 0.0;
};
// Kalata's gains for tracking index `lambda` > 0 (Bar-Shalom et al., Sec. 6.5).
AlphaBeta steady_state_gains(double lambda) noexcept;
// The group delay of the steady-state filter x/z at omega T [rad per tick],
// in ticks: H(z) = (alpha z^2 + (beta - alpha) z) / (z^2 + (alpha + beta - 2) z + 1 - alpha),
// tau = Re(z D'/D) - Re(z N'/N) at z = exp(j omega T) (docs/control.md).
double group_delay_ticks(const AlphaBeta& gains, double omega_T) noexcept;
// The largest group delay over 0 < f <= band_hz at tick dt [ticks] (sampled at 1000 points).
double max_group_delay_ticks(const AlphaBeta& gains, double band_hz, double dt) noexcept;

class ForceEstimator {
 public:
  // Real-time: one tick with the sensed force `z` [N] and contact flag;
  // `dt` [s] is the tick; `fresh` false means the sample did not advance
  // (the estimate is held, its age grows). The first call initialises on `z`.
  // Returns the estimate (z itself when params.mode is kOff). Sets
  // last_reset() when an axis was re-initialised on this call.
  const Vec3& update(const ForceEstimatorParams& params, const Vec3& z, bool in_contact, double dt,
                     bool fresh) noexcept;

  // Back to the state before the first sample. Real-time safe.
  void reset() noexcept { *this = ForceEstimator{}; }

  const Vec3& estimate() const noexcept { return f_; }  // [N]
  Vec3 rate() const noexcept;                           // the estimated df/dt [N/s]
  bool initialized() const noexcept { return initialized_; }
  bool last_reset() const noexcept { return last_reset_; }
  std::uint64_t gate_resets() const noexcept { return gate_resets_; }        // axis re-initialisations by the gate
  std::uint64_t contact_resets() const noexcept { return contact_resets_; }  // by a contact change

 private:
  struct Axis {
    double x = 0.0, v = 0.0;                 // force [N] and its rate [N/s]
    double pxx = 0.0, pxv = 0.0, pvv = 0.0;  // covariance [N^2, N^2/s, N^2/s^2]
  };
  void start_axis(const ForceEstimatorParams& params, int axis, double z, double dt) noexcept;
  // The tracking index of `axis` in the present contact state.
  double tracking_index(const ForceEstimatorParams& params, int axis) const noexcept;

  std::array<Axis, 3> axes_{};
  Vec3 f_ = Vec3::Zero();
  double age_ = 0.0;  // time since the last measurement update [s]
  bool initialized_ = false;
  bool in_contact_ = false;
  bool last_reset_ = false;
  std::uint64_t gate_resets_ = 0;
  std::uint64_t contact_resets_ = 0;
};

}  // namespace telenano::control
