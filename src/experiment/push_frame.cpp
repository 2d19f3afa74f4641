#include "push_frame.hpp"

#include <string>

#include "telenano/physics/materials.hpp"
#include "telenano/viewer/display_frame.hpp"
#include "telenano/viewer/image.hpp"
#include "telenano/viewer/object_glyphs.hpp"
#include "telenano/viewer/still.hpp"

namespace telenano::experiment {

// The view of one moment: the scan from above, the objects, the tip and its force.
void write_push_frame(const runtime::TeleopStack& stack, const objects::ObjectWorld& world, const Vec3& tip_S,
                      const Vec3& force_S, const Vec3& view_centre_S, const std::vector<Vec3>& path,
                      const RenderParams& size, const std::filesystem::path& png) {
  objects::Scene now;
  for (const objects::ObjectState& o : world.objects()) {
    objects::add_object(now, o.kind, o.end0_S, o.end1_S, o.radius, std::string(physics::materials()[o.material].name),
                        o.chain_prev != objects::kNoObject);
  }
  viewer::Scene scene;
  scene.view = viewer::ViewMode::kImage2d;
  scene.objects = viewer::object_glyphs(now);
  if (!scene.objects.empty()) scene.objects[0].highlighted = true;  // the pushed one
  if (!path.empty()) scene.object_paths = {path};
  scene.tip.p_ST = tip_S;
  scene.tip.f_T_S = force_S;
  scene.force.scale = viewer::ForceScale::kLog;
  scene.force.floor = 0.01e-9;
  scene.force.full_scale = 100e-9;
  viewer::StillOptions still;
  still.width = static_cast<int>(size.width);
  still.height = static_cast<int>(size.height);
  // The heights' scale over the substrate and the objects together (as
  // render --objects does), so that a 50 nm sphere on a 1 nm rough wafer stays in view.
  still.renderer.exaggeration = viewer::auto_exaggeration(stack.scan(), scene.objects);
  // Zoomed in 3x on the push's path (about 700 nm of the 2 um scan), so that the
  // 50 nm sphere shows beside the tip's marker.
  const viewer::DisplayFrame frame = viewer::make_display_frame(stack.scan(), still.renderer.exaggeration);
  scene.camera.target = frame.to_G(view_centre_S);
  scene.camera.zoom(3.0);
  viewer::write_png(png, viewer::render_still(stack.scan(), scene, still));
}

}  // namespace telenano::experiment
