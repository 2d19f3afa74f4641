#include "telenano/objects/object_world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rod_chain.hpp"
#include "segment_geometry.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/physics/contact_hertz_dmt_jkr.hpp"
#include "telenano/physics/materials.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::objects {
namespace {

constexpr double kStandardGravity = 9.80665;  // [m/s^2]
// Overlap resolution work list per push [-]: a chain longer than this stops (counted).
constexpr std::size_t kChainCapacity = 256;
// How many segments a rod of length L [m] becomes.
std::size_t segments_for(double L, const ObjectWorldParameters& p) noexcept {
  if (!(p.rod_segment_length > 0.0)) return 1;
  return std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(L / p.rod_segment_length - 1e-9)), 1,
                                 chain::kMaxSegments);
}

std::uint16_t material_index(const std::string& name, const std::string& what) {
  const auto all = physics::materials();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].name == name) return static_cast<std::uint16_t>(i);
  }
  try {
    (void)physics::material(name);
  } catch (const InvalidParameter& e) {
    throw e.renamed(what);
  }
  throw InvalidParameter(what, name, "unknown material");
}

const ObjectWorldParameters& checked_world(const ObjectWorldParameters& p) {
  require_positive("tip_radius", p.tip_radius);
  require_non_negative("rolling_distance_per_radius", p.rolling_distance_per_radius);
  require_non_negative("tip_friction", p.tip_friction);
  require_non_negative("default_friction", p.default_friction);
  if (!(p.kinetic_fraction > 0.0 && p.kinetic_fraction <= 1.0)) {
    throw InvalidParameter("kinetic_fraction", p.kinetic_fraction, "must be in (0, 1]");
  }
  require_positive("max_step", p.max_step);
  require_positive("search_range", p.search_range);
  require_non_negative("rod_segment_length", p.rod_segment_length);
  return p;
}

// The physics an object needs, from its material and the substrate's.
void derive(ObjectState& o, const physics::Material& m, const physics::Material& sub, const ObjectWorldParameters& p) {
  const double g = p.gravity ? kStandardGravity : 0.0;
  // Particle-substrate work of adhesion from the combined Hamaker constant
  // (Israelachvili eq. 13.16 and Sec. 13.6, as physics::materials.hpp).
  const double W = physics::work_of_adhesion_from_hamaker(physics::combined_hamaker(m.hamaker, sub.hamaker));
  o.friction = m.friction.value_or(p.default_friction);
  o.youngs_modulus = m.youngs_modulus;
  o.reduced_modulus = physics::reduced_modulus(m.elastic(), sub.elastic());
  o.breaking_strain = m.breaking_strain.value_or(0.0);
  if (o.kind == ObjectKind::kSphere) {
    const double r = o.radius;
    o.weight = m.density * 4.0 / 3.0 * std::numbers::pi * r * r * r * g;
    o.adhesion = dmt_pull_off(W, r);  // particle-flat: R* = R_p
  } else {
    const double r = o.radius;
    const double r_in = m.wall_thickness ? std::max(0.0, r - *m.wall_thickness) : 0.0;
    o.second_moment = tube_second_moment(r, r_in);
    o.weight = m.density * std::numbers::pi * (r * r - r_in * r_in) * g;
    o.adhesion = cylinder_adhesion_per_length(physics::combined_hamaker(m.hamaker, sub.hamaker), r);
  }
}

}  // namespace

ObjectWorld::ObjectWorld(const Scene& rested, const surface::HeightMap& substrate, const ObjectWorldParameters& params)
    : p_(checked_world(params)), map_(&substrate), area_(area_of(substrate)) {
  const physics::Material& sub = physics::materials()[material_index(p_.substrate_material, "substrate_material")];
  (void)material_index(p_.tip_material, "tip_material");
  std::size_t segments = 0;
  for (const Rod& r : rested.rods) segments += segments_for(r.length(), p_);
  objects_.reserve(rested.spheres.size() + segments + (rested.rods.empty() ? 0 : p_.rod_piece_capacity));
  const auto all = physics::materials();
  for (std::size_t i = 0; i < rested.spheres.size(); ++i) {
    const Sphere& s = rested.spheres[i];
    const std::string name = object_name("sphere", i, rested.spheres.size()) + ": material";
    ObjectState o;
    o.kind = ObjectKind::kSphere;
    o.end0_S = o.end1_S = s.centre_S;
    o.radius = require_positive(object_name("sphere", i, rested.spheres.size()) + ": radius", s.radius);
    o.material = material_index(s.material, name);
    derive(o, all[o.material], sub, p_);
    objects_.push_back(o);
  }
  std::size_t chain_length = 0;  // segments in the chain being built
  for (std::size_t i = 0; i < rested.rods.size(); ++i) {
    const Rod& r = rested.rods[i];
    const std::string name = object_name("rod", i, rested.rods.size()) + ": material";
    ObjectState o;
    o.kind = ObjectKind::kRod;
    o.radius = require_positive(object_name("rod", i, rested.rods.size()) + ": radius", r.radius);
    o.material = material_index(r.material, name);
    derive(o, all[o.material], sub, p_);
    // A chain of n equal segments, each joined to the next (n = 1: rigid),
    // and to the rod before when the scene joins them (a saved bent tube).
    // (rods the scene joins are the chain's segments already: one each)
    const bool joined = r.joined && i > 0;
    const bool in_chain = joined || (i + 1 < rested.rods.size() && rested.rods[i + 1].joined);
    const std::size_t n = in_chain ? 1 : segments_for(r.length(), p_);
    const auto first = static_cast<std::uint32_t>(objects_.size());
    const std::uint32_t before = joined ? first - 1 : kNoObject;
    if (joined) {
      ObjectState& b = objects_[before];
      if (b.chain == kNoObject) b.chain = before;
      b.chain_next = first;
      chain_length += n;
    } else {
      chain_length = n;
    }
    if (chain_length > chain::kMaxSegments) {
      throw InvalidParameter(object_name("rod", i, rested.rods.size()) + ": joined", static_cast<double>(chain_length),
                             fmt::format("a chain of joined rods has at most {} segments", chain::kMaxSegments));
    }
    const std::uint32_t chain_id = joined ? objects_[before].chain : (n > 1 ? first : kNoObject);
    for (std::size_t k = 0; k < n; ++k) {
      const double a = static_cast<double>(k) / static_cast<double>(n);
      const double b = static_cast<double>(k + 1) / static_cast<double>(n);
      o.end0_S = r.end0_S + a * (r.end1_S - r.end0_S);
      o.end1_S = r.end0_S + b * (r.end1_S - r.end0_S);
      o.rest_length = o.length();
      o.chain_prev = k > 0 ? first + static_cast<std::uint32_t>(k) - 1 : before;
      o.chain_next = k + 1 < n ? first + static_cast<std::uint32_t>(k) + 1 : kNoObject;
      o.chain = chain_id;
      objects_.push_back(o);
    }
  }
  for (const ObjectState& o : objects_) max_reach_ = std::max(max_reach_, 0.5 * o.length() + o.radius);
  // One cell holds every object whose reference point is within reach of
  // the tip's search disc: a query visits 3 x 3 cells.
  const double cell = std::max(max_reach_ + p_.tip_radius + p_.search_range, 1e-9);
  grid_ = SpatialGrid(area_, cell, objects_.capacity());
  for (std::size_t i = 0; i < objects_.size(); ++i) reindex(static_cast<std::uint32_t>(i));
  queue_.reserve(kChainCapacity);
  near_.reserve(objects_.capacity());
  chain_ids_.reserve(chain::kMaxSegments);
  changed_.reserve(objects_.capacity());
  is_changed_.assign(objects_.capacity(), 0);
  // A tube loaded bent comes to rest before anything runs: the start state.
  rest_chains();
  clear_changes();
  version_ = 0;
}

void ObjectWorld::reindex(std::uint32_t id) noexcept {
  const Vec3 c = objects_[id].centre_S();
  grid_.place(id, c.x(), c.y());
}

ObjectContact ObjectWorld::contact_near(const Vec3& tip_centre_S) const noexcept {
  ObjectContact best;
  if (!tip_centre_S.allFinite()) return best;
  const double Rt = p_.tip_radius;
  double best_gap = p_.search_range;
  grid_.for_each_near(tip_centre_S.x(), tip_centre_S.y(), max_reach_ + Rt + p_.search_range, [&](std::uint32_t id) {
    const ObjectState& o = objects_[id];
    const Vec3 q = geometry::closest_on_segment(o.end0_S, o.end1_S, tip_centre_S);
    const Vec3 d = tip_centre_S - q;
    const double dist = d.norm();
    const double gap = dist - Rt - o.radius;
    if (gap <= best_gap && dist > 0.0) {
      best_gap = gap;
      best = ObjectContact{id, q, d / dist, gap, o.radius, o.material};
    }
  });
  return best;
}

void ObjectWorld::rest(ObjectState& o, const Vec3& old0, const Vec3& old1) noexcept {
  // z follows the substrate: each axis end keeps its height above the
  // bilinear surface under it (the rested offset of rest_on()).
  o.end0_S.z() +=
      surface::height_bilinear(*map_, o.end0_S.x(), o.end0_S.y()) - surface::height_bilinear(*map_, old0.x(), old0.y());
  if (o.kind == ObjectKind::kSphere) {
    o.end1_S = o.end0_S;
    return;
  }
  o.end1_S.z() +=
      surface::height_bilinear(*map_, o.end1_S.x(), o.end1_S.y()) - surface::height_bilinear(*map_, old1.x(), old1.y());
}

void ObjectWorld::shift(ObjectState& o, const Vec3& shift_S) noexcept {
  const Vec3 old0 = o.end0_S, old1 = o.end1_S;
  Vec3 s(shift_S.x(), shift_S.y(), 0.0);
  // Inside the scan: the shift stops where an axis end would leave it.
  const auto limit = [&](double& ds, double a, double b, double lo, double hi) {
    const double mn = std::min(a, b), mx = std::max(a, b);
    const double want = ds;
    ds = std::clamp(ds, lo - mn, hi - mx);
    if (ds != want) ++counters_.edge_clamps;
  };
  limit(s.x(), o.end0_S.x(), o.end1_S.x(), area_.x_min, area_.x_max);
  limit(s.y(), o.end0_S.y(), o.end1_S.y(), area_.y_min, area_.y_max);
  o.end0_S += s;
  o.end1_S += s;
  rest(o, old0, old1);
}

void ObjectWorld::touch(std::uint32_t id) noexcept {
  ++version_;
  if (id < is_changed_.size() && is_changed_[id] == 0) {
    is_changed_[id] = 1;
    changed_.push_back(id);  // within the capacity reserved at setup: no allocation
  }
}

void ObjectWorld::clear_changes() noexcept {
  for (const std::uint32_t id : changed_) is_changed_[id] = 0;
  changed_.clear();
}

std::size_t ObjectWorld::snapshot(std::span<ObjectSnapshotEntry> out) const noexcept {
  const std::size_t n = std::min(out.size(), objects_.size());
  for (std::size_t i = 0; i < n; ++i) {
    const ObjectState& o = objects_[i];
    out[i] = ObjectSnapshotEntry{o.kind, o.mode, o.material, o.end0_S, o.end1_S, o.radius, o.peak_strain};
  }
  return n;
}

}  // namespace telenano::objects
