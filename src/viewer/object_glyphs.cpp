#include "telenano/viewer/object_glyphs.hpp"

#include <algorithm>

#include "telenano/viewer/display_frame.hpp"

namespace telenano::viewer {

std::vector<ObjectGlyph> object_glyphs(const objects::Scene& scene) {
  std::vector<ObjectGlyph> out;
  out.reserve(scene.size());
  for (const objects::Sphere& s : scene.spheres) out.push_back({s.centre_S, s.centre_S, s.radius, false});
  for (const objects::Rod& r : scene.rods) out.push_back({r.end0_S, r.end1_S, r.radius, false});
  return out;
}

double auto_exaggeration(const surface::HeightMap& map, const std::vector<ObjectGlyph>& objects) {
  auto [lo, hi] = map.z_range();
  for (const ObjectGlyph& o : objects) hi = std::max(hi, std::max(o.a_S.z(), o.b_S.z()) + o.radius);
  const double length = std::max(map.xreal, map.yreal);
  return hi > lo ? kAutoRelief * length / (hi - lo) : make_display_frame(map).exaggeration;
}

}  // namespace telenano::viewer
