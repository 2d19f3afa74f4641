#include "telenano/experiment/deform_sequence.hpp"

#include <algorithm>
#include <cstring>
#include <memory>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/deformation/surface_deformer.hpp"
#include "telenano/runtime/teleop_stack.hpp"
#include "telenano/viewer/camera.hpp"
#include "telenano/viewer/display_frame.hpp"
#include "telenano/viewer/image.hpp"
#include "telenano/viewer/scene.hpp"
#include "telenano/viewer/still.hpp"
#include "telenano/viewer/tip_glyphs.hpp"

namespace telenano::experiment {

namespace {

runtime::StackConfig sequence_stack(const ExperimentConfig& config, const DeformSequenceParams& p) {
  runtime::StackConfig sc = config.stack;
  sc.surface = p.surface;
  sc.start = runtime::StartPoint::kCentre;
  sc.device = "scripted";
  sc.profile.name = "approach-retract";
  sc.profile.depth = p.depth;
  sc.profile.hold_time = 0.1;
  sc.profile.retract_time = 0.5;
  sc.afm.interaction.contact.sample.youngs_modulus = p.sample_youngs_modulus;
  sc.afm.interaction.contact.sample.poisson = p.sample_poisson;
  // A soft polymer is not dented into the silicon tip's stiffness range: the
  // cantilever's eq. 3 limit still protects it, raised warning included.
  return sc;
}

double deepest(const surface::HeightMap& scan, const surface::HeightMap& deformed) {
  double d = 0.0;
  for (std::size_t i = 0; i < scan.data.size(); ++i) d = std::max(d, double{scan.data[i]} - double{deformed.data[i]});
  return d;
}

// Copies `src` into `dst` at (x0, y0).
void blit(const viewer::RgbaImage& src, viewer::RgbaImage& dst, int x0, int y0) {
  for (int y = 0; y < src.height; ++y)
    std::memcpy(&dst.pixels[(static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(dst.width) +
                             static_cast<std::size_t>(x0)) *
                            4],
                &src.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(src.width) * 4],
                static_cast<std::size_t>(src.width) * 4);
}

}  // namespace

DeformSequenceResult run_deform_sequence(const ExperimentConfig& config, const DeformSequenceParams& params,
                                         const std::filesystem::path& out, bool render, const Progress& progress) {
  const runtime::StackConfig sc = sequence_stack(config, params);
  const double seconds = sc.profile.approach_time + sc.profile.hold_time;  // the approach and the push
  const auto ticks = static_cast<std::size_t>(seconds * sc.session.rate_hz);

  // Pass 1: pick the ticks.
  std::array<std::size_t, 4> pick{0, 0, 0, 0};
  {
    runtime::TeleopStack stack(sc);
    double most_attractive = 0.0, most_repulsive = 0.0;
    bool seen_contact = false, have_contact_frame = false;
    for (std::size_t i = 0; i < ticks; ++i) {
      stack.session().tick();
      const auto& s = stack.session().latest();
      const double fz = stack.afm().truth().tip->f_T_S.z();
      const double gap = stack.afm().truth().tip->gap;
      seen_contact = seen_contact || s.sensed.in_contact;
      if (pick[0] == 0 && gap < 8e-9) pick[0] = i;
      if (!seen_contact && fz < most_attractive) {
        most_attractive = fz;
        pick[1] = i;
      }
      if (s.sensed.in_contact && !have_contact_frame && fz > params.contact_force) {
        pick[2] = i;
        have_contact_frame = true;
      }
      if (s.sensed.in_contact && fz > most_repulsive) {
        most_repulsive = fz;
        pick[3] = i;
      }
      if (progress && i % 100 == 0) progress(0.5 * static_cast<double>(i) / static_cast<double>(ticks));
    }
    if (!have_contact_frame || pick[1] == 0 || pick[0] == 0 || pick[0] >= pick[1])
      throw Error(fmt::format("deform-sequence: the approach on {} found no {} (check surface and depth)",
                              params.surface, have_contact_frame ? "attraction before contact" : "repulsive contact"));
  }

  // Pass 2: the same run, rendered at those ticks.
  DeformSequenceResult r;
  const char* names[4] = {"far", "close", "contact", "harder"};
  runtime::TeleopStack stack(sc);
  deformation::SurfaceDeformer viewer_copy(stack.scan(), sc.deformer);
  viewer::StillOptions still;
  still.width = static_cast<int>(config.render.width);
  still.height = static_cast<int>(config.render.height);
  still.renderer.exaggeration = viewer::make_display_frame(stack.scan()).exaggeration;  // the same for every frame
  if (render) std::filesystem::create_directories(out);
  std::array<viewer::RgbaImage, 4> images;
  std::size_t next = 0;
  for (std::size_t i = 0; i <= pick[3] && next < 4; ++i) {
    stack.session().tick();
    runtime::DeformationEvent e;
    while (stack.session().pop_deformation(e)) {
      if (e.touching) {
        (void)viewer_copy.touch(e.contact);
      } else {
        (void)viewer_copy.release();
      }
    }
    if (i != pick[next]) continue;
    const auto& s = stack.session().latest();
    SequenceFrame& f = r.frames[next];
    f.name = names[next];
    f.tick = i;
    f.tip_S = stack.afm().truth().tip->p_ST;
    const slave::TipInteractionOutput& tip = *stack.afm().truth().tip;
    f.f_T_S = tip.normal_force * tip.normal_S;  // the contact force along the normal (friction aside)
    f.sensed = s.sensed.f_T_S;
    f.gap = tip.gap;
    f.in_contact = s.sensed.in_contact;
    f.dent = deepest(viewer_copy.scan(), viewer_copy.deformed());
    if (render) {
      viewer::Scene scene;
      // The ball marks the apex: with the heights exaggerated the 30 nm tip
      // sphere would float far above the surface it touches.
      // Closer than the whole-scan view, on the contact point, from higher up
      // so that the view reaches into the dent.
      const viewer::DisplayFrame frame = viewer::make_display_frame(stack.scan(), still.renderer.exaggeration);
      scene.tip.p_ST = f.tip_S;  // the apex: the viewer rests the ball on it
      scene.camera.pitch = 0.5;
      scene.camera.target = frame.to_G(Vec3(f.tip_S.x(), f.tip_S.y(), stack.start().z()));
      scene.camera.distance = 1.9;
      scene.tip.f_T_S = f.f_T_S;
      scene.tip.in_contact = f.in_contact;
      // Log scale: the 1 nN of attraction and the 100 nN of a push both show.
      scene.force.scale = viewer::ForceScale::kLog;
      scene.force.floor = 0.1e-9;
      scene.force.full_scale = 300e-9;
      const viewer::ScreenPoint ball =
          viewer::make_view_transform(scene.camera, scene.view, frame, still.width, still.height)
              .project(frame.to_G(scene.tip.p_ST));
      f.ball_x = ball.x;
      f.ball_y = ball.y;
      const viewer::Cone cone = viewer::force_cone(frame.to_G(scene.tip.p_ST), f.f_T_S, scene.force);
      f.cone_points_down = cone.visible && cone.apex_G.z() < cone.base_G.z();
      images[next] = viewer::render_still(viewer_copy.deformed(), scene, still);
      f.png = out / fmt::format("frame{}_{}.png", next + 1, f.name);
      viewer::write_png(f.png, images[next]);
      f.image = images[next];
    }
    ++next;
    if (progress) progress(0.5 + 0.125 * static_cast<double>(next));
  }
  if (render) {
    viewer::RgbaImage sheet;
    sheet.width = 2 * still.width;
    sheet.height = 2 * still.height;
    sheet.pixels.assign(static_cast<std::size_t>(sheet.width) * static_cast<std::size_t>(sheet.height) * 4, 0);
    for (int k = 0; k < 4; ++k) blit(images[k], sheet, (k % 2) * still.width, (k / 2) * still.height);
    r.contact_sheet = out / "contact_sheet.png";
    viewer::write_png(r.contact_sheet, sheet);
  }
  if (progress) progress(1.0);
  return r;
}

}  // namespace telenano::experiment
