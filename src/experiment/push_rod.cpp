#include "telenano/experiment/push_rod.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "push_fields.hpp"
#include "push_frame.hpp"
#include "recorded_run.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/objects/pushing.hpp"

namespace telenano::experiment {
namespace {

void check(const PushRodParams& p) {
  require_positive("push_rod.length", p.length);
  check_push_fields("push_rod", {p.radius, p.apex_height, p.gap, p.push, p.speed, p.hold}, "the rod");
  if (!(p.end_arm >= 0.0 && p.end_arm < 0.5))
    throw InvalidParameter("push_rod.end_arm", p.end_arm, "must be in [0, 0.5): the push's arm / the rod's length");
}

// The tube's chord angle in the x-y plane [rad]: from its first segment's
// free end to its last segment's (the rod is the world's only object).
double axis_angle(const objects::ObjectWorld& w) {
  const Vec3 a = w.object(w.size() - 1).end1_S - w.object(0).end0_S;
  return std::atan2(a.y(), a.x());
}

// How many pieces the tube is in: its chains' first segments (a rigid rod's
// pieces each count too).
std::size_t pieces_of(const objects::ObjectWorld& w) {
  std::size_t n = 0;
  for (const objects::ObjectState& o : w.objects()) n += o.chain_prev == objects::kNoObject ? 1 : 0;
  return n;
}

// The chain's own statics for a push at axis point q along +y: the world
// alone (no cantilever, no contact law), the tip carried on 1 nm at a time
// for `push`, the most load the tube holds at the tip on the way [N].
double statics_peak_load(const objects::Scene& rested, const surface::HeightMap& scan,
                         const objects::ObjectWorldParameters& params, const Vec3& q, double push) {
  objects::ObjectWorld w(rested, scan, params);
  const Vec3 far(0.0, 1e-3, 0.0);  // a load far past any threshold [N]: the travel is given
  const double reach = params.tip_radius + rested.rods[0].radius;
  double peak = 0.0;
  for (double moved = 0.0; moved < push; moved += 1e-9) {
    const Vec3 tip = q + Vec3(0.0, moved - reach, 0.0);
    const objects::ObjectContact c = w.contact_near(tip);
    if (c.object == objects::kNoObject) continue;
    peak = std::max(peak, w.assess(c.object, far, tip).threshold);
    w.push_by(c.object, far, tip, 1e-9);
  }
  return peak;
}

struct Stage {
  std::vector<TraceRow> trace;
  double rotation = 0.0;  // [rad]
  double peak_strain = 0.0;
  double statics_load = 0.0;  // statics_peak_load [N], when asked for
  std::size_t pieces = 1;
  bool broken = false;
  objects::ObjectState start;  // the rod at rest, as the world derived it
};

// One push from rest: the tip `gap` from the rod's -y side at `arm` from its
// centre along x, its apex apex_height above the substrate, moved push along
// +y; with `statics`, the chain's own statics for the same push beside it.
Stage push_at(const ExperimentConfig& config, double arm, bool statics, const std::filesystem::path& out,
              const char* name, const Progress& progress) {
  const PushRodParams& pr = config.push_rod;
  runtime::StackConfig sc = config.stack;
  sc.objects_file.clear();
  sc.objects = {};
  sc.objects.rods.push_back(objects::Rod{Vec3(pr.x - 0.5 * pr.length, pr.y, 0.0),
                                         Vec3(pr.x + 0.5 * pr.length, pr.y, 0.0), pr.radius, pr.material});
  const surface::HeightMap scan = runtime::load_stack_scan(sc);
  const objects::Scene rested = runtime::load_stack_objects(sc, scan);
  const objects::Rod& rod = rested.rods[0];
  const Vec3 q = rod.end0_S + (0.5 + arm / pr.length) * (rod.end1_S - rod.end0_S);  // the axis point pushed
  const double Rt = sc.afm.interaction.contact.radius;
  const double bottom = q.z() - pr.radius;
  const double dz = bottom + pr.apex_height + Rt - q.z();
  const double reach = Rt + pr.radius + pr.gap;
  const double dy = std::sqrt(std::max(0.0, reach * reach - dz * dz));
  Stage st;
  if (statics) st.statics_load = statics_peak_load(rested, scan, sc.object_world, q, pr.push);
  sc.start = runtime::StartPoint::kGiven;
  sc.start_xyz = Vec3(q.x(), q.y() - dy, bottom + pr.apex_height);
  sc.device = "scripted";
  const double t_push = pr.push / pr.speed;
  const Vec3 along(0.0, 0.0, -pr.push / sc.position_scale);  // +y of S is -z of D
  sc.waypoints = {{0.0, Vec3::Zero(), master::kButtonDeadman},
                  {pr.hold, Vec3::Zero(), master::kButtonDeadman},
                  {pr.hold + t_push, along, master::kButtonDeadman},
                  {2.0 * pr.hold + t_push, along, master::kButtonDeadman}};
  runtime::TeleopStack stack(sc);
  const objects::ObjectWorld& world = *stack.object_world();
  st.start = world.object(0);
  const double angle0 = axis_angle(world);
  const Vec3 view = q + Vec3(0.0, 0.5 * pr.push, 0.0);
  if (!out.empty())
    write_push_frame(stack, world, sc.start_xyz, Vec3::Zero(), view, {}, config.render,
                     out / (std::string(name) + "_before.png"));
  st.trace = run_recorded(stack, ticks_for(2.0 * pr.hold + t_push, sc.session.rate_hz), {}, progress);
  st.rotation = axis_angle(world) - angle0;
  for (const objects::ObjectState& o : world.objects()) st.peak_strain = std::max(st.peak_strain, o.peak_strain);
  st.pieces = pieces_of(world);
  st.broken = world.counters().breaks > 0;
  if (!out.empty()) {
    write_trace_csv(st.trace, out / (std::string(name) + "_trace.csv"), true);
    std::vector<Vec3> path;
    for (const TraceRow& row : st.trace) path.push_back(row.object_S);
    write_push_frame(stack, world, st.trace.back().p_ST, st.trace.back().f_T_S, view, path, config.render,
                     out / (std::string(name) + "_after.png"));
  }
  return st;
}

}  // namespace

PushRodResult run_push_rod(const ExperimentConfig& config, const std::filesystem::path& out, const Progress& progress) {
  const PushRodParams& pr = config.push_rod;
  check(pr);
  if (!out.empty()) std::filesystem::create_directories(out);
  const auto half = [&](double from) {
    return Progress([&progress, from](double f) {
      if (progress) progress(from + 0.5 * f);
    });
  };
  // (the chain's statics are the end push's prediction; the middle push's is the rigid rod's strain)
  const Stage end = push_at(config, pr.end_arm * pr.length, true, out, "end", half(0.0));
  const Stage middle = push_at(config, 0.0, false, out, "middle", half(0.5));

  PushRodResult r;
  r.rotation_deg = std::abs(end.rotation) * 180.0 / std::numbers::pi;
  r.end_broken = end.broken;
  for (const TraceRow& row : end.trace) r.end_peak_force_N = std::max(r.end_peak_force_N, -row.f_truth_S.y());
  r.max_bending_strain = middle.peak_strain;
  r.broken = middle.broken;
  r.pieces = middle.pieces;
  r.end_trace = end.trace;
  r.middle_trace = middle.trace;
  // The statics without the tip's push down: friction per length f = mu (w' + f_ad').
  const objects::ObjectState& o = end.start;
  const double f = o.friction * (o.weight + o.adhesion);
  const double L = pr.length, e = pr.end_arm * L;
  r.predicted_rotation_load_N = objects::rod_rotation_threshold(f, L, e);
  r.predicted_translation_load_N = f * L;
  r.predicted_chain_rotation_load_N = end.statics_load;
  r.predicted_end_strain =
      objects::rod_push_peak_strain(r.predicted_rotation_load_N, L, e, o.radius, o.youngs_modulus, o.second_moment);
  r.predicted_middle_strain =
      objects::rod_peak_strain(r.predicted_translation_load_N, L, o.radius, o.youngs_modulus, o.second_moment);
  r.breaking_strain = o.breaking_strain;
  if (!out.empty()) {
    write_json({{"rotation_deg", r.rotation_deg},
                {"end_broken", r.end_broken},
                {"end_peak_force_N", r.end_peak_force_N},
                {"max_bending_strain", r.max_bending_strain},
                {"broken", r.broken},
                {"pieces", r.pieces},
                {"predicted_rotation_load_N", r.predicted_rotation_load_N},
                {"predicted_chain_rotation_load_N", r.predicted_chain_rotation_load_N},
                {"predicted_translation_load_N", r.predicted_translation_load_N},
                {"predicted_end_strain", r.predicted_end_strain},
                {"predicted_middle_strain", r.predicted_middle_strain},
                {"breaking_strain", r.breaking_strain},
                {"config", config.source}},
               out / "summary.json");
  }
  if (progress) progress(1.0);
  return r;
}

}  // namespace telenano::experiment
