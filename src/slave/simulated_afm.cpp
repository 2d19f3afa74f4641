#include "telenano/slave/simulated_afm.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::slave {
namespace {

const surface::HeightMap& checked_map(const surface::HeightMap& map) {
  map.validate("surface");
  if (map.xy_unit != "m")
    throw InvalidParameter("surface.xy_unit", map.xy_unit, "must be \"m\" (topography in metres)");
  if (map.z_unit != "m") throw InvalidParameter("surface.z_unit", map.z_unit, "must be \"m\" (topography in metres)");
  return map;
}

const SimulatedAfmParameters& checked(const SimulatedAfmParameters& p) {
  if (p.substeps < 1 || p.substeps > 1000) {
    throw InvalidParameter("substeps", static_cast<double>(p.substeps), "must be in 1 .. 1000");
  }
  // The mode's own checks (CantileverMode) run when it is on; its values are
  // refused here even when it is off, so that a bad setting never waits.
  require_positive("cantilever_mode.q", p.cantilever_mode.q);
  if (p.cantilever_mode.f0) require_positive("cantilever_mode.f0", *p.cantilever_mode.f0);
  require_non_negative("protection.max_force", p.protection.max_force);
  if (!(p.protection.warning_fraction > 0.0 && p.protection.warning_fraction <= 1.0)) {
    throw InvalidParameter("protection.warning_fraction", p.protection.warning_fraction, "must be in (0, 1]");
  }
  static constexpr const char* kAxes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    require_non_negative(std::string("gains.kp.") + kAxes[a], p.gains.kp[a]);
    require_non_negative(std::string("gains.kv.") + kAxes[a], p.gains.kv[a]);
    require_non_negative(std::string("gains.kff.") + kAxes[a], p.gains.kff[a]);
  }
  return p;
}

}  // namespace

physics::CantileverParameters paper_cantilever() noexcept {
  physics::CantileverParameters c;
  c.length = 155e-6;
  c.width = 50e-6;
  c.thickness = 3e-6;
  c.tip_height = 3e-6;
  c.tilt = 15.0 * kPi / 180.0;
  c.poisson = 0.27;
  c.kz = 8.0;
  c.youngs_modulus = 169e9;
  c.yield_strength = 7e9;
  c.density = 2330.0;
  return c;
}

PiezoStageParameters default_stage() noexcept {
  PiezoStageParameters s;
  constexpr double kNmPerMin = 1e-9 / 60.0;
  for (int a = 0; a < 2; ++a) s.axes[static_cast<std::size_t>(a)].drift_rate = 0.5 * kNmPerMin;
  PiezoAxisParameters& z = s.axes[2];
  z.travel_min = -5e-6;
  z.travel_max = 5e-6;
  z.resonance = 3e3;
  z.drift_rate = 1.0 * kNmPerMin;
  // A 10 um stroke: keep the loop's saturation at 10 % of it.
  z.hysteresis.beta = 1e5;
  z.hysteresis.gamma = 1e5;
  return s;
}

control::PdGains stage_servo_gains(const PiezoStageParameters& stage, double bandwidth_ratio, double zeta) {
  require_positive("bandwidth_ratio", bandwidth_ratio);
  require_positive("zeta", zeta);
  const PiezoStage model(stage);
  control::PdGains g;
  // Each axis has its own mass and flexure: take that axis of the
  // controller's stage tuning (Kp = m wc^2 - k, Kv = 2 zeta m wc - c, Kff = k).
  for (int a = 0; a < 3; ++a) {
    const PiezoAxisParameters& ax = stage.axes[static_cast<std::size_t>(a)];
    const double wc = bandwidth_ratio * 2.0 * kPi * ax.resonance;
    const control::PdGains axis =
        control::PdGains::for_stage(model.mass(a), ax.stiffness, model.damping(a), wc, zeta, true);
    g.kp[a] = axis.kp[a];
    g.kv[a] = axis.kv[a];
    g.kff[a] = axis.kff[a];
  }
  return g;
}

SimulatedAfm::SimulatedAfm(const SimulatedAfmParameters& params, const surface::HeightMap& map)
    : p_(checked(params)),
      cantilever_(p_.cantilever),
      stage_(p_.stage),
      interaction_(p_.interaction, cantilever_),
      sensor_(p_.sensor, cantilever_, p_.cantilever_mode),
      map_(&checked_map(map)) {
  if (p_.cantilever_mode.enabled) mode_.emplace(p_.cantilever_mode, cantilever_);
  if (p_.protection.max_force > 0.0) {
    max_force_ = p_.protection.max_force;
  } else if (const auto fmax = cantilever_.max_normal_force()) {
    max_force_ = *fmax;
  } else {
    throw InvalidParameter("protection.max_force", 0.0,
                           "needs a value, or cantilever.youngs_modulus and yield_strength for eq. 3");
  }
  reset();
}

void SimulatedAfm::reset(const Vec3& p_fine) {
  stage_state_ = stage_.make_state(p_fine);
  tip_ = TipInteractionState{};
  object_.force_S = object_.normal_force_S = object_.friction_S = Vec3::Zero();
  object_.stuck = object_.slipping = false;
  object_.branch = FrictionBranch::kFree;
  object_.contact = ContactOutput{};
  object_.warm_start = ContactWarmStart{};
  object_.geometry = objects::ObjectContact{};
  rng_.reseed(p_.seed);
  setpoint_ = stage_.fine_position(stage_state_);
  x_hold_ = setpoint_.x();
  cmd_ = control::StageCommand{};
  cmd_.p_ST_ref = stage_state_.coarse + setpoint_;
  cmd_.hold = true;
  status_ = SlaveStatus{};
  status_.max_force = max_force_;
  reading_ = SlaveReading{};
  pending_flags_ = 0;
  // One zero-length settle: the tip finds its equilibrium at rest, and the
  // mode starts at rest there (xi = n_b . C F).
  interaction_.step(*map_, stage_.base_position(stage_state_), Vec3::Zero(), tip_);
  mode_state_ = CantileverModeState{};
  mode_state_.deflection = interaction_.beam_normal().dot(tip_.output.p_BT_S);
  coupling_h_ = -1.0;
  reading_.p_ST = stage_state_.coarse + stage_.sensed_position(stage_state_);
  reading_.in_contact = tip_.output.md.attached;
  deflection_ = lateral_deflection_ = 0.0;
  deflection_sum_ = lateral_deflection_sum_ = 0.0;
  split_normal_ = tip_.output.normal_S;
}

void SimulatedAfm::set_mode_state(double deflection, double velocity) {
  if (!mode_) throw InvalidParameter("cantilever_mode.enabled", "false", "set_mode_state needs the flexural mode on");
  mode_state_.deflection = require_finite("deflection", deflection);
  mode_state_.velocity = require_finite("velocity", velocity);
}

void SimulatedAfm::set_surface(const surface::HeightMap& map) {
  map_ = &checked_map(map);
  TipInteraction::reset_search(tip_);
}

void SimulatedAfm::clear_fault() {
  status_.fault = SlaveFault::kNone;
  status_.flags &= ~status_flags::kProbeBroken;
  status_.peak_force = 0.0;
}

void SimulatedAfm::move_coarse(const Vec3& target) noexcept {
  if (!target.allFinite()) {
    ++status_.warnings.rejected_commands;
    pending_flags_ |= status_flags::kCommandRejected;
    return;
  }
  stage_state_.coarse_target = target.cwiseMax(p_.stage.coarse.travel_min).cwiseMin(p_.stage.coarse.travel_max);
}

void SimulatedAfm::command(const control::StageCommand& cmd) noexcept {
  if (!cmd.p_ST_ref.allFinite() || !cmd.v_ST_ref.allFinite() || !cmd.u_S.allFinite()) {
    ++status_.warnings.rejected_commands;
    pending_flags_ |= status_flags::kCommandRejected;
    return;
  }
  cmd_ = cmd;
}

SimulatedAfmTruth SimulatedAfm::truth() const noexcept {
  return {stage_.base_position(stage_state_),
          &tip_.output,
          &tip_.counters,
          &stage_state_,
          mode_ ? &mode_state_ : nullptr,
          world_,
          world_ ? &object_ : nullptr};
}

void SimulatedAfm::substep(double h) noexcept {
  const bool broken = status_.fault != SlaveFault::kNone;
  // 1. Setpoint in fine coordinates: clamp to the travel, rate-limit.
  Vec3 target = cmd_.p_ST_ref - stage_state_.coarse;
  if (p_.decoupled_motion) target.x() = x_hold_;
  for (int a = 0; a < 3; ++a) {
    const PiezoAxisParameters& ax = p_.stage.axes[static_cast<std::size_t>(a)];
    if (target[a] < ax.travel_min || target[a] > ax.travel_max) {
      target[a] = std::clamp(target[a], ax.travel_min, ax.travel_max);
      status_.flags |= status_flags::kStageLimit;
      ++status_.warnings.stage_clamps;
    }
    const double max_move = ax.max_speed * h;
    const double delta = target[a] - setpoint_[a];
    if (std::abs(delta) > max_move) {
      setpoint_[a] += std::copysign(max_move, delta);
      status_.flags |= status_flags::kRateLimited;
      ++status_.warnings.rate_limits;
    } else {
      setpoint_[a] = target[a];
    }
  }
  if (broken && setpoint_.z() < fault_z_) {
    setpoint_.z() = fault_z_;  // no motion towards the sample with a broken probe
    ++status_.warnings.blocked_motions;
  }
  // 2. Actuation (eq. 10).
  Vec3 v_ref = cmd_.v_ST_ref;
  for (int a = 0; a < 3; ++a) {
    const double vmax = p_.stage.axes[static_cast<std::size_t>(a)].max_speed;
    v_ref[a] = std::clamp(v_ref[a], -vmax, vmax);
  }
  if (p_.decoupled_motion) v_ref.x() = 0.0;
  const Vec3 p_sensed = stage_.sensed_position(stage_state_);
  const Vec3 v_sensed = stage_.sensed_velocity(stage_state_);
  const Vec3 u_local = control::pd_stage_force(p_.gains, setpoint_, v_ref, p_sensed, v_sensed);
  Vec3 u = u_local;
  if (p_.drive == StageDrive::kActuation) {
    for (int a = 0; a < 3; ++a) {
      const PiezoAxisParameters& ax = p_.stage.axes[static_cast<std::size_t>(a)];
      const double umax = ax.stiffness * (ax.travel_max - ax.travel_min);
      u[a] = std::clamp(cmd_.u_S[a], -umax, umax);
    }
    if (p_.decoupled_motion) u.x() = u_local.x();
    if (broken) u.z() = u_local.z();
  }
  // 3. Stage.
  if (stage_.step(stage_state_, u, h, rng_)) {
    status_.flags |= status_flags::kStageLimit;
    ++status_.warnings.stage_clamps;
  }
  // 4. Tip-surface equilibrium, with the flexural mode when on: the tip sees
  // the mode's free motion plus its response to this substep's force.
  double normal_deflection = 0.0;
  if (mode_) {
    const double xi_free = mode_->free_deflection(mode_state_, h);
    if (h != coupling_h_) {
      const Vec3& phi = interaction_.mode_shape();
      coupling_.compliance = interaction_.residual_compliance() + mode_state_.gamma * phi * phi.transpose();
      coupling_h_ = h;
    }
    coupling_.p_BT_free_S = xi_free * interaction_.mode_shape();
    interaction_.step(*map_, stage_.base_position(stage_state_), stage_.fine_velocity(stage_state_), coupling_, tip_);
    mode_->advance(mode_state_, interaction_.mode_shape().dot(tip_.output.f_T_S));
    normal_deflection = mode_state_.deflection;  // = n_b . u (n_b . D = 0)
  } else {
    // The last substep of a step is timed for the loop-time table (two clock
    // reads through the vDSO, no system call).
    const auto t0 = time_force_ ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    if (world_) {
      // Gauss-Seidel: the surface under the object's last force, then the
      // object under the surface's (docs/slave.md, "Objects").
      interaction_.step_with_object(*map_, stage_.base_position(stage_state_), stage_.fine_velocity(stage_state_),
                                    object_.force_S, tip_);
      solve_object_contact(h);
    } else {
      interaction_.step(*map_, stage_.base_position(stage_state_), stage_.fine_velocity(stage_state_), tip_);
    }
    if (time_force_)
      force_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
    normal_deflection = interaction_.normal_deflection(tip_.output.f_T_S);
  }
  // 5. Protection, each substep, on the load the beam carries (eq. 3): the
  // estimate from the true deflections. The deflection is split along the
  // normal of the contact that carries the load: the surface's, or an
  // object's when the tip pushes harder on it.
  const bool on_object = world_ != nullptr && object_.geometry.object != objects::kNoObject &&
                         std::abs(object_.contact.normal_force) > std::abs(tip_.output.normal_force);
  deflection_ = normal_deflection;
  lateral_deflection_ = interaction_.lateral_deflection(tip_.output.f_T_S);
  deflection_sum_ += deflection_;
  lateral_deflection_sum_ += lateral_deflection_;
  split_normal_ = on_object ? object_.geometry.normal_S : tip_.output.normal_S;
  const double fmag = sensor_.estimate(deflection_, lateral_deflection_, split_normal_, p_.estimation).norm();
  status_.peak_force = std::max(status_.peak_force, fmag);
  if (fmag > max_force_) {
    if (status_.fault == SlaveFault::kNone) {
      status_.fault = SlaveFault::kProbeBroken;
      fault_z_ = setpoint_.z();
    }
  } else if (fmag > p_.protection.warning_fraction * max_force_) {
    status_.flags |= status_flags::kForceWarning;
    ++status_.warnings.force_warnings;
  }
}

void SimulatedAfm::sense(double dt) noexcept {
  // One reading per step: the mean of its substeps' deflections. This
  // integrate-and-dump is the reading's anti-aliasing filter; its noise
  // bandwidth is the 1 / (2 dt) the thermal term assumes (force_sensor.hpp).
  const double n = static_cast<double>(p_.substeps);
  const BridgeReading br = sensor_.measure(deflection_sum_ / n, lateral_deflection_sum_ / n, rng_, 0.5 / dt);
  if (br.saturated) {
    status_.flags |= status_flags::kSensorSaturated;
    ++status_.warnings.sensor_saturations;
  }
  reading_.bridge_voltage = br.voltage;
  reading_.lateral_voltage = br.lateral_voltage;
  reading_.deflection = br.deflection;
  reading_.lateral_deflection = br.lateral_deflection;
  reading_.f_T_S = sensor_.estimate(br.deflection, br.lateral_deflection, split_normal_, p_.estimation);
}

const SlaveStatus& SimulatedAfm::step(double dt) noexcept {
  status_.flags = pending_flags_;
  pending_flags_ = 0;
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    status_.flags |= status_flags::kBadTimeStep;
    ++status_.warnings.bad_time_steps;
    return status_;
  }
  const double h = dt / static_cast<double>(p_.substeps);
  if (mode_ && !mode_->resolves(h)) {
    status_.flags |= status_flags::kModeUnresolved;
    ++status_.warnings.unresolved_mode_steps;
  }
  deflection_sum_ = lateral_deflection_sum_ = 0.0;
  for (int i = 0; i < p_.substeps; ++i) {
    time_force_ = i + 1 == p_.substeps;
    substep(h);
  }
  time_force_ = false;
  sense(dt);
  if (status_.fault != SlaveFault::kNone) status_.flags |= status_flags::kProbeBroken;
  if (tip_.output.md.attached) status_.flags |= status_flags::kContact;
  if (tip_.output.meniscus) status_.flags |= status_flags::kMeniscus;
  reading_.t = stage_state_.t;
  ++reading_.sequence;
  reading_.p_ST = stage_state_.coarse + stage_.sensed_position(stage_state_);
  reading_.v_ST = stage_.sensed_velocity(stage_state_);
  // The tip touches the surface, or an object (the force filter's contact state).
  reading_.in_contact =
      tip_.output.md.attached ||
      (world_ != nullptr && object_.geometry.object != objects::kNoObject && object_.contact.md.attached);
  return status_;
}

}  // namespace telenano::slave
