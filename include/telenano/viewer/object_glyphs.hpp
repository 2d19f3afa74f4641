// The objects module's scene as the viewer draws it: one glyph a sphere, one
// a straight rod (scene.hpp's ObjectGlyph).
#pragma once

#include <vector>

#include "telenano/objects/scene.hpp"
#include "telenano/surface/height_map.hpp"
#include "telenano/viewer/scene.hpp"

namespace telenano::viewer {

// Spheres first, then rods, in the scene's order.
std::vector<ObjectGlyph> object_glyphs(const objects::Scene& scene);

// The automatic vertical exaggeration (make_display_frame's) over the height
// range of the map and the objects' tops together, so that particles much
// taller than the substrate's relief do not tower over it [-].
double auto_exaggeration(const surface::HeightMap& map, const std::vector<ObjectGlyph>& objects);

}  // namespace telenano::viewer
