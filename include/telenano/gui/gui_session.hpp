// What the GUI shows and drives: a teleoperation session (runtime::Session on
// its haptic thread), the device the operator holds, the scan the slave
// touches, and the few numbers of the instrument the view needs.
//
// Two kinds exist. The GUI's own (a runtime::TeleopStack built from its
// settings, the simulated AFM in this process), rebuilt whenever a panel's
// Apply changes the settings; and one handed in from outside
// (GuiOptions::external_session), whose slave runs elsewhere, e.g. `telenano
// master --gui`: a slave station over DDS. The GUI neither builds, rebuilds
// nor owns an outside session; its settings panels show, and do not change,
// what that session was started with.
//
// Threads: every call is made on the GUI thread, which is the session's
// control and viewer thread (Session's post, latest, pop_deformation).
#pragma once

#include <cstdint>
#include <string>

#include "telenano/core/math.hpp"
#include "telenano/master/haptic_device.hpp"
#include "telenano/master/virtual_device.hpp"
#include "telenano/objects/scene.hpp"
#include "telenano/runtime/session.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::gui {

class GuiRescans;

class GuiSession {
 public:
  virtual ~GuiSession() = default;

  virtual runtime::Session& session() = 0;
  virtual master::HapticDevice& device() = 0;
  // The device the mouse drives, when the session's device is the virtual one; else nullptr.
  virtual master::VirtualDevice* virtual_device() = 0;
  // The scan the slave touches (a local copy when the slave is elsewhere).
  virtual const surface::HeightMap& scan() const = 0;
  virtual const std::string& surface_format() const = 0;
  // The objects on the scan now (none when the session has no scene), and a
  // count that changes whenever they do (the view redraws them then).
  virtual objects::Scene objects() const { return {}; }
  virtual std::uint64_t objects_version() const { return 0; }
  // The object the tip pushed last (its number in objects()), or -1 when none has moved.
  virtual long pushed_object() const { return -1; }
  // The session's rescans and the operator's picture (gui_rescans.hpp;
  // docs/imaging.md, "Local rescans"), polled once a frame on the GUI
  // thread; nullptr when the session cannot rescan. The GUI's own session
  // rescans in process (its objects() then come from the rescans' replica
  // of the object feed: a feed is read once), `master --gui` over DDS.
  virtual GuiRescans* rescans() { return nullptr; }
  // The surface point the tip started over, in S [m].
  virtual Vec3 start_point() const = 0;
  virtual double kz() const = 0;          // cantilever normal stiffness [N/m]
  virtual double tip_radius() const = 0;  // [m]
  // Starts the haptic thread (and whatever the session runs beside it).
  virtual void start() = 0;
  // Where the slave runs, for the panels: "" for the GUI's own simulated
  // AFM, else a line such as "slave station synthetic:tips on DDS domain 0".
  virtual std::string remote() const { return {}; }
  // The link to that slave in a line (round trip, losses), "" when local.
  virtual std::string link_status() const { return {}; }
};

}  // namespace telenano::gui
