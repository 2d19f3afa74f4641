// The simulated AFM: the Slave that every user runs first (paper Sec. 3, the
// slave site). A piezoresistive cantilever on a fine XYZ piezo stage
// (piezo_stage.hpp) touching a height map (tip_interaction.hpp), read
// through its Wheatstone bridge (force_sensor.hpp), with overload protection.
//
// One step(dt) runs `substeps` substeps of h = dt / substeps, each:
//   1. setpoint: the commanded p_ST_ref (minus the coarse stage) clamped to the
//      fine travel and rate-limited to each axis' max_speed;
//   2. actuation u_S of eq. 10: kLocalPd applies control::pd_stage_force with
//      `gains` to that setpoint and the stage's own fresh sensor reading (the
//      delayed-link case of teleop_types.hpp); kActuation applies the
//      controller's u_S as sent (clamped to +-k * span per axis);
//   3. stage dynamics, hysteresis, creep, drift, sensors;
//   4. tip-surface equilibrium on the (possibly deformed) map, with the
//      quasi-static cantilever or, optionally, its first flexural mode
//      integrated through the substep (cantilever_mode.hpp);
//   5. protection.
// After the last substep, one reading of the substeps' mean deflections (the
// reading's anti-aliasing): bridge, noise in the step's bandwidth, ADC,
// force estimate (force_sensor.hpp).
// Protection (eq. 3), on the noise-free estimate of the beam's load: |F_est| above warning_fraction Fz_max raises
// kForceWarning; above Fz_max the fault kProbeBroken latches: the z setpoint
// may no longer go below where it was (no motion towards the sample; the z
// axis is then servoed locally even in kActuation), reading().valid turns
// false for the controller, and only clear_fault() (a new probe) ends it.
// Deterministic: the same parameters, seed and commands give the same run.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "telenano/control/pd_controller.hpp"
#include "telenano/objects/object_world.hpp"
#include "telenano/physics/cantilever.hpp"
#include "telenano/slave/cantilever_mode.hpp"
#include "telenano/slave/force_sensor.hpp"
#include "telenano/slave/piezo_stage.hpp"
#include "telenano/slave/rng.hpp"
#include "telenano/slave/slave.hpp"
#include "telenano/slave/tip_interaction.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::slave {

enum class StageDrive : std::uint8_t {
  kLocalPd = 0,    // the slave closes eq. 10 on its own sensors every substep
  kActuation = 1,  // the controller's u_S is applied as sent (held over the tick)
};

struct ProtectionParameters {
  double max_force = 0.0;         // Fz_max [N], >= 0; 0: eq. 3 from the cantilever (needs E and Sy)
  double warning_fraction = 0.8;  // warning threshold as a fraction of Fz_max [-], in (0, 1]
};

// The paper's cantilever (Sec. 5): l = 155 um, w = 50 um, t = 3 um, H = 3 um,
// theta = 15 deg, calibrated kz = 8 N/m; silicon E = 169 GPa, Sy = 7 GPa
// (Petersen 1982), rho = 2330 kg/m^3; nu = 0.27 reproduces the paper's k_phi.
physics::CantileverParameters paper_cantilever() noexcept;

// Stage defaults: +-10 um in x and y (1.5 kHz), +-5 um in z (3 kHz), 1e6 N/m
// flexures, zeta = 0.1, 0.05 nm sensor noise, 1 pm resolution, drift 0.5 nm/min
// in x, y and 1 nm/min in z, Bouc-Wen and creep defaults of piezo_stage.hpp.
PiezoStageParameters default_stage() noexcept;

// Eq. 10 gains that put each axis' closed loop at `bandwidth_ratio` times
// its resonance with damping ratio `zeta`: Kp = m w_c^2 - k, Kv = 2 zeta m w_c - b
// (each >= 0) and Kff = k (the flexure feedforward of pd_controller.hpp).
// Throws InvalidParameter ("bandwidth_ratio", "zeta") for values <= 0.
control::PdGains stage_servo_gains(const PiezoStageParameters& stage, double bandwidth_ratio = 2.0, double zeta = 0.7);

struct SimulatedAfmParameters {
  physics::CantileverParameters cantilever = paper_cantilever();
  CantileverModeParameters cantilever_mode;  // off: the quasi-static cantilever
  TipInteractionParameters interaction;      // the paper's silicon MD pair
  PiezoStageParameters stage = default_stage();
  BridgeParameters sensor;  // 34.4 nm/V bridge, 16-bit ADC
  StageDrive drive = StageDrive::kLocalPd;
  control::PdGains gains = stage_servo_gains(default_stage());  // used by kLocalPd and in a fault
  ForceEstimation estimation = ForceEstimation::kSurfaceNormal;
  bool decoupled_motion = false;  // y-z only: x held where it was at reset (pairs with kDecoupled)
  ProtectionParameters protection;
  int substeps = 10;       // per step() [-], 1 .. 1000
  std::uint64_t seed = 1;  // noise seed
};

// Which law the tip-object friction was last solved on.
enum class FrictionBranch : std::uint8_t {
  kFree,      // no friction: no push on the object (mu_t max(f_n, 0) = 0), or no stick yet
  kStuck,     // the tip holds its anchor
  kSlipping,  // at the limit, along slip_direction_S
};

// The tip's contact with the object nearest it (docs/slave.md, "Objects").
struct ObjectTipContact {
  objects::ObjectContact geometry;  // the object, its closest point, normal and gap
  ContactOutput contact;            // its MD state, gap, normal force (> 0 repulsive)
  ContactWarmStart warm_start;
  ContactCounters counters;            // never reset
  Vec3 force_S = Vec3::Zero();         // the object's force on the tip: normal plus friction [N]
  Vec3 normal_force_S = Vec3::Zero();  // its part along the contact normal [N]
  Vec3 friction_S = Vec3::Zero();      // its tangential part: the friction [N]
  // Where the tip centre sticks: the object's material point it holds, moved
  // with the object [m]; valid while `stuck`.
  Vec3 anchor_S = Vec3::Zero();
  bool stuck = false;                    // the tip holds an anchor (attached, friction on)
  bool slipping = false;                 // the friction is at its limit: the tip slips over the object
  std::uint64_t slips = 0;               // sticking -> slipping transitions, never reset
  double load_stiffness = 0.0;           // tip compliance in series with the contact's [N/m]
  double compliance_nn = 0.0;            // the tip's compliance along the normal, the stick held [m/N]
  Vec3 stick_coupling_S = Vec3::Zero();  // T Ct^-1 T^T C n while it sticks, else 0 [-]
  double tangential_stiffness = 0.0;     // the contact's Mindlin k_t = 8 G* a in the last solve [N/m]
  FrictionBranch branch = FrictionBranch::kFree;
  Vec3 slip_direction_S = Vec3::Zero();  // unit, of the friction on the tip while slipping
  std::size_t model = 0;                 // which tip-object MD pair
};

// Ground truth of the simulation, for tests, the viewer and the deformation
// model (a real instrument has no such thing).
struct SimulatedAfmTruth {
  Vec3 p_base_S = Vec3::Zero();                          // undeflected tip apex: coarse + fine + drift [m]
  const TipInteractionOutput* tip = nullptr;             // contact state, gap, force, tip apex
  const TipInteractionCounters* tip_counters = nullptr;  // jumps, force evaluations, searches
  const PiezoStageState* stage = nullptr;
  const CantileverModeState* mode = nullptr;         // the flexural mode; null for the quasi-static cantilever
  const objects::ObjectWorld* objects = nullptr;     // the objects attached; null without
  const ObjectTipContact* object_contact = nullptr;  // the tip-object contact; null without objects
};

class SimulatedAfm final : public Slave {
 public:
  // Validates everything (InvalidParameter naming the field, e.g.
  // "kz" (the cantilever's own names), "cantilever_mode.q", "cantilever_mode.f0",
  // "stage.z.resonance", "sensor.adc_bits", "substeps", "protection.max_force",
  // "gains.kp.z") and `map` (validate(), lateral unit
  // "m"). Keeps a pointer to `map`: it must outlive the slave or be replaced
  // by set_surface(); its samples may change between steps (a deformed
  // working copy), its size may not. The stage starts at rest at fine
  // position 0 with the coarse stage at stage.coarse.position.
  SimulatedAfm(const SimulatedAfmParameters& params, const surface::HeightMap& map);

  void command(const control::StageCommand& cmd) noexcept override;
  const SlaveStatus& step(double dt) noexcept override;
  const SlaveReading& reading() const noexcept override { return reading_; }
  const SlaveStatus& status() const noexcept override { return status_; }
  void clear_fault() override;
  // One tip-sample force calculation (the last substep's) of the last step [ns].
  std::int64_t force_calculation_ns() const noexcept override { return force_ns_; }
  // The dent of the attached tip: the closest surface point, -gap and the MD contact radius.
  bool indentation(TipIndentation& out) const noexcept override {
    if (!tip_.output.md.attached) return false;
    const TipInteractionOutput& t = tip_.output;
    out = TipIndentation{t.q_S.x(), t.q_S.y(), -t.gap, t.contact_radius};
    return true;
  }

  // Setup: another surface (validated as in the constructor); the closest
  // point search restarts there.
  void set_surface(const surface::HeightMap& map);
  // Setup: back to rest at fine position p_fine [m] (S axes), fresh contact
  // state, the seed restarted, the fault and counters cleared; the flexural
  // mode (when on) at rest in the quasi-static equilibrium found there.
  void reset(const Vec3& p_fine = Vec3::Zero());
  // Setup: place the flexural mode at deflection xi [m] (n_b . u, > 0
  // towards the sample) and rate [m/s], e.g. a plucked cantilever for a
  // ring-down. Throws InvalidParameter ("cantilever_mode.enabled" when the
  // mode is off, "deflection", "velocity" when not finite).
  void set_mode_state(double deflection, double velocity);
  // Setup: objects the tip pushes (docs/slave.md, "Objects"); nullptr
  // detaches them. Builds one tip-object Maugis-Dugdale pair per material
  // and radius in the world (R* = R_t R_p / (R_t + R_p), the tip's E and nu
  // and the object's, w from the combined Hamaker constant, the tip's z0).
  // The world must outlive the slave or be detached. Throws InvalidParameter
  // ("cantilever_mode.enabled": objects need the quasi-static cantilever;
  // "objects.tip_radius" when it is not the interaction's contact radius).
  void attach_objects(objects::ObjectWorld* world);
  const objects::ObjectWorld* objects() const noexcept { return world_; }

  // Real-time: send the coarse stage towards `target` in S [m] (clamped to its range).
  void move_coarse(const Vec3& target) noexcept;

  const SimulatedAfmParameters& parameters() const noexcept { return p_; }
  const physics::Cantilever& cantilever() const noexcept { return cantilever_; }
  const PiezoStage& stage() const noexcept { return stage_; }
  const TipInteraction& interaction() const noexcept { return interaction_; }
  // The flexural mode, or null for the quasi-static cantilever.
  const CantileverMode* mode() const noexcept { return mode_ ? &*mode_ : nullptr; }
  const ForceSensor& sensor() const noexcept { return sensor_; }
  SimulatedAfmTruth truth() const noexcept;

 private:
  void substep(double h) noexcept;
  // The step's reading from the mean of its substeps' deflections (bridge, noise, ADC, estimate).
  void sense(double dt) noexcept;
  void solve_object_contact(double h) noexcept;
  void push_object(const objects::ObjectContact& contact, double h) noexcept;
  // Solves the contact with `c` for its normal force [N] (returned, with the
  // law's slope) and the tip's friction on the object (object_.friction_S).
  ForceAt settle_object(const objects::ObjectContact& c, bool again) noexcept;
  // Makes f_n n + friction [N] the object's force on the tip, the deflection
  // following; then the stick's anchor follows the tip where it slips.
  void apply_object_force(double f_n, const Vec3& n, const Vec3& friction) noexcept;
  // Moves the anchor with the object's material point a push moved from
  // `before` (the object's state then) [m].
  void carry_anchor(const objects::ObjectState& before, std::uint32_t object) noexcept;
  double attached_gap_for(const AdhesiveContact& contact, double target, double start, bool meniscus) const noexcept;
  std::size_t object_model(std::uint16_t material, double radius) const noexcept;

  struct ObjectContactModel {
    std::uint16_t material;
    double radius;  // the object's [m]
    AdhesiveContact contact;
    // Mindlin's tangential stiffness per contact radius, 8 G*, with
    // 1/G* = (2 - nu1)/G1 + (2 - nu2)/G2 [Pa] (Johnson, Contact Mechanics, eq. 7.39)
    double tangential_stiffness_per_radius;
  };

  SimulatedAfmParameters p_;
  physics::Cantilever cantilever_;
  std::optional<CantileverMode> mode_;
  PiezoStage stage_;
  TipInteraction interaction_;
  ForceSensor sensor_;
  const surface::HeightMap* map_;
  PiezoStageState stage_state_;
  TipInteractionState tip_;
  CantileverModeState mode_state_;
  TipCoupling coupling_;      // the mode's view of the tip for the substep in use
  double coupling_h_ = -1.0;  // substep [s] coupling_.compliance was built for
  Rng rng_;
  control::StageCommand cmd_;
  Vec3 setpoint_ = Vec3::Zero();  // rate-limited fine setpoint [m]
  double x_hold_ = 0.0;           // decoupled mode: the held fine x [m]
  double fault_z_ = 0.0;          // fine z setpoint when the fault latched [m]
  double max_force_ = 0.0;        // Fz_max in use [N]
  SlaveReading reading_;
  SlaveStatus status_;
  std::uint32_t pending_flags_ = 0;  // command() flags carried into the next step
  objects::ObjectWorld* world_ = nullptr;
  std::vector<ObjectContactModel> object_models_;
  ObjectTipContact object_;
  double deflection_ = 0.0;           // the last substep's true d_theta [m]
  double lateral_deflection_ = 0.0;   // ... and d_y [m]
  Vec3 split_normal_{0.0, 0.0, 1.0};  // ... and the normal its deflection is split along [-]
  // Sums of the step's substep deflections [m]: the reading is their mean,
  // the integrate-and-dump anti-aliasing of a reading taken every dt.
  double deflection_sum_ = 0.0;
  double lateral_deflection_sum_ = 0.0;
  bool time_force_ = false;     // time this substep's force calculation
  std::int64_t force_ns_ = -1;  // the last one timed [ns]
};

}  // namespace telenano::slave
