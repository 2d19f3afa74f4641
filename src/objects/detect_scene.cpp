// detected_scene (detect.hpp): the detected particles as a valid scene of
// spheres resting on the filled substrate, overlaps resolved by shrinking.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "telenano/objects/detect.hpp"
#include "telenano/physics/materials.hpp"

namespace telenano::objects {
namespace {

// The centre of one sphere resting alone on the substrate [m].
Vec3 rest_alone_scene(const Sphere& s, const surface::HeightMap& substrate) {
  Scene one;
  one.spheres.push_back(s);
  rest_on(one, substrate, "detected scene");
  return one.spheres.front().centre_S;
}

// How much spheres a and b interpenetrate [m] (< 0: a gap).
double overlap_scene(const Sphere& a, const Sphere& b) {
  return a.radius + b.radius - (a.centre_S - b.centre_S).norm();
}

}  // namespace

DetectedScene detected_scene(const Detection& d, const surface::HeightMap& substrate, const std::string& material) {
  physics::material(material);  // throws for an unknown name
  DetectedScene out;
  std::vector<Sphere> spheres;
  std::vector<bool> kept(d.particles.size(), true);
  for (const DetectedParticle& p : d.particles) {
    Sphere s;
    s.centre_S = Vec3(p.x, p.y, 0.0);
    s.radius = p.radius;
    s.material = material;
    s.centre_S = rest_alone_scene(s, substrate);
    spheres.push_back(s);
  }
  double r_max = 0.0;
  for (const Sphere& s : spheres) r_max = std::max(r_max, s.radius);
  std::vector<std::size_t> order(spheres.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return spheres[a].centre_S.x() < spheres[b].centre_S.x() ||
           (spheres[a].centre_S.x() == spheres[b].centre_S.x() && a < b);
  });
  // Shrinking a sphere lowers it inside its old volume: it never makes a new
  // overlap, so one pass over the pairs settles them all.
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (std::size_t l = k + 1; l < order.size(); ++l) {
      const std::size_t i = order[k], j = order[l];
      if (spheres[j].centre_S.x() - spheres[i].centre_S.x() > spheres[i].radius + r_max) break;
      if (!kept[i] || !kept[j]) continue;
      const double allowed = 0.5 * kOverlapTolerance * std::min(spheres[i].radius, spheres[j].radius);
      if (overlap_scene(spheres[i], spheres[j]) <= allowed) continue;
      const bool i_smaller = spheres[i].radius < spheres[j].radius || (spheres[i].radius == spheres[j].radius && i > j);
      const std::size_t small = i_smaller ? i : j, large = i_smaller ? j : i;
      Sphere& s = spheres[small];
      const double r0 = s.radius, over0 = overlap_scene(s, spheres[large]);
      for (int step = 0; step < 40 && overlap_scene(s, spheres[large]) > allowed && kept[small]; ++step) {
        s.radius -= std::max(overlap_scene(s, spheres[large]), 0.25 * allowed);
        if (!(s.radius > 0.1 * d.particles[small].radius)) {
          kept[small] = false;
          break;
        }
        s.centre_S = rest_alone_scene(s, substrate);
      }
      if (kept[small] && overlap_scene(s, spheres[large]) > allowed) kept[small] = false;
      if (kept[small]) {
        out.notes.push_back(
            fmt::format("particle {}: radius {:.3g} nm -> {:.3g} nm, to touch particle {} (overlap {:.3g} nm)",
                        small + 1, r0 * 1e9, s.radius * 1e9, large + 1, over0 * 1e9));
      } else {
        out.notes.push_back(fmt::format("particle {}: dropped, it lies inside particle {} (overlap {:.3g} nm)",
                                        small + 1, large + 1, over0 * 1e9));
      }
    }
  }
  for (std::size_t i = 0; i < spheres.size(); ++i)
    if (kept[i]) out.scene.spheres.push_back(spheres[i]);
  validate(out.scene, area_of(substrate), "detected scene");
  rest_on(out.scene, substrate, "detected scene");
  return out;
}

}  // namespace telenano::objects
