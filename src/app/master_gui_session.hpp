// `telenano master --gui`: the master station (its session, its device, its
// link to the slave station over DDS) seen by the GUI as an external
// gui::GuiSession. The view needs the scan the station touches: it is read
// here from the station's own spec (a synthetic:NAME spec, or a file at the
// same path), or from a local copy given instead, and must have the station's
// size in pixels and metres. With the station's rescans (made with
// MasterStationParams::poll_rescans off) the GUI's Rescan panel drives them
// (master_gui_rescans.hpp).
#pragma once

#include <memory>
#include <string>

#include "master_gui_rescans.hpp"
#include "telenano/gui/gui_session.hpp"
#include "telenano/net/master_station.hpp"

namespace telenano::app {

class MasterGuiSession final : public gui::GuiSession {
 public:
  // `local_scan`: the file to show instead of the station's spec ("" : the
  // spec itself). `where` names the domain and namespace for the panels.
  // Throws FileError/FormatError naming the file, or Error when the scan read
  // is not the station's (its size differs), or when the station polls
  // its rescans itself (the GUI's thread must).
  MasterGuiSession(net::MasterStation& station, const std::string& local_scan, std::string where);

  bool started() const noexcept { return started_; }

  runtime::Session& session() override { return station_.session(); }
  master::HapticDevice& device() override { return station_.device(); }
  master::VirtualDevice* virtual_device() override { return virtual_; }
  const surface::HeightMap& scan() const override { return scan_; }
  const std::string& surface_format() const override { return format_; }
  Vec3 start_point() const override { return station_.station().start; }
  double kz() const override { return station_.station().kz; }
  double tip_radius() const override { return station_.station().tip_radius; }
  // The station's objects as rt/<ns>/slave/objects brings them.
  objects::Scene objects() const override { return station_.remote().objects(); }
  std::uint64_t objects_version() const override { return station_.remote().objects_changes(); }
  // The object that moved farthest in the last change of the feed.
  long pushed_object() const override;
  gui::GuiRescans* rescans() override { return rescans_.get(); }
  void start() override;
  std::string remote() const override;
  std::string link_status() const override;

 private:
  net::MasterStation& station_;
  surface::HeightMap scan_;
  std::string format_;
  master::VirtualDevice* virtual_ = nullptr;
  std::string where_;
  bool started_ = false;
  std::unique_ptr<MasterGuiRescans> rescans_;  // nullptr without the station's rescans
  mutable objects::Scene seen_;                // the objects pushed_object() last compared
  mutable std::uint64_t seen_version_ = 0;
  mutable long pushed_ = -1;
};

}  // namespace telenano::app
