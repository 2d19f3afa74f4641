// The 3-D Nano Graphics renderer (paper Sec. 4.2): draws a Scene over a
// height map with OpenGL 3.3 core into the bound framebuffer (a window's or
// an OffscreenTarget). docs/viewer.md describes the design.
//
// The heights live on the GPU in one R32F mip-mapped texture; the 3-D surface
// is a fixed-size grid (lod.hpp) whose vertex shader reads them, so drawing
// costs the same for a 200^2 and a 4096^2 scan. While the surface deforms,
// update_patch() uploads only the dirty rectangle (and the texels of the
// coarser levels above it) with glTexSubImage2D.
//
// Threading: all calls on the thread where the GL context is current (the
// graphics thread). Construction and set_surface allocate and throw;
// update_patch and render allocate nothing once the grid size is steady.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "telenano/deformation/surface_deformer.hpp"
#include "telenano/surface/height_map.hpp"
#include "telenano/viewer/camera.hpp"
#include "telenano/viewer/display_frame.hpp"
#include "telenano/viewer/height_pyramid.hpp"
#include "telenano/viewer/lod.hpp"
#include "telenano/viewer/scene.hpp"

namespace telenano::viewer {

enum class SurfaceMesh {
  kLodGrid,   // the fixed-size grid sampling the height texture (the default)
  kFullMesh,  // one triangle pair per scan pixel: the baseline `telenano bench render` compares with
};

struct RendererOptions {
  SurfaceMesh mesh = SurfaceMesh::kLodGrid;
  int max_cells = kDefaultMaxCells;  // grid cells per side at most, in [1, 2048] [-]
  double exaggeration = 0.0;         // vertical exaggeration, 0 = automatic (display_frame.hpp) [-]
};

// The colour range and units the overlay labels.
struct SurfaceInfo {
  std::size_t xres = 0, yres = 0;   // [px]
  double xreal = 0.0, yreal = 0.0;  // [m]
  double z_lo = 0.0, z_hi = 0.0;    // heights at the ends of the palette [z_unit]
  std::string z_unit = "m";
  std::string title;
};

// What the last render() drew.
struct FrameStats {
  GridChoice grid;            // the LOD grid (lod_grid mesh, 3-D view)
  std::size_t triangles = 0;  // surface triangles drawn
};

class Renderer {
 public:
  // Compiles the programs and creates the GL objects; needs a current GL 3.3
  // core context. Throws Error when a shader does not compile (the message
  // holds the driver's log) and InvalidParameter for bad options.
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Takes a new scan: checks it (check_displayable: no empty, constant or
  // non-finite map; the messages name "surface" and the field), builds the
  // mip pyramid and uploads it. The palette's range is the scan's z range
  // from now on. Throws InvalidParameter, or Error for GL limits.
  void set_surface(const surface::HeightMap& map);

  // The scan changed inside `rect` (SurfaceDeformer's dirty rectangles): map
  // is the deformed surface, of the size given to set_surface. Uploads that
  // rectangle and the texels above it in every mip level. Returns false (and
  // changes nothing) for an empty rectangle or a map of another size.
  bool update_patch(const surface::HeightMap& map, const deformation::PixelRect& rect) noexcept;

  // Draws the scene into the bound framebuffer's viewport (x, y, width,
  // height) [px] (GL's origin: bottom-left), clearing that rectangle first.
  // Without a surface only the background.
  void render(const Scene& scene, int width, int height, int x = 0, int y = 0);

  // The transform from G to pixels that render() uses for this scene and size.
  ViewTransform view(const Scene& scene, int width, int height) const noexcept;

  bool has_surface() const noexcept { return has_surface_; }
  const DisplayFrame& frame() const noexcept { return frame_; }
  const SurfaceInfo& info() const noexcept { return info_; }
  const FrameStats& last_frame() const noexcept { return stats_; }
  const RendererOptions& options() const noexcept { return options_; }

  // Height of the displayed (possibly deformed) surface at (x, y) of S,
  // bilinear between pixel centres like the texture's sampling [m].
  double surface_height(double x, double y) const noexcept;

  // The texels the GPU holds at a mip level, z - z_ref [m], bottom row first
  // (for checks; makes the driver finish its work).
  std::vector<float> download_level(int level) const;
  const HeightPyramid& pyramid() const noexcept { return pyramid_; }

 private:
  void draw(const Scene& scene, int width, int height);

  struct Gl;
  std::unique_ptr<Gl> gl_;
  RendererOptions options_;
  HeightPyramid pyramid_;
  DisplayFrame frame_;
  SurfaceInfo info_;
  FrameStats stats_;
  bool has_surface_ = false;
};

}  // namespace telenano::viewer
