#include "master_gui_session.hpp"

#include <cmath>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::app {
namespace {

bool same_length(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

}  // namespace

MasterGuiSession::MasterGuiSession(net::MasterStation& station, const std::string& local_scan, std::string where)
    : station_(station), where_(std::move(where)) {
  const net::StationConfigMessage& sc = station.station();
  // The cheap check first: an old station is refused before a large scan is read.
  if (!(std::isfinite(sc.kz) && sc.kz > 0.0))
    throw Error(
        fmt::format("the slave station ({}) sent no cantilever stiffness (kz {}): it is older than this "
                    "master",
                    sc.surface, sc.kz));
  runtime::StackConfig c;
  c.surface = local_scan.empty() ? sc.surface : local_scan;
  c.channel = sc.surface_channel;
  scan_ = runtime::load_stack_scan(c, &format_);
  if (scan_.xres != sc.scan_xres || scan_.yres != sc.scan_yres || !same_length(scan_.xreal, sc.scan_xreal) ||
      !same_length(scan_.yreal, sc.scan_yreal))
    throw Error(
        fmt::format("the scan read for the view, {}, is {} x {} px, {:.6g} x {:.6g} um; the slave station's "
                    "({}) is {} x {} px, {:.6g} x {:.6g} um: give --view-surface a copy of the station's scan",
                    c.surface, scan_.xres, scan_.yres, 1e6 * scan_.xreal, 1e6 * scan_.yreal, sc.surface, sc.scan_xres,
                    sc.scan_yres, 1e6 * sc.scan_xreal, 1e6 * sc.scan_yreal));
  virtual_ = dynamic_cast<master::VirtualDevice*>(&station.device());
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
