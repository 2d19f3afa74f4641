#include "telenano/experiment/approach_retract.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/slave/simulated_afm.hpp"
#include "telenano/surface/load_surface.hpp"

namespace telenano::experiment {

physics::MaugisDugdaleParameters paper_silicon_pair() {
  physics::MaugisDugdaleParameters p;
  p.radius = 30e-9;
  p.tip = {169e9, 0.3};
  p.sample = {169e9, 0.3};
  p.work_of_adhesion = 0.48;
  p.z0 = 0.3e-9;
  return p;
}

ModelCurve run_model_curve(const ModelCurveConfig& config) {
  const physics::MaugisDugdaleContact model(config.contact);
  ModelCurve r;
  r.samples = physics::approach_retract(model, config.start, config.end, config.points);
  r.lambda = model.lambda();
  r.sigma0 = model.sigma0();
  r.h0 = model.h0();
  r.model_pull_off_force = model.pull_off_force();
  r.model_jump_in = model.jump_in_separation();
  r.model_jump_off = model.jump_off_separation();
  r.summary = physics::summarize(r.samples);
  return r;
}

InstrumentTouch run_instrument_touch(const std::string& surface_spec, double max_force) {
  require_positive("max_force", max_force);
  const surface::SurfaceFile file = surface::load_surface(surface_spec);
  const surface::HeightMap& map = file.channels.front();
  if (map.z_unit != "m") {
    throw InvalidParameter("surface", surface_spec,
                           fmt::format("channel '{}' holds {} values, not heights in m", map.title, map.z_unit));
  }

  // The highest pixel: on the Fig. 5 tips surface the apex of a tip.
  const auto top = std::max_element(map.data.begin(), map.data.end()) - map.data.begin();
  const auto row = static_cast<std::size_t>(top) / map.xres, col = static_cast<std::size_t>(top) % map.xres;
  InstrumentTouch r;
  r.xres = map.xres;
  r.yres = map.yres;
  r.xreal = map.xreal;
  r.yreal = map.yreal;
  r.apex_x = map.x_of_col(col);
  r.apex_y = map.y_of_row(row);
  r.apex_z = map.at(row, col);

  slave::SimulatedAfmParameters params;  // the paper's instrument (docs/slave.md)
  params.stage.coarse.position = Vec3(r.apex_x, r.apex_y, r.apex_z + 5e-9);
  slave::SimulatedAfm afm(params, map);
  r.kz = afm.cantilever().kz();

  const double dt = 1e-4, speed = 1e-7;  // 10 kHz ticks, 0.1 um/s = 10 pm per tick
  const Vec3 start = afm.reading().p_ST;
  control::StageCommand cmd;
  cmd.hold = false;
  double z = start.z();
  bool approaching = true, was_attached = false, jumped_off = false;
  // 400,000 ticks = 40 s: 4 um of travel, far more than any touch needs.
  for (int i = 0; i < 400000 && !jumped_off; ++i) {
    z += (approaching ? -speed : speed) * dt;
    cmd.p_ST_ref = Vec3(start.x(), start.y(), z);
    afm.command(cmd);
    const slave::SlaveStatus& status = afm.step(dt);
    if (!status.ok()) throw Error("approach-retract: the simulated AFM reported a fault during the approach");
    const auto truth = afm.truth();
    const double gap = truth.p_base_S.z() - map.at(row, col);
    const double fz = afm.reading().f_T_S.z();
    if (!was_attached && truth.tip->md.attached && r.jump_in_gap == 0.0) r.jump_in_gap = gap;
    if (was_attached && !truth.tip->md.attached && !approaching) {
      r.jump_off_gap = gap;
      jumped_off = true;
    }
    was_attached = truth.tip->md.attached;
    r.max_force = std::max(r.max_force, fz);
    if (!approaching) r.pull_off_force = std::min(r.pull_off_force, fz);
    if (approaching && fz >= max_force) approaching = false;
  }
  if (!jumped_off) throw Error("approach-retract: the tip did not pull off within the retract range");
  return r;
}

}  // namespace telenano::experiment
