#include "telenano/experiment/push_particle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "push_fields.hpp"
#include "push_frame.hpp"
#include "recorded_run.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/experiment/plot.hpp"
#include "telenano/objects/pushing.hpp"
#include "telenano/physics/materials.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::experiment {

BreakAwayPrediction predict_break_away(const objects::ObjectState& o, const objects::ObjectWorldParameters& w,
                                       double tip_radius, double tip_centre_height) {
  const double R = o.radius;
  // The line of centres from the sphere to the tip: n_z up, s along the push.
  const double nz = std::clamp((tip_centre_height - R) / (tip_radius + R), -1.0, 1.0);
  const double s = std::sqrt(1.0 - nz * nz);
  const double held = o.weight + o.adhesion;  // N_s without the push [N]
  const double xi = w.rolling_distance_per_radius * R;
  const double h = R * nz + R;  // the push's height above the substrate contact [m]
  // F_n the contact force along the line: the lateral load F_n s reaches
  //   slide: F_n s = mu (held + F_n nz)
  //   roll:  F_n s h = xi (held + F_n nz) + mu_t F_n R
  // (the thresholds of objects/pushing.hpp with N_s = held + F_n nz, N_t = F_n).
  const double inf = std::numeric_limits<double>::infinity();
  const double den_slide = s - o.friction * nz;
  const double den_roll = s * h - xi * nz - w.tip_friction * R;
  const double slide = den_slide > 0.0 ? s * o.friction * held / den_slide : inf;
  const double roll = den_roll > 0.0 ? s * xi * held / den_roll : inf;
  BreakAwayPrediction p;
  p.lateral_force = std::min(slide, roll);
  p.mode = roll <= slide ? objects::PushMode::kRolling : objects::PushMode::kSliding;
  p.push_angle = std::asin(nz);
  return p;
}

namespace {

void check(const PushParticleParams& p) {
  check_push_fields("push_particle", {p.radius, p.apex_height, p.gap, p.push, p.speed, p.hold}, "the sphere");
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InvalidParameter("push_particle.x", p.x, "must be finite");
}

}  // namespace

PushParticleResult run_push_particle(const ExperimentConfig& config, const std::filesystem::path& out,
                                     const Progress& progress) {
  const PushParticleParams& pp = config.push_particle;
  check(pp);
  runtime::StackConfig sc = config.stack;
  // The particle first, then the configuration's own objects, if any.
  put_sphere_first(sc, objects::Sphere{Vec3(pp.x, pp.y, 0.0), pp.radius, pp.material});

  // Where the tip starts: beside the resting sphere, on the line of centres
  // at `gap`, its apex `apex_height` above the substrate.
  const surface::HeightMap scan = runtime::load_stack_scan(sc);
  const objects::Scene rested = runtime::load_stack_objects(sc, scan);
  const Vec3 c = rested.spheres[0].centre_S;
  const double Rt = sc.afm.interaction.contact.radius;
  const double bottom = c.z() - pp.radius;
  const double dz = bottom + pp.apex_height + Rt - c.z();
  const double reach = Rt + pp.radius + pp.gap;
  const double dx = std::sqrt(std::max(0.0, reach * reach - dz * dz));
  sc.start = runtime::StartPoint::kGiven;
  sc.start_xyz = Vec3(c.x() - dx, c.y(), bottom + pp.apex_height);
  sc.device = "scripted";
  const double t_push = pp.push / pp.speed;
  const Vec3 along(pp.push / sc.position_scale, 0.0, 0.0);  // x of D is x of S
  sc.waypoints = {{0.0, Vec3::Zero(), master::kButtonDeadman},
                  {pp.hold, Vec3::Zero(), master::kButtonDeadman},
                  {pp.hold + t_push, along, master::kButtonDeadman},
                  {2.0 * pp.hold + t_push, along, master::kButtonDeadman}};

  runtime::TeleopStack stack(sc);
  const objects::ObjectWorld& world = *stack.object_world();
  PushParticleResult r;
  r.stack = sc;
  r.push_distance_m = pp.push;
  const BreakAwayPrediction pred = predict_break_away(world.object(0), sc.object_world, Rt, pp.apex_height + Rt);
  r.predicted_critical_force_N = pred.lateral_force;
  r.predicted_mode = std::string(objects::mode_name(pred.mode));
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    write_push_frame(stack, world, sc.start_xyz, Vec3::Zero(), c + Vec3(0.5 * pp.push, 0.0, 0.0), {}, config.render,
                     out / "before.png");
  }
  const Vec3 start_centre = world.object(0).centre_S();
  r.trace = run_recorded(stack, ticks_for(2.0 * pp.hold + t_push, sc.session.rate_hz), out, progress);

  // The break-away: the sphere moves, a substep at a time, whenever the
  // tip's push passes its static threshold. critical_force_N is the least
  // lateral load that moved it (ObjectState::break_away_load): each tick's
  // stage step loads the contact past the threshold by what the tip moved in
  // a substep, so single moves overshoot it; the least of them does not.
  // The sensor's reading, the median of the kBreakAwayTicks forward pushes
  // from the first one on (one reading carries the bridge's noise and ADC
  // step, and is the tick's mean, in which a push of a few substeps is
  // diluted), is sensed_critical_force_N.
  constexpr std::size_t kBreakAwayTicks = 25;
  std::vector<double> sensed;
  std::array<std::size_t, 7> mode_ticks{};
  for (std::size_t i = 1; i < r.trace.size(); ++i) {
    const TraceRow& row = r.trace[i];
    const Vec3 d = row.object_S - start_centre;
    r.lateral_deviation_m = std::max(r.lateral_deviation_m, std::abs(d.y()));
    const bool forward = row.object_S.x() > r.trace[i - 1].object_S.x();
    if (forward && row.f_truth_S.x() < 0.0) {
      if (r.break_away_t < 0.0) r.break_away_t = row.t;
      if (sensed.size() < kBreakAwayTicks) sensed.push_back(-row.f_T_S.x());
    }
    if (row.object_mode < mode_ticks.size() && forward) ++mode_ticks[row.object_mode];
  }
  if (!sensed.empty()) {
    std::nth_element(sensed.begin(), sensed.begin() + static_cast<std::ptrdiff_t>(sensed.size() / 2), sensed.end());
    r.sensed_critical_force_N = sensed[sensed.size() / 2];
  }
  const objects::ObjectState& moved = world.object(0);
  r.critical_force_N = moved.break_away_load;
  r.distance_m = moved.centre_S().x() - start_centre.x();
  r.slip_events = moved.slip_events;
  // The mode it moved in most; stick-slip where the model has a kinetic
  // threshold below the static one and the sphere stopped and went again.
  std::size_t best = 0;
  for (std::size_t m = 1; m < mode_ticks.size(); ++m)
    if (mode_ticks[m] > mode_ticks[best]) best = m;
  if (best == 0) {
    r.mode = "stuck";
  } else if (sc.object_world.kinetic_fraction < 1.0 && r.slip_events >= 3) {
    r.mode = "stick-slip";
  } else {
    r.mode = std::string(objects::mode_name(static_cast<objects::PushMode>(best)));
  }
  if (!out.empty()) {
    write_trace_csv(r.trace, out / "trace.csv", true);
    plot_force_figure(r.trace, {"push-particle: a gold sphere pushed along +x", {0}, {0, 2}}, out / "force.png");
    std::vector<Vec3> path;
    for (const TraceRow& row : r.trace) path.push_back(row.object_S);
    write_push_frame(stack, world, r.trace.back().p_ST, r.trace.back().f_T_S, c + Vec3(0.5 * pp.push, 0.0, 0.0), path,
                     config.render, out / "after.png");
    write_json({{"critical_force_N", r.critical_force_N},
                {"predicted_critical_force_N", r.predicted_critical_force_N},
                {"sensed_critical_force_N", r.sensed_critical_force_N},
                {"predicted_mode", r.predicted_mode},
                {"mode", r.mode},
                {"push_distance_m", r.push_distance_m},
                {"distance_m", r.distance_m},
                {"lateral_deviation_m", r.lateral_deviation_m},
                {"slip_events", r.slip_events},
                {"break_away_t_s", r.break_away_t},
                {"ticks", r.trace.size()},
                {"config", config.source}},
               out / "summary.json");
  }
  return r;
}

}  // namespace telenano::experiment
