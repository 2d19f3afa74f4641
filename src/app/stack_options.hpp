// Command-line options shared by every command that builds a teleoperation
// stack (run, bench loop, gui, experiments): surface, device, scaling.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "parse_values.hpp"
#include "telenano/control/fixture_spec.hpp"
#include "telenano/core/error.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::app {

struct StackOptions {
  std::string surface = "synthetic:tips";
  int channel = -1;
  std::string objects;  // scene file ("" : no objects)
  std::string device = "scripted";
  std::string device_spec = "touch";
  std::string profile = "approach-retract";
  std::string trajectory;
  std::string replay;
  std::string architecture = "position-force";
  double alpha_p = 1e-6;
  double alpha_f = 5e6;
  bool no_passivity = false;
  std::string force_filter = "kalman";  // off | kalman (control/force_estimator.hpp)
  double rate = 1000.0;
  double clearance = 20e-9;
  bool plastic = false;
  std::uint64_t seed = 1;
  std::string start;  // X,Y,Z: the undeflected tip's start in S [m] ("": above the scan's highest point)
  std::vector<std::string> fixtures;  // --fixture SPEC, each (control/fixture_spec.hpp)
};

// The operator's side: device and motion (`device_help` lists the devices
// the command offers), scaling, architecture, passivity, force filter and rate.
inline void add_operator_options(CLI::App& cmd, StackOptions& o, const char* device_help,
                                 const char* passivity_help = "Switch the passivity controller off") {
  cmd.add_option("--device", o.device, device_help)->capture_default_str();
  cmd.add_option("--device-spec", o.device_spec,
                 "Device model for scripted/hand/replay: touch, omni, touchx, premium15, falcon")
      ->capture_default_str();
  cmd.add_option("--profile", o.profile, "Built-in master motion: approach-retract, lateral-sweep, raster, hold")
      ->capture_default_str();
  cmd.add_option("--trajectory", o.trajectory, "CSV of waypoints t,x,y,z[,buttons] instead of --profile");
  cmd.add_option("--replay", o.replay, "Recorded session for --device replay");
  cmd.add_option("--architecture", o.architecture, "position-force or position-position")->capture_default_str();
  cmd.add_option("--alpha-p", o.alpha_p, "Position scale alpha_p [-] (paper: 1e-5 .. 1e-7)")->capture_default_str();
  cmd.add_option("--alpha-f", o.alpha_f, "Force scale alpha_f [-]")->capture_default_str();
  cmd.add_flag("--no-passivity", o.no_passivity, passivity_help);
  cmd.add_option("--force-filter", o.force_filter,
                 "The force fed back: kalman (the estimate from the sensor model) or off (as sensed)")
      ->capture_default_str();
  cmd.add_option("--rate", o.rate, "Haptic rate [Hz], 100 .. 20000")->capture_default_str();
}

// --objects FILE: what every command that takes --surface takes beside it.
inline void add_objects_option(CLI::App& cmd, std::string& file) {
  cmd.add_option("--objects", file, "Scene file (TOML) of spheres and rods resting on the scan (docs/objects.md)");
}

// --fixture SPEC, repeatable: the operator's virtual fixtures (docs/control.md).
inline void add_fixture_option(CLI::App& cmd, std::vector<std::string>& fixtures) {
  cmd.add_option("--fixture", fixtures,
                 "A virtual fixture, repeatable (SI units; docs/control.md): height=H, force=F[,bandwidth=HZ], "
                 "line=X0,Y0,X1,Y1[,compliance=C], keep-out=X,Y,R (cylinder) | X,Y,Z,R (sphere) | "
                 "object:N[,margin=M], max-force=FRACTION; each with [,k=N/m][,b=N s/m]")
      ->expected(1)
      ->take_all();
}

// A whole in-process stack: the surface, the operator's side and the instrument.
inline void add_stack_options(CLI::App& cmd, StackOptions& o) {
  cmd.add_option("--surface", o.surface, "Scan file or synthetic:NAME[,key=value...]")->capture_default_str();
  cmd.add_option("--channel", o.channel, "Channel id of the scan (default: the first height channel)");
  add_objects_option(cmd, o.objects);
  add_operator_options(cmd, o, "virtual, scripted, hand (simulated operator) or replay");
  cmd.add_option("--clearance", o.clearance, "Tip above the surface at the start [m]")->capture_default_str();
  cmd.add_option("--start", o.start,
                 "The undeflected tip's start X,Y,Z in S [m] (default: --clearance above the "
                 "scan's highest point)");
  cmd.add_flag("--plastic", o.plastic, "Dents stay and the slave feels them (scratching, pushing)");
  cmd.add_option("--seed", o.seed, "Noise seed of the simulated AFM")->capture_default_str();
  add_fixture_option(cmd, o.fixtures);
}

inline runtime::StackConfig to_stack_config(const StackOptions& o) {
  runtime::StackConfig c;
  c.surface = o.surface;
  c.channel = o.channel;
  c.objects_file = o.objects;
  c.device = o.device;
  c.device_spec = o.device_spec;
  c.profile.name = o.profile;
  c.trajectory_csv = o.trajectory;
  c.replay_session = o.replay;
  if (o.architecture == "position-force") {
    c.architecture = control::Architecture::kPositionForce;
  } else if (o.architecture == "position-position") {
    c.architecture = control::Architecture::kPositionPosition;
  } else {
    throw InvalidParameter("--architecture", o.architecture, "must be position-force or position-position");
  }
  c.position_scale = o.alpha_p;
  c.force_scale = o.alpha_f;
  c.passivity = !o.no_passivity;
  c.force_filter = control::parse_force_filter("--force-filter", o.force_filter);
  c.session.rate_hz = o.rate;
  c.start_clearance = o.clearance;
  c.plastic_marks = o.plastic;
  c.afm.seed = o.seed;
  c.fixtures = control::parse_fixtures(o.fixtures, "--fixture");
  if (!o.start.empty()) {
    const auto xyz = parse_numbers<3>("--start", o.start, ',', "expects X,Y,Z [m]");
    c.start = runtime::StartPoint::kGiven;
    c.start_xyz = Vec3(xyz[0], xyz[1], xyz[2]);
  }
  return c;
}

}  // namespace telenano::app
