#include "telenano/objects/scene.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "segment_geometry.hpp"
#include "telenano/core/error.hpp"
#include "telenano/physics/materials.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::objects {
namespace {

// Throws naming the file, the object and the key.
[[noreturn]] void fail(std::string_view where, const std::string& object, std::string_view key, double value,
                       std::string_view rule) {
  throw InvalidParameter(fmt::format("{}: {}: {}", where, object, key), value, rule);
}

void check_size(std::string_view where, const std::string& object, double radius) {
  if (!(std::isfinite(radius) && radius > 0.0)) fail(where, object, "radius", radius, "must be finite and > 0 [m]");
}

void check_material(std::string_view where, const std::string& object, const std::string& name) {
  std::string known;
  for (const physics::Material& m : physics::materials()) {
    if (m.name == name) return;
    known += fmt::format("{}{}", known.empty() ? "" : ", ", m.name);
  }
  throw InvalidParameter(fmt::format("{}: {}: material", where, object), name, "unknown; known materials: " + known);
}

void check_point(std::string_view where, const std::string& object, const char* kx, const char* ky, const Vec3& p,
                 const SceneArea& a) {
  const std::string rule_x = fmt::format("must lie in the scan, [{:g}, {:g}] m", a.x_min, a.x_max);
  const std::string rule_y = fmt::format("must lie in the scan, [{:g}, {:g}] m", a.y_min, a.y_max);
  if (!(p.x() >= a.x_min && p.x() <= a.x_max)) fail(where, object, kx, p.x(), rule_x);
  if (!(p.y() >= a.y_min && p.y() <= a.y_max)) fail(where, object, ky, p.y(), rule_y);
}

// Height of the centre of a sphere of radius R over (x, y) [m] when lowered
// onto the map until it first touches a sample (or the bilinear surface
// under its centre, for a sphere smaller than a pixel).
double resting_centre_z(const surface::HeightMap& m, double x, double y, double R) noexcept {
  double z = surface::sample_bilinear(m, x, y).z + R;
  const double dx = m.dx(), dy = m.dy();
  const auto clamp_index = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n - 1)));
  };
  const std::size_t c0 = clamp_index(std::floor((x - R) / dx - 0.5), m.xres);
  const std::size_t c1 = clamp_index(std::ceil((x + R) / dx - 0.5), m.xres);
  const double yres = static_cast<double>(m.yres);
  const std::size_t r0 = clamp_index(std::floor(yres - 0.5 - (y + R) / dy), m.yres);
  const std::size_t r1 = clamp_index(std::ceil(yres - 0.5 - (y - R) / dy), m.yres);
  for (std::size_t r = r0; r <= r1; ++r) {
    const double py = m.y_of_row(r) - y;
    for (std::size_t c = c0; c <= c1; ++c) {
      const double px = m.x_of_col(c) - x;
      const double d2 = px * px + py * py;
      if (d2 < R * R) z = std::max(z, m.at(r, c) + std::sqrt(R * R - d2));
    }
  }
  return z;
}

// Closest distance between segments p0..p1 and q0..q1 [m] (a point is a
// segment of length 0): the parameters s of p and t of q that minimise
// |p(s) - q(t)|, each clamped to [0, 1] in turn.
double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) noexcept {
  const geometry::SegmentPair cp = geometry::closest_between_segments(p0, p1, q0, q1);
  return (cp.q - cp.p).norm();
}

struct Body {
  std::string name;
  Vec3 a, b;  // axis (a == b for a sphere) [m]
  double radius;
  std::size_t chain;  // joined rods share it (their joints touch by design); spheres: their own
};

}  // namespace

std::string object_name(std::string_view kind, std::size_t index, std::size_t count) {
  return fmt::format("{} {} of {}", kind, index + 1, count);
}

void add_object(Scene& scene, ObjectKind kind, const Vec3& end0_S, const Vec3& end1_S, double radius,
                std::string material, bool joined) {
  if (kind == ObjectKind::kSphere) {
    scene.spheres.push_back({end0_S, radius, std::move(material)});
  } else {
    scene.rods.push_back({end0_S, end1_S, radius, std::move(material), joined && !scene.rods.empty()});
  }
}

SceneArea area_of(const surface::HeightMap& m) noexcept { return {0.0, m.xreal, 0.0, m.yreal}; }

void validate(const Scene& scene, const SceneArea& area, std::string_view where) {
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    const Sphere& s = scene.spheres[i];
    const std::string name = object_name("sphere", i, scene.spheres.size());
    check_size(where, name, s.radius);
    check_point(where, name, "x", "y", s.centre_S, area);
    check_material(where, name, s.material);
  }
  for (std::size_t i = 0; i < scene.rods.size(); ++i) {
    const Rod& r = scene.rods[i];
    const std::string name = object_name("rod", i, scene.rods.size());
    check_size(where, name, r.radius);
    check_point(where, name, "x0", "y0", r.end0_S, area);
    check_point(where, name, "x1", "y1", r.end1_S, area);
    const double length = (r.end1_S - r.end0_S).head<2>().norm();
    if (!(length > 2.0 * r.radius))
      fail(where, name, "x1", r.end1_S.x(),
           fmt::format("the rod must be longer than its diameter, {:g} m", 2 * r.radius));
    check_material(where, name, r.material);
    if (r.joined) {
      if (i == 0) fail(where, name, "joined", 1.0, "the first rod has no rod before it to join");
      const Rod& before = scene.rods[i - 1];
      if ((before.end1_S - r.end0_S).head<2>().norm() > kJoinTolerance * std::max(length, 1e-12))
        fail(where, name, "joined", r.end0_S.x(), "x0, y0 must be the end x1, y1 of the rod before it");
      if (before.radius != r.radius || before.material != r.material)
        fail(where, name, "joined", r.radius, "a joined rod has the radius and material of the rod before it");
    }
  }
}

void rest_on(Scene& scene, const surface::HeightMap& substrate, std::string_view where) {
  substrate.validate("substrate");
  for (Sphere& s : scene.spheres)
    s.centre_S.z() = resting_centre_z(substrate, s.centre_S.x(), s.centre_S.y(), s.radius);
  for (std::size_t i = 0; i < scene.rods.size(); ++i) {
    Rod& r = scene.rods[i];
    r.end0_S.z() = resting_centre_z(substrate, r.end0_S.x(), r.end0_S.y(), r.radius);
    r.end1_S.z() = resting_centre_z(substrate, r.end1_S.x(), r.end1_S.y(), r.radius);
    if (r.joined && i > 0) r.end0_S = scene.rods[i - 1].end1_S;  // one joint, one point
  }
  std::vector<Body> bodies;
  bodies.reserve(scene.size());
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    const Sphere& s = scene.spheres[i];
    bodies.push_back({object_name("sphere", i, scene.spheres.size()), s.centre_S, s.centre_S, s.radius, bodies.size()});
  }
  for (std::size_t i = 0; i < scene.rods.size(); ++i) {
    const Rod& r = scene.rods[i];
    const std::size_t chain = r.joined && i > 0 ? bodies.back().chain : bodies.size();
    bodies.push_back({object_name("rod", i, scene.rods.size()), r.end0_S, r.end1_S, r.radius, chain});
  }
  // Pairs sorted by their lowest x, so that each body meets only those whose
  // x extent reaches it.
  std::vector<std::size_t> order(bodies.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto x_low = [&](std::size_t i) { return std::min(bodies[i].a.x(), bodies[i].b.x()) - bodies[i].radius; };
  const auto x_high = [&](std::size_t i) { return std::max(bodies[i].a.x(), bodies[i].b.x()) + bodies[i].radius; };
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return x_low(i) < x_low(j); });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Body& p = bodies[order[k]];
    for (std::size_t l = k + 1; l < order.size() && x_low(order[l]) <= x_high(order[k]); ++l) {
      const Body& q = bodies[order[l]];
      if (q.chain == p.chain) continue;
      const double gap = segment_distance(p.a, p.b, q.a, q.b) - p.radius - q.radius;
      if (gap < -kOverlapTolerance * std::min(p.radius, q.radius)) {
        throw InvalidParameter(
            fmt::format("{}: {}", where, p.name), -gap,
            fmt::format("overlaps {} by this much [m]; objects may touch, not interpenetrate", q.name));
      }
    }
  }
}

}  // namespace telenano::objects
