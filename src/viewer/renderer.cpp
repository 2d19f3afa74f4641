#include "telenano/viewer/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "full_mesh.hpp"
#include "gl.hpp"
#include "height_texture.hpp"
#include "image_quad.hpp"
#include "object_markers.hpp"
#include "surface_grid.hpp"
#include "telenano/core/error.hpp"
#include "tip_markers.hpp"

namespace telenano::viewer {

struct Renderer::Gl {
  SurfaceGrid grid;
  FullMesh full;
  ImageQuad image;
  TipMarkers markers;
  ObjectMarkers objects;
  HeightTexture height;
  gl::Texture palette = gl::make_texture();
  std::optional<Palette> palette_loaded;
  gl::Sampler smooth = gl::make_sampler();
  gl::Sampler pixels = gl::make_sampler();
};

namespace {

void set_sampler(GLuint s, GLint mag) {
  glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, mag);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

// The light comes from over the viewer's left shoulder: the relief reads
// the same way whatever the camera's azimuth.
Eigen::Vector3f light_direction(const ViewTransform& v) {
  const Vec3 up{0.0, 0.0, 1.0};
  Vec3 right = v.toward_eye_G.cross(up);
  if (right.norm() < 1e-6) right = {1.0, 0.0, 0.0};
  right.normalize();
  return (v.toward_eye_G + 0.9 * up + 0.35 * right).normalized().cast<float>();
}

}  // namespace

Renderer::Renderer(const RendererOptions& options) : options_(options) {
  if (options.max_cells < 1 || options.max_cells > 2048)
    throw InvalidParameter("max_cells", options.max_cells, "must be in [1, 2048]");
  if (!(std::isfinite(options.exaggeration) && options.exaggeration >= 0.0))
    throw InvalidParameter("exaggeration", options.exaggeration, "must be finite and >= 0 (0: automatic)");
  gl_ = std::make_unique<Gl>();
  set_sampler(gl_->smooth.get(), GL_LINEAR);
  set_sampler(gl_->pixels.get(), GL_NEAREST);
  gl::check("renderer setup");
}

Renderer::~Renderer() = default;

void Renderer::set_surface(const surface::HeightMap& map) {
  check_displayable(map, "surface");
  const DisplayFrame frame = make_display_frame(map, options_.exaggeration);
  HeightPyramid pyramid;
  pyramid.build(map, frame.z_ref);
  gl_->height.create(pyramid);
  if (options_.mesh == SurfaceMesh::kFullMesh) gl_->full.create(pyramid, frame);
  pyramid_ = std::move(pyramid);
  frame_ = frame;
  const auto [lo, hi] = map.z_range();
  info_ = {map.xres, map.yres, map.xreal, map.yreal, lo, hi, map.z_unit, map.title};
  has_surface_ = true;
}

bool Renderer::update_patch(const surface::HeightMap& map, const deformation::PixelRect& rect) noexcept {
  if (!has_surface_) return false;
  LevelRects dirty{};
  if (!pyramid_.update(map, rect, dirty)) return false;
  gl_->height.upload(pyramid_, dirty);
  if (options_.mesh == SurfaceMesh::kFullMesh) gl_->full.update(pyramid_, dirty[0]);
  return true;
}

ViewTransform Renderer::view(const Scene& scene, int width, int height) const noexcept {
  return make_view_transform(scene.camera, scene.view, frame_, width, height);
}

double Renderer::surface_height(double x, double y) const noexcept {
  if (!has_surface_) return 0.0;
  const int w = pyramid_.width(0), h = pyramid_.height(0);
  // Texel centres are at (i + 0.5) / w of the width; clamp like GL's CLAMP_TO_EDGE.
  const double u = std::clamp(x / frame_.xreal * w - 0.5, 0.0, w - 1.0);
  const double v = std::clamp(y / frame_.yreal * h - 0.5, 0.0, h - 1.0);
  const int i0 = std::min(static_cast<int>(u), w - 1), j0 = std::min(static_cast<int>(v), h - 1);
  const int i1 = std::min(i0 + 1, w - 1), j1 = std::min(j0 + 1, h - 1);
  const double fu = u - i0, fv = v - j0;
  const float* t = pyramid_.data(0);
  auto at = [&](int i, int j) {
    return static_cast<double>(
        t[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)]);
  };
  const double z =
      (1 - fv) * ((1 - fu) * at(i0, j0) + fu * at(i1, j0)) + fv * ((1 - fu) * at(i0, j1) + fu * at(i1, j1));
  return z + frame_.z_ref;
}

void Renderer::render(const Scene& scene, int width, int height, int x, int y) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  glViewport(x, y, width, height);
  // The clear is cut to the viewport: the GUI draws the view beside its panels.
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, width, height);
  glClearColor(scene.background.r / 255.0f, scene.background.g / 255.0f, scene.background.b / 255.0f, 1.0f);
  glClearDepth(1.0);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  stats_ = {};
  if (has_surface_) draw(scene, width, height);
  glDisable(GL_SCISSOR_TEST);
  glUseProgram(0);
}

void Renderer::draw(const Scene& scene, int width, int height) {
  if (gl_->palette_loaded != scene.palette) {
    const PaletteTable& table = palette_table(scene.palette);
    glBindTexture(GL_TEXTURE_1D, gl_->palette.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, static_cast<GLsizei>(kPaletteSize), 0, GL_RGB, GL_UNSIGNED_BYTE,
                 table.data());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAX_LEVEL, 0);
    gl_->palette_loaded = scene.palette;
  }

  const ViewTransform v = view(scene, width, height);
  DrawContext ctx;
  ctx.mvp = v.view_projection.cast<float>();
  ctx.eye_G = v.eye_G.cast<float>();
  ctx.light_G = light_direction(v);
  ctx.frame = frame_;
  ctx.range_lo = static_cast<float>(info_.z_lo - frame_.z_ref);
  ctx.range_hi = static_cast<float>(info_.z_hi - frame_.z_ref);
  ctx.xres = pyramid_.width(0);
  ctx.yres = pyramid_.height(0);
  ctx.height_texture = gl_->height.id();
  ctx.palette_texture = gl_->palette.get();
  ctx.sampler_smooth = gl_->smooth.get();
  ctx.sampler_pixels = gl_->pixels.get();
  const double floor_G = (info_.z_lo - frame_.z_ref) * frame_.z_scale();
  const double top_G = (info_.z_hi - frame_.z_ref) * frame_.z_scale();

  if (scene.view == ViewMode::kImage2d) {
    // Far below anything the tip glyphs reach: they always draw over the image.
    gl_->image.draw(ctx, static_cast<float>(floor_G - 10.0));
  } else if (options_.mesh == SurfaceMesh::kFullMesh) {
    stats_.triangles = gl_->full.draw(ctx);
  } else {
    // The slab gets a margin for dents below the scan's minimum.
    const double margin = 0.25 * (top_G - floor_G) + 1e-3;
    const TexWindow window = visible_window(v, frame_, floor_G - margin, top_G + margin);
    if (!window.empty()) {
      stats_.grid = choose_grid(info_.xres, info_.yres, window, options_.max_cells);
      stats_.triangles = gl_->grid.draw(ctx, stats_.grid);
    }
  }

  gl_->objects.draw(ctx, scene.objects, scene.view == ViewMode::kImage2d);

  if (scene.tip.show && scene.tip.p_ST.allFinite()) {
    const Vec3 ball_G = ball_centre_G(frame_, scene.tip.p_ST);
    const double surface_G = (surface_height(scene.tip.p_ST.x(), scene.tip.p_ST.y()) - frame_.z_ref) * frame_.z_scale();
    gl_->markers.draw_lines(ctx, tip_lines(frame_, ball_G, surface_G, floor_G));
    if (scene.tip.f_T_S.allFinite()) gl_->markers.draw_cone(ctx, force_cone(ball_G, scene.tip.f_T_S, scene.force));
    // Seen from above the cone would hide the ball and its contact colour:
    // in the 2-D view the ball is drawn over everything.
    if (scene.view == ViewMode::kImage2d) glDisable(GL_DEPTH_TEST);
    gl_->markers.draw_ball(ctx, ball_G, kBallRadius, scene.tip.in_contact);
    glEnable(GL_DEPTH_TEST);
  }
}

std::vector<float> Renderer::download_level(int level) const {
  if (!has_surface_ || level < 0 || level >= pyramid_.levels())
    throw InvalidParameter("level", level, "no such mip level of the height texture");
  return gl_->height.download(level, pyramid_.width(level), pyramid_.height(level));
}

}  // namespace telenano::viewer
