#include "master_gui_rescans.hpp"

#include <algorithm>

#include "telenano/core/error.hpp"

namespace telenano::app {
namespace {

// The fields the GUI's settings and policy share with MasterRescanParams,
// either way (px checked against the station's bound before).
template <class To, class From>
void copy_settings(To& to, const From& from) {
  to.px = static_cast<decltype(to.px)>(from.px);
  to.line_rate = from.line_rate;
  to.size = from.size;
  to.fade = from.fade;
}

template <class To, class From>
void copy_policy(To& to, const From& from) {
  to.after_push = from.after_push;
  to.quiet = from.quiet;
  to.every = from.every;
  to.reference = from.reference;
  to.compensate_drift = from.compensate_drift;
}

}  // namespace

MasterGuiRescans::MasterGuiRescans(runtime::Session& session, net::MasterRescans& rescans)
    : session_(session),
      rescans_(rescans),
      picture_(rescans.picture()),
      drift_(rescans.drift()),
      failed_(rescans.failed_registrations()),
      count_(rescans.count()) {}

void MasterGuiRescans::poll() {
  rescans_.poll(session_, session_.latest());
  if (std::optional<imaging::Picture> p = rescans_.picture_unless(picture_->version())) picture_ = std::move(p);
  const std::size_t n = rescans_.count();
  if (n == count_) return;
  // A rescan finished: a reference rescan may have measured the drift.
  count_ = n;
  drift_ = rescans_.drift();
  failed_ = rescans_.failed_registrations();
}

gui::GuiRescanActivity MasterGuiRescans::activity() const {
  gui::GuiRescanActivity a;
  a.holding = rescans_.busy();
  const std::optional<net::MasterRescanInFlight> f = rescans_.in_flight();
  if (!f) return a;
  a.holding = true;
  a.reason = f->reason;
  a.window = f->window;
  a.scanning = f->scanning;
  a.ends_at = f->ends_at;
  return a;
}

void MasterGuiRescans::append_since(std::size_t first, std::vector<gui::GuiRescanRecord>& out) const {
  for (const net::MasterRescan& r : rescans_.rescans_from(first)) {
    gui::GuiRescanRecord g;
    g.index = r.index;
    g.reason = r.reason;
    g.status = r.status;
    g.window = r.window;
    g.t_start = r.t_start;
    g.seconds = r.seconds;
    g.xres = r.xres;
    g.yres = r.yres;
    g.update = r.update;
    g.height = r.height;
    out.push_back(std::move(g));
  }
}

runtime::RescanSettings MasterGuiRescans::settings() const {
  runtime::RescanSettings s;
  copy_settings(s, rescans_.params());
  return s;
}

void MasterGuiRescans::set_settings(const runtime::RescanSettings& s) {
  if (s.px > 512) throw InvalidParameter("rescan.px", static_cast<double>(s.px), "must be 8 .. 512 over DDS");
  net::MasterRescanParams p = rescans_.params();
  copy_settings(p, s);
  rescans_.set_params(p);
}

runtime::RescanPolicy MasterGuiRescans::policy() const {
  runtime::RescanPolicy r;
  copy_policy(r, rescans_.params());
  r.estimator = rescans_.params().estimator;
  return r;
}

void MasterGuiRescans::set_policy(const runtime::RescanPolicy& r) {
  net::MasterRescanParams p = rescans_.params();
  copy_policy(p, r);
  rescans_.set_params(p);
}

}  // namespace telenano::app
