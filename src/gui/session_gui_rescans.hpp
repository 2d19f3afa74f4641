// The GUI's rescans over its own session's runtime::SessionRescans: the
// simulated AFM in this process images the window and the hold lasts as
// long as its scan on the session's clock. Private to the gui module.
#pragma once

#include "telenano/gui/gui_rescans.hpp"
#include "telenano/runtime/session_rescans.hpp"

namespace telenano::gui {

class SessionGuiRescans final : public GuiRescans {
 public:
  SessionGuiRescans(runtime::Session& session, runtime::SessionRescans& rescans)
      : session_(session), rescans_(rescans) {}

  void request(const imaging::ScanWindow& window, const std::string& reason) override {
    rescans_.request(window, reason);
  }
  imaging::ScanWindow window_around(double x, double y) const override {
    return rescans_.rescanner().window_around(x, y);
  }
  void poll() override { (void)rescans_.poll(); }
  bool busy() const override { return rescans_.busy(); }
  GuiRescanActivity activity() const override;

  std::size_t count() const override { return rescans_.rescanner().rescans().size(); }
  void append_since(std::size_t first, std::vector<GuiRescanRecord>& out) const override;

  const imaging::Picture& picture() const override { return rescans_.rescanner().picture(); }

  runtime::RescanSettings settings() const override { return rescans_.rescanner().settings(); }
  void set_settings(const runtime::RescanSettings& s) override { rescans_.rescanner().set_settings(s); }
  runtime::RescanPolicy policy() const override { return rescans_.policy(); }
  void set_policy(const runtime::RescanPolicy& p) override { rescans_.set_policy(p); }

  const imaging::DriftEstimator& drift() const override { return rescans_.drift(); }
  std::size_t failed_registrations() const override { return rescans_.failed_registrations(); }

 private:
  runtime::Session& session_;
  runtime::SessionRescans& rescans_;
};

}  // namespace telenano::gui
