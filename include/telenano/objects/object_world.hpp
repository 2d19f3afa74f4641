// The objects' live states while the tip pushes them: spheres and rods (rigid
// capsules that rotate about their friction pivot, record their peak bending
// strain and break in two) on the substrate, found near the tip through a
// uniform grid, moved by the quasi-static statics of pushing.hpp without
// interpenetrating, inside the scan, resting on the substrate.
// docs/objects.md ("Pushing") has the model.
//
// Setup (the constructor) allocates and throws; every other non-const call
// marked noexcept is real-time safe (no allocation, lock or I/O): the slave
// calls contact_near() and push() in its substeps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "telenano/core/math.hpp"
#include "telenano/objects/pushing.hpp"
#include "telenano/objects/scene.hpp"
#include "telenano/objects/spatial_grid.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::objects {
namespace chain {
struct Chain;
}

inline constexpr std::uint32_t kNoObject = 0xffffffffu;

struct ObjectWorldParameters {
  // The tip: the paper's 30 nm silicon probe (slave::AdhesiveContactParameters).
  double tip_radius = 30e-9;        // [m], > 0
  std::string tip_material = "Si";  // a physics::material() name
  // What the objects lie on: the paper's silicon sample.
  std::string substrate_material = "Si";
  bool gravity = true;  // m g in N_s (9.81 m/s^2); ~1e-8 of the adhesion for a 25 nm gold sphere
  // Critical rolling distance xi / R_p [-]: Sumer & Sitti's PS spheres on
  // glass, xi = 42 / 84 / 128 nm at R_p = 5 / 10 / 15 um, i.e. 0.0085 R_p,
  // extrapolated to nanoparticles (unverified there; notes A.1).
  double rolling_distance_per_radius = 0.0085;
  // mu_t, tip on object, in the rolling threshold [-]: the slave's Si/Si 0.3.
  double tip_friction = 0.3;
  // Friction of an object whose material has none in the table [-]: 0.3, as above.
  double default_friction = 0.3;
  // Kinetic over static threshold [-], in (0, 1]: 1 (the table gives one
  // coefficient, no static value); < 1 gives stick-slip (notes A.1).
  double kinetic_fraction = 1.0;
  // Pieces reserved for breaking rods [-]: when used up, a rod past its
  // breaking strain stays whole (counted).
  std::size_t rod_piece_capacity = 64;
  // Rods as chains of elastic beam segments (docs/objects.md, "Bending
  // rods"): a rod longer than this is n = ceil(L / this) equal segments (at
  // most 12) [m], >= 0; 0: every rod one rigid capsule. 50 nm: ten segments
  // along the 500 nm tubes Falvo et al. (Nature 389:582, 1997) bent.
  double rod_segment_length = 50e-9;
  double max_step = 1e-9;       // largest move of a pushed object in one push() [m], > 0
  double search_range = 20e-9;  // largest gap contact_near() reports [m], > 0
};

// One object's live state, frame S [m].
struct ObjectState {
  ObjectKind kind = ObjectKind::kSphere;
  Vec3 end0_S = Vec3::Zero();  // a sphere's centre; a rod's axis end
  Vec3 end1_S = Vec3::Zero();  // = end0_S for a sphere
  double radius = 0.0;         // [m]
  std::uint16_t material = 0;  // index in physics::materials()
  PushMode mode = PushMode::kStuck;
  PushMode moving_mode = PushMode::kStuck;  // how it moved the last time it moved
  // The least lateral load of a push (away from the tip) that moved it [N]:
  // its break-away load; 0 until a push moved it.
  double break_away_load = 0.0;
  bool moved_last = false;        // the last push() moved it
  std::uint32_t slip_events = 0;  // stuck -> moving transitions
  double peak_strain = 0.0;       // largest bending strain seen (rods) [-]
  // Derived at setup (pieces inherit them):
  double friction = 0.0;         // mu_s on the substrate [-]
  double weight = 0.0;           // m g [N]; a rod: per length [N/m]
  double adhesion = 0.0;         // pull-off from the substrate [N]; a rod: per length [N/m]
  double reduced_modulus = 0.0;  // E* with the substrate [Pa]
  double youngs_modulus = 0.0;   // [Pa]
  double second_moment = 0.0;    // section I [m^4] (rods)
  double breaking_strain = 0.0;  // [-]; 0: does not break
  // A rod segment's chain: its neighbours (kNoObject at a free end) and the
  // length it has unbent [m].
  std::uint32_t chain_prev = kNoObject;
  std::uint32_t chain_next = kNoObject;
  std::uint32_t chain = kNoObject;  // the rod it was cut from (its first segment's id); pieces keep it
  double rest_length = 0.0;

  bool chained() const noexcept { return chain_prev != kNoObject || chain_next != kNoObject; }

  Vec3 centre_S() const noexcept { return 0.5 * (end0_S + end1_S); }
  double length() const noexcept { return (end1_S - end0_S).norm(); }
};

// The object nearest the tip as the slave's contact sees it.
struct ObjectContact {
  std::uint32_t object = kNoObject;  // kNoObject: none within search_range
  Vec3 point_S = Vec3::Zero();       // closest point on the object's axis [m]
  Vec3 normal_S{0.0, 0.0, 1.0};      // unit, from point_S towards the tip centre [-]
  double gap = 0.0;                  // |c_t - point| - R_t - r [m]
  double radius = 0.0;               // the object's radius [m]
  std::uint16_t material = 0;        // its material index
};

// What the last push() decided.
struct PushReport {
  std::uint32_t object = kNoObject;
  PushMode mode = PushMode::kStuck;  // the motion chosen (kStuck: it stayed)
  double lateral_load = 0.0;         // the load the threshold is compared with [N]
  double threshold = 0.0;            // static threshold of the lowest mode [N]
  double substrate_load = 0.0;       // N_s [N]; a rod: per length [N/m]
  SphereThresholds sphere{0.0, 0.0, 0.0};
  double strain = 0.0;  // a rod's bending strain under this load [-]
  double moved = 0.0;   // how far the pushed point moved [m]
  bool broke = false;   // a rod broke
};

// Never reset.
struct ObjectWorldCounters {
  std::uint64_t pushes = 0;
  std::uint64_t moves = 0;               // pushes that moved the object
  std::uint64_t slip_events = 0;         // all objects' stuck -> moving transitions
  std::uint64_t breaks = 0;              // rods broken in two
  std::uint64_t capacity_exhausted = 0;  // breaks refused: no piece left
  std::uint64_t unsplittable = 0;        // breaks refused: too short to give two rods
  std::uint64_t neighbour_moves = 0;     // objects moved by an overlapping neighbour
  std::uint64_t chain_truncated = 0;     // overlap resolutions cut short (queue full)
  std::uint64_t edge_clamps = 0;         // moves stopped by the scan's edge
  std::uint64_t chain_relaxations = 0;   // chain solves that moved a node
};

// One object for display and recording (plain, fixed size).
struct ObjectSnapshotEntry {
  ObjectKind kind = ObjectKind::kSphere;
  PushMode mode = PushMode::kStuck;
  std::uint16_t material = 0;
  Vec3 end0_S = Vec3::Zero();
  Vec3 end1_S = Vec3::Zero();
  double radius = 0.0;
  double peak_strain = 0.0;
};

class ObjectWorld {
 public:
  // Setup: from a scene rest_on() `substrate` has placed, which the world
  // keeps a pointer to (it must outlive the world). Throws InvalidParameter
  // naming "tip_radius", "tip_material", "substrate_material",
  // "rolling_distance_per_radius", "tip_friction", "default_friction",
  // "kinetic_fraction", "max_step", "search_range", or the object
  // ("sphere 2 of 3: material") when its material is unknown.
  ObjectWorld(const Scene& rested, const surface::HeightMap& substrate, const ObjectWorldParameters& params);

  const ObjectWorldParameters& parameters() const noexcept { return p_; }
  std::size_t size() const noexcept { return objects_.size(); }
  std::size_t capacity() const noexcept { return objects_.capacity(); }
  std::span<const ObjectState> objects() const noexcept { return objects_; }
  const ObjectState& object(std::size_t i) const noexcept { return objects_[i]; }
  const SpatialGrid& grid() const noexcept { return grid_; }
  const SceneArea& area() const noexcept { return area_; }
  // Largest half length plus radius of any object [m].
  double max_reach() const noexcept { return max_reach_; }
  // Increments whenever an object moves, changes mode or breaks.
  std::uint64_t version() const noexcept { return version_; }
  // Real-time: the objects that moved, changed mode, bent further or broke
  // (both pieces) since the last clear_changes(), each once, in the order of
  // their first change; what the session records and publishes.
  std::span<const std::uint32_t> changes() const noexcept { return changed_; }
  void clear_changes() noexcept;
  const ObjectWorldCounters& counters() const noexcept { return counters_; }
  const PushReport& last_push() const noexcept { return last_; }

  // Real-time: the object nearest the tip sphere centred at tip_centre_S [m]
  // (sphere-sphere: along the centre line; a rod: from the closest point of
  // its axis), or none within search_range.
  ObjectContact contact_near(const Vec3& tip_centre_S) const noexcept;

  // Real-time: the tip at tip_centre_S [m] pushes `object` with
  // force_on_object_S [N] over dt [s]; load_stiffness [N/m] is how fast the
  // normal load falls as the object moves away along the contact normal (the
  // tip's compliance in series with the contact's). Below the static
  // threshold the object stays; past it, it moves until the load would fall
  // to the kinetic threshold (at most max_step), then sticks again; neighbours
  // it overlaps are pushed out along the line between them.
  const PushReport& push(std::uint32_t object, const Vec3& force_on_object_S, const Vec3& tip_centre_S, double dt,
                         double load_stiffness) noexcept;
  // Real-time: what push() decides for this load (thresholds, mode, load,
  // strain), without moving or changing anything but last_push().
  const PushReport& assess(std::uint32_t object, const Vec3& force_on_object_S, const Vec3& tip_centre_S) noexcept;
  // Real-time: push() with the pushed point's travel along the push given
  // [m] (at most max_step), for a caller that solved its contact for the load
  // to fall to the kinetic threshold; below the static threshold the object
  // stays, as with push().
  const PushReport& push_by(std::uint32_t object, const Vec3& force_on_object_S, const Vec3& tip_centre_S,
                            double travel) noexcept;

  // Real-time: lets the rod chain last pushed come to rest with the tip gone
  // (its nodes slide where the bend's force exceeds their friction; the
  // rest of the bend stays, held). Cheap once it is at rest.
  void settle() noexcept;

  // Real-time: copies up to out.size() objects; returns how many.
  std::size_t snapshot(std::span<ObjectSnapshotEntry> out) const noexcept;

 private:
  // How push(), push_by() and assess() respond: the load's stiffness for the
  // linear slip estimate, or the travel given (>= 0), or nothing moved (dry).
  struct PushResponse {
    double stiffness = 0.0;  // [N/m]
    double travel = -1.0;    // [m]; < 0: from the stiffness
    bool dry = false;
  };
  const PushReport& respond(std::uint32_t object, const Vec3& force, const Vec3& tip_centre,
                            const PushResponse& how) noexcept;
  void push_sphere(ObjectState& o, const Vec3& force, const Vec3& tip_centre, const PushResponse& how) noexcept;
  void push_rod(std::uint32_t id, const Vec3& force, const Vec3& tip_centre, const PushResponse& how) noexcept;
  bool break_rod(std::uint32_t id, const Vec3& at_S) noexcept;
  // A chained rod segment (object_chain_push.cpp).
  void push_chain(std::uint32_t id, const Vec3& force, const Vec3& tip_centre, const PushResponse& how) noexcept;
  // The chain through `id`, head first, into chain_ids_; false if it is longer than a chain can be.
  bool collect_chain(std::uint32_t id) noexcept;
  void shift_chain(std::uint32_t id, const Vec3& shift_S) noexcept;
  // The chain through `id` with the tip gone: its nodes slide where the
  // bend's force exceeds their friction. True when one moved.
  bool relax_chain(std::uint32_t id, int newton_steps) noexcept;
  // Setup: lets every chain come to rest (a scene's bent tube whose bend
  // friction cannot hold springs back until it can).
  void rest_chains() noexcept;
  // Puts chain_ids_' segments where the solved chain has its nodes.
  void place_chain(const chain::Chain& c) noexcept;
  // Moves o by the lateral shift [m], z following the substrate, inside the area.
  void shift(ObjectState& o, const Vec3& shift_S) noexcept;
  void rest(ObjectState& o, const Vec3& old0, const Vec3& old1) noexcept;
  void reindex(std::uint32_t id) noexcept;
  void separate_from(std::uint32_t id, const Vec3& push_dir) noexcept;
  void note_motion(ObjectState& o, PushMode mode, bool moved) noexcept;
  // Counts a change of object `id` (version and change list).
  void touch(std::uint32_t id) noexcept;

  ObjectWorldParameters p_;
  const surface::HeightMap* map_;
  SceneArea area_{0.0, 0.0, 0.0, 0.0};
  std::vector<ObjectState> objects_;  // capacity fixed at setup
  SpatialGrid grid_;
  std::vector<std::uint32_t> queue_;      // overlap resolution work list, capacity fixed
  std::vector<std::uint32_t> near_;       // one object's neighbours, capacity fixed
  std::vector<std::uint32_t> changed_;    // changes(), capacity: every object
  std::vector<std::uint8_t> is_changed_;  // per object: in changed_ [0/1]
  std::vector<std::uint32_t> chain_ids_;  // one chain's segments, capacity fixed
  std::uint32_t unsettled_ = kNoObject;   // a segment of the chain last pushed, until it is at rest
  double max_reach_ = 0.0;
  std::uint64_t version_ = 0;
  ObjectWorldCounters counters_;
  PushReport last_;
};

}  // namespace telenano::objects
