// `telenano master --gui`: the GUI's rescans over the master station's
// net::MasterRescans (docs/net.md, "Rescans"): the slave station images the
// window over DDS, the hold and the fade are MasterRescans' own. The GUI's
// thread is the session's control thread and polls them once a frame (the
// station's publisher does not: MasterStationParams::poll_rescans off). The
// picture is copied only when it changed, the drift only when a rescan came.
#pragma once

#include <optional>

#include "telenano/gui/gui_rescans.hpp"
#include "telenano/net/master_rescans.hpp"
#include "telenano/runtime/session.hpp"

namespace telenano::app {

class MasterGuiRescans final : public gui::GuiRescans {
 public:
  MasterGuiRescans(runtime::Session& session, net::MasterRescans& rescans);

  void request(const imaging::ScanWindow& window, const std::string& reason) override {
    (void)rescans_.request(window, reason);
  }
  imaging::ScanWindow window_around(double x, double y) const override { return rescans_.window_around(x, y); }
  void poll() override;
  bool busy() const override { return rescans_.busy(); }
  gui::GuiRescanActivity activity() const override;

  std::size_t count() const override { return count_; }
  void append_since(std::size_t first, std::vector<gui::GuiRescanRecord>& out) const override;

  const imaging::Picture& picture() const override { return *picture_; }

  runtime::RescanSettings settings() const override;
  void set_settings(const runtime::RescanSettings& s) override;
  runtime::RescanPolicy policy() const override;
  void set_policy(const runtime::RescanPolicy& p) override;

  const imaging::DriftEstimator& drift() const override { return drift_; }
  std::size_t failed_registrations() const override { return failed_; }

 private:
  runtime::Session& session_;
  net::MasterRescans& rescans_;
  std::optional<imaging::Picture> picture_;  // as of the last poll
  imaging::DriftEstimator drift_;            // as of the last rescan
  std::size_t failed_ = 0;
  std::size_t count_ = 0;  // rescans finished as of the last poll
};

}  // namespace telenano::app
