// ObjectWorld::push: the quasi-static response of a pushed sphere or rod
// (docs/objects.md, "Pushing"), and the overlap resolution between objects.
#include <algorithm>
#include <cmath>

#include "segment_geometry.hpp"
#include "telenano/objects/object_world.hpp"

namespace telenano::objects {
namespace {

// How far the pushed point moves so that the lateral load falls from `load`
// to `target` [m]: the normal load falls by load_stiffness per metre along
// the contact normal, its lateral part by load_stiffness n_xy^2 per metre of
// lateral motion. At most max_step, never negative. (The slave does not
// use this estimate: near jump-in and pull-off the adhesive law is far
// stiffer than its slope, so it solves the contact for the travel itself and
// calls push_by.)
double slip_distance(double load, double target, const Vec3& normal, double load_stiffness, double max_step) noexcept {
  const double k_lat = load_stiffness * (normal.x() * normal.x() + normal.y() * normal.y());
  if (!(k_lat > 0.0) || !std::isfinite(k_lat)) return max_step;
  return std::clamp((load - target) / k_lat, 0.0, max_step);
}

Vec3 unit_or(const Vec3& v, const Vec3& fallback) noexcept {
  const double n = v.norm();
  return n > 0.0 ? Vec3(v / n) : fallback;
}

}  // namespace

const PushReport& ObjectWorld::push(std::uint32_t object, const Vec3& force_on_object_S, const Vec3& tip_centre_S,
                                    double dt, double load_stiffness) noexcept {
  (void)dt;  // the quasi-static response does not depend on the time step
  return respond(object, force_on_object_S, tip_centre_S, PushResponse{load_stiffness, -1.0, false});
}

const PushReport& ObjectWorld::push_by(std::uint32_t object, const Vec3& force_on_object_S, const Vec3& tip_centre_S,
                                       double travel) noexcept {
  return respond(object, force_on_object_S, tip_centre_S, PushResponse{0.0, std::max(0.0, travel), false});
}

const PushReport& ObjectWorld::assess(std::uint32_t object, const Vec3& force_on_object_S,
                                      const Vec3& tip_centre_S) noexcept {
  return respond(object, force_on_object_S, tip_centre_S, PushResponse{0.0, -1.0, true});
}

const PushReport& ObjectWorld::respond(std::uint32_t object, const Vec3& force_on_object_S, const Vec3& tip_centre_S,
                                       const PushResponse& how) noexcept {
  last_ = PushReport{};
  last_.object = object;
  if (object >= objects_.size() || !force_on_object_S.allFinite() || !tip_centre_S.allFinite()) return last_;
  if (!how.dry) ++counters_.pushes;
  if (objects_[object].kind == ObjectKind::kSphere) {
    push_sphere(objects_[object], force_on_object_S, tip_centre_S, how);
    if (last_.moved > 0.0) {
      reindex(object);
      separate_from(object, force_on_object_S);
    }
  } else if (objects_[object].chained()) {
    push_chain(object, force_on_object_S, tip_centre_S, how);
  } else {
    push_rod(object, force_on_object_S, tip_centre_S, how);
  }
  return last_;
}

void ObjectWorld::note_motion(ObjectState& o, PushMode mode, bool moved) noexcept {
  if (moved) {
    ++counters_.moves;
    if (!o.moved_last) {
      ++o.slip_events;
      ++counters_.slip_events;
    }
  }
  if (moved || o.mode != mode) touch(static_cast<std::uint32_t>(&o - objects_.data()));
  if (moved) o.moving_mode = mode;
  o.mode = mode;
  o.moved_last = moved;
  last_.mode = mode;
}

void ObjectWorld::push_sphere(ObjectState& o, const Vec3& f, const Vec3& tip_centre, const PushResponse& how) noexcept {
  const Vec3 c = o.end0_S;
  const double R = o.radius;
  const Vec3 n = unit_or(tip_centre - c, Vec3(0.0, 0.0, 1.0));
  const Vec3 lat(f.x(), f.y(), 0.0);
  const double F = lat.norm();
  const double Ns = substrate_load(o.weight, o.adhesion, -f.z());
  // The push acts at the tip contact, h above the substrate contact point.
  const Vec3 arm = R * n;
  const double h = arm.z() + R;
  const double spin_arm = F > 0.0 ? std::abs(arm.x() * f.y() - arm.y() * f.x()) / F : 0.0;
  const double a_s = dmt_contact_radius(R, Ns, o.reduced_modulus);
  const SphereThresholds t{slide_threshold(o.friction, Ns),
                           roll_threshold(p_.rolling_distance_per_radius * R, Ns, h, p_.tip_friction, f.norm(), R),
                           spin_threshold(o.friction, Ns, a_s, spin_arm)};
  const double thr = lowest_sphere_threshold(t);
  last_.sphere = t;
  last_.threshold = thr;
  last_.lateral_load = F;
  last_.substrate_load = Ns;
  last_.mode = F > 0.0 && F >= thr ? lowest_sphere_mode(t) : PushMode::kStuck;
  if (how.dry) return;
  if (!(F > 0.0) || F < thr) {
    note_motion(o, PushMode::kStuck, false);
    return;
  }
  const double d = how.travel >= 0.0 ? std::min(how.travel, p_.max_step)
                                     : slip_distance(F, p_.kinetic_fraction * thr, n, how.stiffness, p_.max_step);
  const Vec3 before = o.end0_S;
  shift(o, lat / F * d);
  last_.moved = (o.end0_S - before).head<2>().norm();
  const bool moved = last_.moved > 0.0;  // not against the scan's edge
  // A push (the load away from the tip, not an adhered tip's pull) that moved it: its break-away.
  if (moved && lat.dot(c - tip_centre) > 0.0 && (o.break_away_load == 0.0 || F < o.break_away_load))
    o.break_away_load = F;
  note_motion(o, moved ? lowest_sphere_mode(t) : PushMode::kStuck, moved);
}

void ObjectWorld::push_rod(std::uint32_t id, const Vec3& f, const Vec3& tip_centre, const PushResponse& how) noexcept {
  ObjectState& o = objects_[id];
  const Vec3 axis = o.end1_S - o.end0_S;
  const double L = axis.norm();
  const Vec3 u = axis / L;
  const Vec3 u_xy = unit_or(Vec3(axis.x(), axis.y(), 0.0), Vec3(1.0, 0.0, 0.0));
  const Vec3 q = geometry::closest_on_segment(o.end0_S, o.end1_S, tip_centre);
  const Vec3 n = unit_or(tip_centre - q, Vec3(0.0, 0.0, 1.0));
  const Vec3 lat(f.x(), f.y(), 0.0);
  const Vec3 p_vec = lat - lat.dot(u_xy) * u_xy;  // the push normal to the rod
  const double P = p_vec.norm();
  const double e = (q - o.centre_S()).dot(u);
  // Friction per length f = mu (w' + f_ad' + F_z / L) (notes A.2, the tip's
  // push down spread over the rod).
  const double n_per_length = substrate_load(o.weight, o.adhesion, -f.z() / L);
  const double fpl = o.friction * n_per_length;
  const double thr = rod_rotation_threshold(fpl, L, e);
  // The bending of the load pattern the push moves the rod with: friction
  // reversing at the A.2 pivot for an off-centre push, uniform (A.3's
  // P L / 8) for a near-central one, which translates.
  const double bend_arm = std::abs(e) < kCentralPushFraction * L ? 0.0 : e;
  const double strain = rod_push_peak_strain(P, L, bend_arm, o.radius, o.youngs_modulus, o.second_moment);
  last_.lateral_load = P;
  last_.threshold = thr;
  last_.substrate_load = n_per_length;
  last_.strain = strain;
  last_.mode = !(P > 0.0) || P < thr                    ? PushMode::kStuck
               : std::abs(e) < kCentralPushFraction * L ? PushMode::kBending
                                                        : PushMode::kRotating;
  if (how.dry) return;
  if (strain > o.peak_strain) {
    o.peak_strain = strain;
    touch(id);
  }
  if (o.breaking_strain > 0.0 && strain > o.breaking_strain && break_rod(id, q)) {
    last_.broke = true;
    last_.mode = PushMode::kBroken;
    return;
  }
  if (!(P > 0.0) || P < thr) {
    note_motion(o, PushMode::kStuck, false);
    return;
  }
  const double d = how.travel >= 0.0 ? std::min(how.travel, p_.max_step)
                                     : slip_distance(P, p_.kinetic_fraction * thr, n, how.stiffness, p_.max_step);
  const Vec3 dir = p_vec / P;
  PushMode mode = PushMode::kBending;
  const Vec3 q_before = q;
  if (std::abs(e) < kCentralPushFraction * L) {
    shift(o, dir * d);
  } else {
    // Rigid rotation about the pivot on the far side of the centre (A.2).
    mode = PushMode::kRotating;
    const double c = std::copysign(1.0, e) * rod_pivot(fpl, thr);
    const Vec3 pivot = o.centre_S() + c * u;
    const Vec3 r_q = q - pivot;
    const double r_arm = std::hypot(r_q.x(), r_q.y());
    const double turn = (r_q.x() * dir.y() - r_q.y() * dir.x()) >= 0.0 ? 1.0 : -1.0;
    const double theta = r_arm > 0.0 ? turn * d / r_arm : 0.0;
    const double cs = std::cos(theta), sn = std::sin(theta);
    const auto rotate = [&](const Vec3& p) {
      const Vec3 r = p - pivot;
      return Vec3(pivot.x() + cs * r.x() - sn * r.y(), pivot.y() + sn * r.x() + cs * r.y(), p.z());
    };
    const Vec3 old0 = o.end0_S, old1 = o.end1_S;
    o.end0_S = rotate(old0);
    o.end1_S = rotate(old1);
    rest(o, old0, old1);
    shift(o, Vec3::Zero());  // back inside the scan
  }
  last_.moved = (geometry::closest_on_segment(o.end0_S, o.end1_S, tip_centre) - q_before).head<2>().norm();
  reindex(id);
  separate_from(id, dir);
  note_motion(o, mode, last_.moved > 0.0);
}

bool ObjectWorld::break_rod(std::uint32_t id, const Vec3& at_S) noexcept {
  ObjectState& o = objects_[id];
  const double L = o.length(), r = o.radius;
  const Vec3 u = (o.end1_S - o.end0_S) / L;
  // Each piece ends a radius short of the cut, so that the two caps just
  // touch, and must stay longer than its diameter.
  const double lo = 3.0 * r * (1.0 + 1e-9), hi = L - lo;
  if (!(hi > lo)) {
    ++counters_.unsplittable;
    return false;
  }
  if (objects_.size() >= objects_.capacity()) {
    ++counters_.capacity_exhausted;
    return false;
  }
  const double s = std::clamp((at_S - o.end0_S).dot(u), lo, hi);
  const Vec3 cut = o.end0_S + s * u;
  ObjectState piece = o;
  o.end1_S = cut - r * u;
  piece.end0_S = cut + r * u;
  o.mode = piece.mode = PushMode::kBroken;
  o.moved_last = piece.moved_last = false;
  objects_.push_back(piece);  // within the capacity reserved at setup: no allocation
  reindex(id);
  reindex(static_cast<std::uint32_t>(objects_.size() - 1));
  ++counters_.breaks;
  touch(id);
  touch(static_cast<std::uint32_t>(objects_.size() - 1));
  return true;
}

void ObjectWorld::separate_from(std::uint32_t id, const Vec3& push_dir) noexcept {
  // Breadth first from the pushed object: each object moved out of an
  // overlap is checked against its own neighbours in turn. Objects pushed
  // by a neighbour move rigidly with it (no friction threshold of their own).
  const Vec3 fallback = unit_or(Vec3(push_dir.x(), push_dir.y(), 0.0), Vec3(1.0, 0.0, 0.0));
  queue_.clear();
  queue_.push_back(id);
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const std::uint32_t a = queue_[head];
    const ObjectState& A = objects_[a];
    const Vec3 ca = A.centre_S();
    // Collect first: moving an object relinks the grid's lists.
    near_.clear();
    // (a rod's own segments share their joints: they touch by design)
    grid_.for_each_near(ca.x(), ca.y(), 0.5 * A.length() + A.radius + max_reach_, [&](std::uint32_t b) {
      const bool same_rod = A.chain != kNoObject && objects_[b].chain == A.chain;
      if (b != a && !same_rod && near_.size() < near_.capacity()) near_.push_back(b);
    });
    for (const std::uint32_t b : near_) {
      ObjectState& B = objects_[b];
      bool moved = false;
      for (int iter = 0; iter < 3; ++iter) {
        const geometry::SegmentPair cp = geometry::closest_between_segments(A.end0_S, A.end1_S, B.end0_S, B.end1_S);
        const Vec3 d = cp.q - cp.p;
        const double dist = d.norm();
        const double depth = A.radius + B.radius - dist;
        if (!(depth > 1e-6 * std::min(A.radius, B.radius))) break;
        const Vec3 lat(d.x(), d.y(), 0.0);
        const double l = lat.norm();
        const bool along = l > 1e-6 * dist;
        // d|d|/d(lateral) = l / dist: the lateral move that removes the depth to first order.
        const double move = std::min(depth * (along ? dist / l : 1.0), A.radius + B.radius);
        const Vec3 by = (along ? Vec3(lat / l) : fallback) * move;
        if (B.chained()) {
          shift_chain(b, by);  // a pushed tube moves whole, its joints kept
        } else {
          shift(B, by);
        }
        moved = true;
      }
      if (!moved) continue;
      reindex(b);
      ++counters_.neighbour_moves;
      touch(b);
      if (queue_.size() < queue_.capacity()) {
        queue_.push_back(b);
      } else {
        ++counters_.chain_truncated;
      }
    }
  }
}

}  // namespace telenano::objects
