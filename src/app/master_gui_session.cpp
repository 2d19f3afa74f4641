#include "master_gui_session.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/net/master_rescans.hpp"

namespace telenano::app {

MasterGuiSession::MasterGuiSession(net::MasterStation& station, const std::string& local_scan, std::string where)
    : station_(station), where_(std::move(where)) {
  const net::StationConfigMessage& sc = station.station();
  // The cheap check first: an old station is refused before a large scan is read.
  if (!(std::isfinite(sc.kz) && sc.kz > 0.0))
    throw Error(
        fmt::format("the slave station ({}) sent no cantilever stiffness (kz {}): it is older than this "
                    "master",
                    sc.surface, sc.kz));
  scan_ = net::load_station_scan(sc, local_scan, &format_);
  virtual_ = dynamic_cast<master::VirtualDevice*>(&station.device());
  if (station.rescans() != nullptr) {
    if (station.params().poll_rescans)
      throw Error(
          "master --gui: the station polls its rescans on its publisher thread; the GUI's thread is the "
          "session's control thread and must (MasterStationParams::poll_rescans off)");
    rescans_ = std::make_unique<MasterGuiRescans>(station.session(), *station.rescans());
  }
  seen_ = station.remote().objects();
  seen_version_ = station.remote().objects_changes();
}

long MasterGuiSession::pushed_object() const {
  const std::uint64_t v = station_.remote().objects_changes();
  if (v == seen_version_) return pushed_;
  seen_version_ = v;
  objects::Scene now = station_.remote().objects();
  // Numbered as the feed numbers them: spheres, then rods. Objects that
  // came or went (a rod broke) leave the last answer as it was.
  if (now.spheres.size() == seen_.spheres.size() && now.rods.size() == seen_.rods.size()) {
    double farthest = 0.0;
    const auto consider = [&](double d, std::size_t i) {
      if (d <= farthest) return;
      farthest = d;
      pushed_ = static_cast<long>(i);
    };
    for (std::size_t i = 0; i < now.spheres.size(); ++i)
      consider((now.spheres[i].centre_S - seen_.spheres[i].centre_S).norm(), i);
    for (std::size_t i = 0; i < now.rods.size(); ++i)
      consider(std::max((now.rods[i].end0_S - seen_.rods[i].end0_S).norm(),
                        (now.rods[i].end1_S - seen_.rods[i].end1_S).norm()),
               now.spheres.size() + i);
  }
  seen_ = std::move(now);
  return pushed_;
}

void MasterGuiSession::start() {
  station_.start();
  started_ = true;
}

std::string MasterGuiSession::remote() const {
  const net::StationConfigMessage& sc = station_.station();
  return fmt::format("slave station over DDS ({}): {} at {:.0f} Hz, {} substeps", where_, sc.surface, sc.rate_hz,
                     sc.substeps);
}

std::string MasterGuiSession::link_status() const {
  const net::LinkSnapshot s = station_.remote().link().snapshot();
  return fmt::format("link {}: rtt p50 {:.0f} us, p99 {:.0f} us; lost {}, late {}, link losses {}",
                     s.up ? "up" : "down", 1e6 * s.rtt_p50, 1e6 * s.rtt_p99, s.lost, s.late, s.link_losses);
}

}  // namespace telenano::app
