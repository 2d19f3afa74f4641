#include "telenano/runtime/teleop_stack.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "telenano/control/scaling.hpp"
#include "telenano/core/error.hpp"
#include "telenano/master/device_specs.hpp"
#include "telenano/master/replay_device.hpp"
#include "telenano/master/scripted_device.hpp"
#include "telenano/master/simulated_hand.hpp"
#include "telenano/objects/scene_file.hpp"
#include "telenano/runtime/recorder_reader.hpp"
#include "telenano/surface/load_surface.hpp"

namespace telenano::runtime {

namespace {

surface::HeightMap pick_channel(surface::SurfaceFile file, int id, const std::string& spec) {
  if (id >= 0) {
    surface::HeightMap m = file.channel(id);
    if (m.z_unit != "m")
      throw InvalidParameter("channel", std::to_string(id),
                             "must hold heights in metres (this one is in \"" + m.z_unit + "\")");
    return m;
  }
  for (auto& c : file.channels)
    if (c.z_unit == "m") return std::move(c);
  throw FormatError(spec, file.format, "has no height channel in metres (the slave touches topography only)");
}

master::Trajectory profile_trajectory(const ProfileParams& p) {
  const Vec3 origin = Vec3::Zero();
  if (p.name == "approach-retract")
    return master::Trajectory::approach_retract(origin, p.depth, p.approach_time, p.hold_time, p.retract_time);
  if (p.name == "lateral-sweep") return master::Trajectory::lateral_sweep(origin, p.width, p.period, p.cycles);
  if (p.name == "raster")
    return master::Trajectory::raster(Vec3(-0.5 * p.width, 0.0, -0.5 * p.height), p.width, p.height, p.lines,
                                      p.line_time);
  if (p.name == "hold")
    return master::Trajectory(std::vector<master::Waypoint>{{0.0, origin, master::kButtonDeadman},
                                                            {p.hold_time, origin, master::kButtonDeadman}});
  throw InvalidParameter("profile", p.name, "must be approach-retract, lateral-sweep, raster or hold");
}

master::Trajectory trajectory_of(const StackConfig& c) {
  if (!c.waypoints.empty()) return master::Trajectory(c.waypoints);
  if (!c.trajectory_csv.empty()) return master::Trajectory::from_csv(c.trajectory_csv);
  return profile_trajectory(c.profile);
}

// The substep and start clearance, checked before anything is loaded.
void check_placement(const StackConfig& config) {
  if (!(std::isfinite(config.max_substep) && config.max_substep > 0.0 && config.max_substep <= 1e-4))
    throw InvalidParameter("max_substep", config.max_substep, "must be in (0, 1e-4] s");
  if (!(std::isfinite(config.start_clearance) && config.start_clearance > 0.0))
    throw InvalidParameter("start_clearance", config.start_clearance, "must be finite and > 0 m");
}

}  // namespace

void approach_retract_for(StackConfig& config, double seconds) {
  config.profile.name = "approach-retract";
  config.profile.approach_time = 0.4 * seconds;
  config.profile.hold_time = 0.2 * seconds;
  config.profile.retract_time = 0.4 * seconds;
  config.session.duration = seconds;
}

Vec3 start_point(const surface::HeightMap& map, StartPoint where) {
  std::size_t best = (map.yres / 2) * map.xres + map.xres / 2;
  if (where == StartPoint::kHighest || where == StartPoint::kLowest) {
    const bool high = where == StartPoint::kHighest;
    for (std::size_t i = 0; i < map.data.size(); ++i)
      if (high ? map.data[i] > map.data[best] : map.data[i] < map.data[best]) best = i;
  }
  const std::size_t r = best / map.xres, col = best % map.xres;
  return Vec3(map.x_of_col(col), map.y_of_row(r), map.data[best]);
}

surface::HeightMap load_stack_scan(const StackConfig& config, std::string* format) {
  check_placement(config);
  surface::SurfaceFile file = surface::load_surface(config.surface);
  if (format != nullptr) *format = file.format;
  surface::HeightMap scan = pick_channel(std::move(file), config.channel, config.surface);
  scan.validate("surface");
  return scan;
}

objects::Scene load_stack_objects(const StackConfig& config, const surface::HeightMap& scan) {
  if (!config.objects_file.empty()) return objects::load_scene_on(config.objects_file, scan);
  objects::Scene scene = config.objects;
  objects::validate(scene, objects::area_of(scan), "objects");
  objects::rest_on(scene, scan, "objects");
  return scene;
}

std::unique_ptr<objects::ObjectWorld> make_stack_objects(const StackConfig& config, const objects::Scene& scene,
                                                         const surface::HeightMap& scan) {
  if (scene.empty()) return nullptr;
  objects::ObjectWorldParameters p = config.object_world;
  p.tip_radius = config.afm.interaction.contact.radius;
  return std::make_unique<objects::ObjectWorld>(scene, scan, p);
}

Vec3 stack_start(const StackConfig& config, const surface::HeightMap& scan) {
  if (config.start != StartPoint::kGiven) return start_point(scan, config.start);
  if (!config.start_xyz.allFinite()) throw InvalidParameter("start_xyz", "non-finite", "must be a finite point in S");
  return config.start_xyz;
}

std::unique_ptr<master::HapticDevice> make_stack_device(const StackConfig& c) {
  if (c.device == "virtual") return std::make_unique<master::VirtualDevice>();
  const master::DeviceSpec& spec = master::find_device_spec(c.device_spec).spec;
  if (c.device == "scripted") return std::make_unique<master::ScriptedDevice>(trajectory_of(c), spec);
  if (c.device == "hand") {
    master::Trajectory t = trajectory_of(c);
    const Vec3 p0 = t.at(t.start_time()).p_DM;
    return std::make_unique<master::SimulatedHand>(c.hand, std::move(t), p0, spec);
  }
  if (c.device == "replay") {
    if (c.replay_session.empty())
      throw InvalidParameter("replay_session", "", "must name a recorded session file for the replay device");
    return std::make_unique<master::ReplayDevice>(to_replay_frames(read_recording(c.replay_session)), spec);
  }
  throw InvalidParameter("device", c.device, "must be virtual, scripted, hand or replay");
}

control::ControllerParams stack_controller_params(const StackConfig& config, const master::DeviceSpec& spec) {
  control::ControllerParams cp = control::ControllerParams::for_device(spec);
  cp.architecture = config.architecture;
  cp.scaling.position_scale = config.position_scale;
  cp.scaling.force_scale = config.force_scale;
  cp.scaling.R_SD = control::phantom_to_sample();
  cp.passivity.enabled = config.passivity;
  cp.local_damping = config.local_damping;
  cp.require_deadman = config.require_deadman;
  cp.stage_gains = config.afm.gains;
  cp.force_filter = stack_force_filter(config);
  return cp;
}

control::ForceEstimatorParams stack_force_filter(const StackConfig& config) {
  control::ForceEstimatorParams f;
  f.mode = config.force_filter;
  f.tracking_index = config.force_filter_tracking_index;
  f.gate = config.force_filter_gate;
  f.free_lateral_tracking_index = config.force_filter_free_lateral_tracking_index;
  const physics::Cantilever cantilever(config.afm.cantilever);
  f.measurement_noise = slave::ForceSensor(config.afm.sensor, cantilever, config.afm.cantilever_mode)
                            .force_noise(0.5 * config.session.rate_hz);
  control::validate(f);
  return f;
}

slave::SimulatedAfmParameters stack_afm_parameters(const StackConfig& config, const Vec3& start) {
  check_placement(config);
  slave::SimulatedAfmParameters ap = config.afm;
  // The stage servo closes at twice the stage resonance (6 kHz in z): its
  // substep must stay near 10 us whatever the haptic rate, so the substep
  // count follows the rate (100 at 1 kHz, 10 at 10 kHz).
  ap.substeps =
      std::max(ap.substeps, static_cast<int>(std::ceil(1.0 / (config.session.rate_hz * config.max_substep) - 1e-9)));
  ap.stage.coarse.position =
      config.start == StartPoint::kGiven ? start : Vec3(start.x(), start.y(), start.z() + config.start_clearance);
  return ap;
}

TeleopStack::TeleopStack(const StackConfig& config) : config_(config) {
  scan_ = load_stack_scan(config, &format_);
  objects_ = load_stack_objects(config, scan_);
  start_ = stack_start(config, scan_);

  device_ = make_stack_device(config);
  virtual_ = dynamic_cast<master::VirtualDevice*>(device_.get());
  device_->open();
  device_->calibrate();

  const slave::SimulatedAfmParameters ap = stack_afm_parameters(config, start_);
  if (config.plastic_marks) {
    deformation::DeformerParams dp = config.deformer;
    dp.recovery = deformation::Recovery::kPlastic;
    deformer_ = std::make_unique<deformation::SurfaceDeformer>(scan_, dp);
    afm_ = std::make_unique<slave::SimulatedAfm>(ap, deformer_->deformed());
  } else {
    afm_ = std::make_unique<slave::SimulatedAfm>(ap, scan_);
  }
  // The fixtures see the scan (the master's copy of the surface), the
  // cantilever's stiffness and the instrument's Fz_max.
  heights_ = std::make_unique<ScanHeights>(scan_);
  control::ControllerParams cp = stack_controller_params(config, device_->spec());
  cp.fixtures = resolve_fixture_objects(config.fixtures, objects_, config.afm.interaction.contact.radius);
  cp.fixture_context = {heights_.get(), afm_->cantilever().kz(), afm_->status().max_force};
  controller_ = std::make_unique<control::BilateralController>(cp, device_->spec());
  world_ = make_stack_objects(config, objects_, scan_);
  if (world_) afm_->attach_objects(world_.get());
  session_ = std::make_unique<Session>(SessionParts{*device_, *controller_, *afm_, deformer_.get(), world_.get()},
                                       config.session);
}

TeleopStack::~TeleopStack() {
  if (session_) session_->stop();
  if (device_) device_->close();
}

}  // namespace telenano::runtime
