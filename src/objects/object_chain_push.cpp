// ObjectWorld's rod chains: a pushed segment carries its chain, which bends
// where friction holds it and breaks at a joint past the breaking strain
// (docs/objects.md, "Bending rods").
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include "rod_chain.hpp"
#include "segment_geometry.hpp"
#include "telenano/objects/object_world.hpp"

namespace telenano::objects {
namespace {

// Newton steps per push and per settle() [-]: each push moves the tip at
// most max_step, so a few steps from the last equilibrium suffice.
constexpr int kPushSteps = 3;

Vec2 lateral(const Vec3& v) noexcept { return Vec2(v.x(), v.y()); }

// The most push P along `dir` that node k, loaded with w P, still holds
// against its elastic force F and its friction `hold` [N].
double node_holds(const Vec2& F, double hold, const Vec2& dir, double w) noexcept {
  if (!(w > 0.0)) return std::numeric_limits<double>::infinity();
  const double a = F.dot(dir);
  const double disc = a * a - F.squaredNorm() + hold * hold;
  if (disc < 0.0) return 0.0;
  return std::max(0.0, (-a + std::sqrt(disc)) / w);
}

// The chain of `ids` (head first) as the solver sees it, its friction from
// the substrate alone [N].
chain::Chain chain_of(std::span<const ObjectState> objects, std::span<const std::uint32_t> ids) noexcept {
  chain::Chain c;
  const std::size_t n = ids.size();
  const ObjectState& o = objects[ids[0]];
  c.segments = n;
  c.bending_stiffness = o.youngs_modulus * o.second_moment;
  c.axial_stiffness = o.youngs_modulus * std::numbers::pi * o.radius * o.radius;  // inextensible in effect
  const double fpl = o.friction * substrate_load(o.weight, o.adhesion, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const ObjectState& s = objects[ids[k]];
    c.x[k] = lateral(s.end0_S);
    c.rest[k] = s.rest_length;
    c.hold[k] += 0.5 * fpl * s.rest_length;
    c.hold[k + 1] += 0.5 * fpl * s.rest_length;
  }
  c.x[n] = lateral(objects[ids[n - 1]].end1_S);
  return c;
}

}  // namespace

void ObjectWorld::place_chain(const chain::Chain& c) noexcept {
  for (std::size_t k = 0; k < chain_ids_.size(); ++k) {
    ObjectState& s = objects_[chain_ids_[k]];
    const Vec3 old0 = s.end0_S, old1 = s.end1_S;
    s.end0_S.head<2>() = c.x[k];
    s.end1_S.head<2>() = c.x[k + 1];
    rest(s, old0, old1);
    if (s.end0_S != old0 || s.end1_S != old1) {
      reindex(chain_ids_[k]);
      touch(chain_ids_[k]);
    }
  }
}

bool ObjectWorld::collect_chain(std::uint32_t id) noexcept {
  std::uint32_t head = id;
  for (std::size_t k = 0; objects_[head].chain_prev != kNoObject; ++k) {
    if (k >= chain::kMaxSegments) return false;
    head = objects_[head].chain_prev;
  }
  chain_ids_.clear();
  for (std::uint32_t s = head; s != kNoObject; s = objects_[s].chain_next) {
    if (chain_ids_.size() >= chain::kMaxSegments) return false;
    chain_ids_.push_back(s);
  }
  return true;
}

void ObjectWorld::shift_chain(std::uint32_t id, const Vec3& shift_S) noexcept {
  if (!collect_chain(id)) return;
  for (const std::uint32_t s : chain_ids_) {
    shift(objects_[s], shift_S);
    reindex(s);
    touch(s);
  }
}

void ObjectWorld::push_chain(std::uint32_t id, const Vec3& f, const Vec3& tip_centre,
                             const PushResponse& how) noexcept {
  if (!collect_chain(id)) {
    push_rod(id, f, tip_centre, how);  // (cannot happen: chains are built at most kMaxSegments long)
    return;
  }
  const std::size_t n = chain_ids_.size();
  const ObjectState& o = objects_[id];
  std::size_t j = 0;
  while (chain_ids_[j] != id) ++j;
  // The chain's nodes, its friction and its stiffness.
  chain::Chain c = chain_of(objects_, chain_ids_);
  const double r = o.radius;
  double L = 0.0;
  for (std::size_t k = 0; k < n; ++k) L += c.rest[k];
  // The push: across the pushed segment, at q, shared by its two nodes.
  const Vec3 q = geometry::closest_on_segment(o.end0_S, o.end1_S, tip_centre);
  const Vec3 normal = (tip_centre - q).norm() > 0.0 ? Vec3((tip_centre - q).normalized()) : Vec3(0.0, 0.0, 1.0);
  const Vec2 axis = c.x[j + 1] - c.x[j];
  const double seg = axis.norm();
  const Vec2 u = seg > 0.0 ? Vec2(axis / seg) : Vec2(1.0, 0.0);
  const double t = seg > 0.0 ? std::clamp((lateral(q) - c.x[j]).dot(u) / seg, 0.0, 1.0) : 0.5;
  const Vec2 lat = lateral(f);
  const Vec2 p_vec = lat - lat.dot(u) * u;
  const double P = p_vec.norm();
  const Vec2 dir = P > 0.0 ? Vec2(p_vec / P) : Vec2(-u.y(), u.x());
  // The tip's push down adds to the friction where it presses (notes A.2).
  const double down = std::max(0.0, -f.z()) * o.friction;
  c.hold[j] += (1.0 - t) * down;
  c.hold[j + 1] += t * down;
  // The load the chain holds at q now: both nodes of the pushed segment
  // against their friction and the bend's elastic force.
  const double thr = std::min(node_holds(chain::elastic_force(c, j), c.hold[j], dir, 1.0 - t),
                              node_holds(chain::elastic_force(c, j + 1), c.hold[j + 1], dir, t));
  // Where along the chain the push is, from its middle [m].
  double arc = t * seg;
  for (std::size_t k = 0; k < j; ++k) arc += c.rest[k];
  const double e = arc - 0.5 * L;
  const PushMode moving = std::abs(e) < kCentralPushFraction * L ? PushMode::kBending : PushMode::kRotating;
  double strain = 0.0;
  for (std::size_t i = 1; i < n; ++i) strain = std::max(strain, chain::joint_strain(c, i, r));
  last_.lateral_load = P;
  last_.threshold = thr;
  last_.substrate_load = substrate_load(o.weight, o.adhesion, 0.0);
  last_.strain = strain;
  last_.mode = P > 0.0 && P >= thr ? moving : PushMode::kStuck;
  if (how.dry) return;
  ObjectState& pushed = objects_[id];
  if (!(P > 0.0) || P < thr) {
    note_motion(pushed, PushMode::kStuck, false);
    return;
  }
  const double d =
      how.travel >= 0.0
          ? std::min(how.travel, p_.max_step)
          : std::clamp((P - p_.kinetic_fraction * thr) /
                           std::max(how.stiffness * (normal.x() * normal.x() + normal.y() * normal.y()), 1e-300),
                       0.0, p_.max_step);
  chain::Push push{j, t, dir, chain::pushed_coordinate(c, chain::Push{j, t, dir, 0.0}) + d};
  const Vec2 q_before = (1.0 - t) * c.x[j] + t * c.x[j + 1];
  const chain::RelaxReport rr = chain::relax(c, &push, kPushSteps);
  if (rr.moved > 0) ++counters_.chain_relaxations;
  // Back into the segments, inside the scan, z following the substrate.
  for (std::size_t k = 0; k <= n; ++k) {
    c.x[k].x() = std::clamp(c.x[k].x(), area_.x_min, area_.x_max);
    c.x[k].y() = std::clamp(c.x[k].y(), area_.y_min, area_.y_max);
  }
  place_chain(c);
  double peak = 0.0;
  std::size_t at = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const double ek = chain::joint_strain(c, k, r);
    if (ek > peak) {
      peak = ek;
      at = k;
    }
    for (const std::uint32_t side : {chain_ids_[k - 1], chain_ids_[k]}) {
      if (ek > objects_[side].peak_strain) {
        objects_[side].peak_strain = ek;
        touch(side);
      }
    }
  }
  last_.strain = std::max(last_.strain, peak);
  last_.moved = ((1.0 - t) * c.x[j] + t * c.x[j + 1] - q_before).norm();
  unsettled_ = id;
  // Past the breaking strain the chain breaks at its most strained joint (cutting).
  if (pushed.breaking_strain > 0.0 && peak > pushed.breaking_strain && at > 0) {
    ObjectState& a = objects_[chain_ids_[at - 1]];
    ObjectState& b = objects_[chain_ids_[at]];
    a.chain_next = kNoObject;
    b.chain_prev = kNoObject;
    a.mode = b.mode = PushMode::kBroken;
    a.moved_last = b.moved_last = false;
    touch(chain_ids_[at - 1]);
    touch(chain_ids_[at]);
    ++counters_.breaks;
    last_.broke = true;
    last_.mode = PushMode::kBroken;
    return;
  }
  for (std::size_t k = 0; k < n; ++k) separate_from(chain_ids_[k], Vec3(dir.x(), dir.y(), 0.0));
  note_motion(pushed, moving, last_.moved > 0.0);
}

bool ObjectWorld::relax_chain(std::uint32_t id, int newton_steps) noexcept {
  if (!objects_[id].chained() || !collect_chain(id)) return false;
  chain::Chain c = chain_of(objects_, chain_ids_);
  if (chain::relax(c, nullptr, newton_steps).moved == 0) return false;  // at rest: the bend is held
  place_chain(c);
  return true;
}

void ObjectWorld::settle() noexcept {
  if (unsettled_ == kNoObject) return;
  const std::uint32_t id = unsettled_;
  unsettled_ = kNoObject;
  if (!relax_chain(id, kPushSteps)) return;
  ++counters_.chain_relaxations;
  unsettled_ = id;  // until a solve moves nothing
}

void ObjectWorld::rest_chains() noexcept {
  constexpr int kSetupSteps = 200;  // Newton steps per chain at most [-]: setup, not a substep
  for (std::uint32_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].chain_prev == kNoObject) (void)relax_chain(i, kSetupSteps);  // each chain once, from its head
}

}  // namespace telenano::objects
