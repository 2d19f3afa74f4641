// `telenano render --surface FILE|synthetic:NAME --view 3d|2d --tip X,Y,Z
// [--force FX,FY,FZ] --out shot.png [--size WxH]`: one frame of the 3-D
// Nano Graphics (paper Sec. 4.2, Fig. 10) rendered headless (EGL) to PNG.
// Positions in frame S [m] (origin bottom-left of the scan), forces [N].
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "parse_values.hpp"
#include "telenano/core/error.hpp"
#include "telenano/deformation/contact_dent.hpp"
#include "telenano/deformation/surface_deformer.hpp"
#include "telenano/objects/scene_file.hpp"
#include "telenano/surface/closest_point.hpp"
#include "telenano/surface/sampling.hpp"
#include "telenano/viewer/object_glyphs.hpp"
#include "telenano/viewer/still.hpp"
#include "telenano/viewer/surface_source.hpp"

namespace telenano::app {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct RenderOptions {
  std::string surface;
  std::string objects;
  int channel = -1;
  std::string level = "none";
  std::string view = "3d";
  std::string tip;
  std::string force = "0,0,0";
  std::string contact = "auto";
  double tip_radius = 30e-9;
  double dent = 0.0;
  bool relative = false;
  std::string palette;
  std::string camera;
  std::string force_scale = "linear";
  double force_full = 200e-9;
  double z_scale = 0.0;
  std::string size = "1024x768";
  int samples = 4;
  bool no_overlay = false;
  std::string out;
  bool json = false;
};

void run_render(const RenderOptions& o) {
  if (o.surface.empty()) throw InvalidParameter("--surface", "(missing)", "required: a scan file or synthetic:NAME");
  if (o.out.empty()) throw InvalidParameter("--out", "(missing)", "required: the PNG file to write");
  viewer::Scene scene;
  if (o.view == "2d") {
    scene.view = viewer::ViewMode::kImage2d;
  } else if (o.view != "3d") {
    throw InvalidParameter("--view", o.view, "must be 3d or 2d");
  }
  scene.palette = viewer::palette_by_name(o.palette.empty() ? (o.view == "2d" ? "gray" : "gold") : o.palette);
  const auto [w, h] = parse_numbers<2>("--size", o.size, 'x', "must be WxH in pixels, e.g. 1024x768");
  if (w != std::floor(w) || h != std::floor(h)) throw InvalidParameter("--size", o.size, "must be whole pixels");
  if (o.force_scale == "log") {
    scene.force.scale = viewer::ForceScale::kLog;
  } else if (o.force_scale != "linear") {
    throw InvalidParameter("--force-scale", o.force_scale, "must be linear or log");
  }
  if (!(std::isfinite(o.force_full) && o.force_full > scene.force.floor))
    throw InvalidParameter("--force-full", o.force_full, fmt::format("must be > {:g} N", scene.force.floor));
  scene.force.full_scale = o.force_full;
  if (!o.camera.empty()) {
    const bool three = std::count(o.camera.begin(), o.camera.end(), ',') == 2;
    const std::string expects = "must be YAW,PITCH[,DISTANCE]: degrees, degrees, scan lengths";
    if (three) {
      const auto c = parse_numbers<3>("--camera", o.camera, ',', expects);
      if (!(c[2] > 0.0)) throw InvalidParameter("--camera", o.camera, "the distance must be > 0");
      scene.camera.distance = c[2];
      scene.camera.yaw = c[0] * kDeg;
      scene.camera.pitch = c[1] * kDeg;
    } else {
      const auto c = parse_numbers<2>("--camera", o.camera, ',', expects);
      scene.camera.yaw = c[0] * kDeg;
      scene.camera.pitch = c[1] * kDeg;
    }
    scene.camera.orbit(0.0, 0.0);  // clamps the pitch
  }
  if (o.contact != "auto" && o.contact != "yes" && o.contact != "no")
    throw InvalidParameter("--contact", o.contact, "must be auto, yes or no");

  std::size_t replaced = 0;
  surface::HeightMap map =
      viewer::load_display_surface(o.surface, o.channel, viewer::levelling_by_name(o.level), &replaced);
  if (replaced > 0)
    std::cerr << fmt::format("telenano: warning: {}: {} non-finite samples were replaced by the mean\n", o.surface,
                             replaced);

  if (!o.objects.empty()) scene.objects = viewer::object_glyphs(objects::load_scene_on(o.objects, map));

  scene.tip.show = !o.tip.empty();
  if (scene.tip.show) {
    const auto p = parse_numbers<3>("--tip", o.tip, ',', "must be X,Y,Z in metres (frame S, origin bottom-left)");
    const auto f = parse_numbers<3>("--force", o.force, ',', "must be FX,FY,FZ in newtons (frame S, z > 0 repulsive)");
    scene.tip.p_ST = {p[0], p[1], p[2]};
    if (o.relative) scene.tip.p_ST.z() += surface::height_bilinear(map, p[0], p[1]);
    scene.tip.f_T_S = {f[0], f[1], f[2]};
    if (o.contact == "auto") {
      if (!(std::isfinite(o.tip_radius) && o.tip_radius >= 0.0))
        throw InvalidParameter("--tip-radius", o.tip_radius, "must be finite and >= 0");
      // The tip's sphere of radius R has its lowest point at the apex.
      const Vec3 centre = scene.tip.p_ST + Vec3(0.0, 0.0, o.tip_radius);
      scene.tip.in_contact = surface::closest_point_to_sphere(map, centre, o.tip_radius).separation <= 0.0;
    } else {
      scene.tip.in_contact = o.contact == "yes";
    }
  }

  if (o.dent != 0.0) {
    // The paper's Fig. 10: the surface deformed under the tip, by the fuzzy
    // dent (deformation module) of depth --dent, Hertz contact radius sqrt(R d0).
    if (!(std::isfinite(o.dent) && o.dent > 0.0)) throw InvalidParameter("--dent", o.dent, "must be a depth > 0 [m]");
    if (!scene.tip.show) throw InvalidParameter("--dent", o.dent, "needs --tip: the dent is under the tip");
    if (!(std::isfinite(o.tip_radius) && o.tip_radius > 0.0))
      throw InvalidParameter("--tip-radius", o.tip_radius, "must be > 0 for --dent");
    const deformation::Dent d = deformation::hertz_dent_at_depth(o.dent, o.tip_radius);
    deformation::DeformerParams dp;
    dp.max_patch_half_width = 1024;  // a still: the whole dent, not the haptic loop's cap
    deformation::SurfaceDeformer deformer(std::move(map), dp);
    deformer.touch({scene.tip.p_ST.x(), scene.tip.p_ST.y(), d.depth, d.contact_radius});
    map = deformer.deformed();
  }

  viewer::StillOptions still;
  still.width = static_cast<int>(w);
  still.height = static_cast<int>(h);
  still.samples = o.samples;
  still.overlay = !o.no_overlay;
  still.renderer.exaggeration =
      o.z_scale == 0.0 && !scene.objects.empty() ? viewer::auto_exaggeration(map, scene.objects) : o.z_scale;
  const viewer::RgbaImage image = viewer::render_still(map, scene, still);
  viewer::write_png(o.out, image);
  if (o.json) {
    print_json({{"out", o.out},
                {"width", image.width},
                {"height", image.height},
                {"view", o.view},
                {"palette", viewer::palette_name(scene.palette)},
                {"in_contact", scene.tip.in_contact},
                {"tip", {scene.tip.p_ST.x(), scene.tip.p_ST.y(), scene.tip.p_ST.z()}},
                {"objects", scene.objects.size()},
                {"xres", map.xres},
                {"yres", map.yres}});
    return;
  }
  std::cout << fmt::format("wrote {} ({} x {} px, {} view of {} x {} px)\n", o.out, image.width, image.height, o.view,
                           map.xres, map.yres);
}

const RegisterCommand kRender("render", [](CLI::App& parent) {
  auto o = std::make_shared<RenderOptions>();
  auto* cmd = parent.add_subcommand(
      "render", "Render the scan, the tip ball and the force cone (paper Sec. 4.2) headless to a PNG");
  auto* scan = cmd->add_option_group("Scan", "The surface and its dent");
  scan->add_option("--surface", o->surface, "Scan: file path[,key=value...] or synthetic:NAME[,key=value...]");
  scan->add_option("--channel", o->channel, "Channel id in the file (default: the first)");
  scan->add_option("--level", o->level, "Levelling: none, plane, lines (default none)");
  scan->add_option("--objects", o->objects,
                   "Scene file (TOML) of spheres and rods resting on the scan (docs/objects.md)");
  scan->add_option("--dent", o->dent, "Deform the surface under the tip by this depth [m] (fuzzy dent, Hertz radius)");
  auto* tip = cmd->add_option_group("Tip", "The tip ball");
  tip->add_option("--tip", o->tip, "Tip apex X,Y,Z in frame S [m] (origin bottom-left of the scan)");
  tip->add_flag("--tip-above-surface", o->relative, "The Z of --tip is the apex's height above the surface at X,Y");
  tip->add_option("--tip-radius", o->tip_radius, "Tip radius for --contact auto and --dent [m] (default 30e-9)");
  tip->add_option("--contact", o->contact,
                  "Ball red: auto (the tip's sphere touches the surface), yes or no (default auto)");
  auto* force = cmd->add_option_group("Force", "The force cone");
  force->add_option("--force", o->force, "Force on the tip FX,FY,FZ in frame S [N], z > 0 repulsive (default 0,0,0)");
  force->add_option("--force-scale", o->force_scale, "Cone size: linear or log in |F| (default linear)");
  force->add_option("--force-full", o->force_full, "|F| at which the cone is full size [N] (default 200e-9)");
  auto* view = cmd->add_option_group("View", "How the scene is seen");
  view->add_option("--view", o->view, "3d (lit surface, default) or 2d (gray-level image)");
  view->add_option("--palette", o->palette, "gray, gold, afmhot, viridis (default gold in 3d, gray in 2d)");
  view->add_option("--camera", o->camera,
                   "Orbit camera YAW,PITCH[,DISTANCE]: degrees, degrees, scan lengths (default -26,34,3.3)");
  view->add_option("--z-scale", o->z_scale, "Vertical exaggeration of heights [-] (default 0: automatic)");
  auto* image = cmd->add_option_group("Image", "The PNG written");
  image->add_option("--size", o->size, "Image size WxH [px] (default 1024x768)");
  image->add_option("--samples", o->samples, "Multisampling: 0 or 2..8 (default 4)");
  image->add_flag("--no-overlay", o->no_overlay, "Leave out axes, colour bar and text");
  image->add_option("--out", o->out, "PNG file to write");
  image->add_flag("--json", o->json,
                  "Print JSON {out, width, height, view, palette, in_contact, tip, objects, xres, yres}");
  cmd->callback([o] { run_render(*o); });
});

}  // namespace
}  // namespace telenano::app
