// Everything one teleoperation run needs, built from one configuration: the
// surface, a haptic device, the bilateral controller, the simulated AFM, an
// optional deformer for plastic marks, and the Session that runs them. The
// `run` command, `bench loop`, the GUI and the experiments all build their
// loop here, so they run the same pipeline.
//
// Placement: the coarse stage puts the undeflected tip `start_clearance`
// above the surface point it starts over (the highest pixel, or the centre of
// the scan), the fine stage at 0; the controller takes that as its hold point
// and indexes the master on engagement, so the master's motion is relative:
// 30 mm down at alpha_p = 1e-6 moves the tip 30 nm down.
//
// Not real-time: construction reads files and allocates; use session() for
// the loop.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "telenano/control/bilateral_controller.hpp"
#include "telenano/deformation/surface_deformer.hpp"
#include "telenano/master/haptic_device.hpp"
#include "telenano/master/scripted_device.hpp"
#include "telenano/master/simulated_hand.hpp"
#include "telenano/master/virtual_device.hpp"
#include "telenano/objects/object_world.hpp"
#include "telenano/objects/scene.hpp"
#include "telenano/runtime/session.hpp"
#include "telenano/runtime/stack_fixtures.hpp"
#include "telenano/slave/simulated_afm.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::runtime {

enum class StartPoint {
  kHighest,  // start_clearance above the highest pixel
  kCentre,   // start_clearance above the centre of the scan
  kLowest,   // start_clearance above the lowest pixel (the substrate between features)
  kGiven,    // the undeflected tip at start_xyz
};

// A built-in master motion (paper Sec. 5), in the device frame D.
struct ProfileParams {
  std::string name = "approach-retract";  // approach-retract | lateral-sweep | raster | hold
  double depth = 30e-3;                   // approach-retract: master travel down [m] (x alpha_p at the tip)
  double approach_time = 2.0;             // [s]
  double hold_time = 0.5;                 // [s]
  double retract_time = 2.0;              // [s]
  double width = 40e-3;                   // lateral-sweep and raster: line length [m]
  double period = 2.0;                    // lateral-sweep: triangle period [s]
  int cycles = 2;                         // lateral-sweep [-]
  double height = 40e-3;                  // raster: extent across the lines [m]
  int lines = 5;                          // raster [-]
  double line_time = 1.0;                 // raster [s]
};

struct StackConfig {
  std::string surface = "synthetic:tips";  // surface::load_surface spec
  int channel = -1;                        // channel id; -1: the first channel in metres
  std::string objects_file;                // scene file of objects on the scan ("": `objects` below)
  objects::Scene objects;                  // objects on the scan when objects_file is "" (x, y; z from resting)
  // How the objects are pushed (objects/object_world.hpp); the tip radius is
  // always the instrument's (afm.interaction.contact.radius).
  objects::ObjectWorldParameters object_world;
  StartPoint start = StartPoint::kHighest;
  double start_clearance = 20e-9;  // tip above the surface at the start [m], > 0
  Vec3 start_xyz = Vec3::Zero();   // kGiven: the undeflected tip's start in S [m]

  std::string device = "scripted";          // virtual | scripted | hand | replay
  std::string device_spec = "touch";        // master::find_device_spec key (scripted, hand, replay)
  ProfileParams profile;                    // scripted and hand, unless trajectory_csv is given
  std::string trajectory_csv;               // scripted and hand: a CSV of waypoints instead
  std::vector<master::Waypoint> waypoints;  // scripted and hand: these waypoints instead (if not empty)
  std::string replay_session;               // replay: a recorded session file
  master::HandParams hand;                  // hand: the operator's grip

  control::Architecture architecture = control::Architecture::kPositionForce;
  double position_scale = 1e-6;  // alpha_p [-] (paper: 1e-5 .. 1e-7)
  double force_scale = 5e6;      // alpha_f [-]: 80 nN -> 0.4 N at the hand
  bool passivity = true;         // Hannaford-Ryu controller on
  // The force fed back (control/force_estimator.hpp): the Kalman estimate of
  // the sensed force, its measurement noise from the instrument's sensor.
  control::ForceFilter force_filter = control::ForceFilter::kKalman;
  double force_filter_tracking_index = control::kDefaultTrackingIndex;  // lambda [-], > 0
  double force_filter_gate = control::kDefaultForceGate;  // re-initialise past this many RMS [-]; 0: never
  // lambda of the lateral axes out of contact [-]; 0: force_filter_tracking_index there too.
  double force_filter_free_lateral_tracking_index = control::kDefaultFreeLateralTrackingIndex;
  double local_damping = 0.0;  // [N s/m]
  bool require_deadman = true;
  // Virtual fixtures at the start (docs/control.md; the session changes them
  // with Session::set_fixtures). Keep-out regions around objects are sized
  // from `objects` (resolve_fixture_objects), the max-force fixture from
  // the instrument's Fz_max.
  control::FixtureSet fixtures;

  slave::SimulatedAfmParameters afm;     // the paper's instrument by default
  double max_substep = 10e-6;            // longest slave substep [s]: afm.substeps is raised to keep it
  bool plastic_marks = false;            // the slave feels permanent dents (deformation module)
  deformation::DeformerParams deformer;  // used for plastic marks (and by the viewer)

  SessionParams session;
};

// The approach-retract profile once over `seconds` of loop time (40 %
// approach, 20 % hold in contact, 40 % retract) and the session's duration
// set to it: how the loop benchmarks and the loop-times experiment time the
// tick with and without contact.
void approach_retract_for(StackConfig& config, double seconds);

// The start point in S of a map: the highest or lowest pixel, or the centre [m].
Vec3 start_point(const surface::HeightMap& map, StartPoint where);

// The pieces TeleopStack is built from, for a stack whose slave runs
// elsewhere (the net module's master and slave stations build the same
// device, controller and instrument from the same configuration). All are
// setup calls: they may allocate and throw what the constructor documents.

// The scan `config.surface` names, its channel picked and validated;
// `format` (when not null) receives the file format.
surface::HeightMap load_stack_scan(const StackConfig& config, std::string* format = nullptr);
// The objects on `scan`, validated and resting on it: objects_file's when it
// names one (errors name the file), else config.objects (errors name
// "objects"). Throws FileError, FormatError or InvalidParameter naming the
// object ("sphere 2 of 3") and the key.
objects::Scene load_stack_objects(const StackConfig& config, const surface::HeightMap& scan);
// The objects' world for `scene` on `scan` with the configuration's push
// parameters and the instrument's tip radius; nullptr for an empty scene.
std::unique_ptr<objects::ObjectWorld> make_stack_objects(const StackConfig& config, const objects::Scene& scene,
                                                         const surface::HeightMap& scan);
// The surface point the tip starts over in S [m] (kGiven: start_xyz).
Vec3 stack_start(const StackConfig& config, const surface::HeightMap& scan);
// The haptic device the configuration names (not opened yet).
std::unique_ptr<master::HapticDevice> make_stack_device(const StackConfig& config);
// The controller's parameters for `spec`: scaling with the PHANToM mapping,
// architecture, passivity, damping, deadman, the instrument's eq. 10 gains,
// the force filter (stack_force_filter).
control::ControllerParams stack_controller_params(const StackConfig& config, const master::DeviceSpec& spec);
// The force filter of the configuration, its measurement noise that of the
// configuration's sensor and cantilever (slave::ForceSensor::force_noise). Throws what
// their constructors throw (InvalidParameter "sensor.*", the cantilever's names).
control::ForceEstimatorParams stack_force_filter(const StackConfig& config);
// The instrument's parameters: substeps raised to keep max_substep at the
// loop rate, the coarse stage `start_clearance` above `start` (kGiven: at it).
slave::SimulatedAfmParameters stack_afm_parameters(const StackConfig& config, const Vec3& start);

class TeleopStack {
 public:
  // Builds and validates everything (InvalidParameter naming the field,
  // FileError/FormatError naming the file). Opens and calibrates the device.
  explicit TeleopStack(const StackConfig& config);
  ~TeleopStack();
  TeleopStack(const TeleopStack&) = delete;
  TeleopStack& operator=(const TeleopStack&) = delete;

  const StackConfig& config() const noexcept { return config_; }
  const surface::HeightMap& scan() const noexcept { return scan_; }
  // The objects resting on the scan (load_stack_objects), as they were at the start.
  const objects::Scene& objects() const noexcept { return objects_; }
  // The objects the slave pushes, as they are now (nullptr without objects).
  // The haptic thread changes them: read them only while the session is not
  // running, or through Session::pop_object.
  const objects::ObjectWorld* object_world() const noexcept { return world_.get(); }
  const std::string& surface_format() const noexcept { return format_; }
  master::HapticDevice& device() noexcept { return *device_; }
  // The virtual device when config.device is "virtual", else nullptr.
  master::VirtualDevice* virtual_device() noexcept { return virtual_; }
  control::BilateralController& controller() noexcept { return *controller_; }
  slave::SimulatedAfm& afm() noexcept { return *afm_; }
  deformation::SurfaceDeformer* deformer() noexcept { return deformer_.get(); }
  Session& session() noexcept { return *session_; }
  // The surface point the tip starts over in S [m] (kGiven: the point below start_xyz).
  const Vec3& start() const noexcept { return start_; }

 private:
  StackConfig config_;
  surface::HeightMap scan_;
  objects::Scene objects_;
  std::string format_;
  Vec3 start_ = Vec3::Zero();
  std::unique_ptr<ScanHeights> heights_;  // the height hold's surface
  std::unique_ptr<master::HapticDevice> device_;
  master::VirtualDevice* virtual_ = nullptr;
  std::unique_ptr<control::BilateralController> controller_;
  std::unique_ptr<deformation::SurfaceDeformer> deformer_;
  std::unique_ptr<slave::SimulatedAfm> afm_;
  std::unique_ptr<objects::ObjectWorld> world_;
  std::unique_ptr<Session> session_;
};

}  // namespace telenano::runtime
