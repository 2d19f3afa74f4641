#include "telenano/runtime/session_rescans.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <system_error>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/surface/write_gwy.hpp"

namespace telenano::runtime {

SessionRescans::SessionRescans(Session& session, const surface::HeightMap& scan, const objects::ObjectWorld* world,
                               const slave::SimulatedAfmParameters& instrument, const RescanSettings& settings,
                               const RescanPolicy& policy)
    : session_(session),
      scan_(scan),
      policy_(policy),
      // Motion a rescan can see: half its pixel.
      replica_(world, 0.5 * settings.size / static_cast<double>(std::max<std::size_t>(settings.px, 1))),
      rescanner_(instrument, scan, replica_.scene(), settings),
      driver_(session, rescanner_),
      drift_(policy.estimator) {
  check_policy(policy);
  next_reference_ = policy.every;
}

void SessionRescans::check_policy(const RescanPolicy& policy) {
  if (policy.compensate_drift && policy.every <= 0.0) {
    throw InvalidParameter("--compensate-drift", "on", "needs reference rescans (--rescan-every and --rescan-at)");
  }
  require_non_negative("--rescan-every", policy.every);
  require_positive("rescan.quiet", policy.quiet);
  require_finite("--rescan-at", policy.reference);
  if (!policy.folder.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(policy.folder, ec);
    if (ec) throw FileError(policy.folder.string(), ec.message());
  }
}

void SessionRescans::set_policy(const RescanPolicy& policy) {
  check_policy(policy);
  const bool moved = policy.reference.head<2>() != policy_.reference.head<2>();
  const bool stopped = policy_.compensate_drift && !policy.compensate_drift;
  policy_ = policy;
  next_reference_ = session_.latest().t + policy.every;
  // Another feature: its images do not register against the old one's.
  if (moved) drift_.reset();
  if (stopped) {
    // The stage back to the operator's positions (the session holds the
    // last feed-forward until told otherwise).
    SessionCommand ff;
    ff.code = SessionCommandCode::kDriftFeedForward;
    ff.value = session_.latest().t;
    if (session_.post(ff)) rescanner_.set_compensation(Vec3::Zero(), Vec3::Zero(), ff.value);
  }
}

void SessionRescans::request(const imaging::ScanWindow& window, std::string reason) {
  driver_.request(window, std::move(reason));
}

std::string SessionRescans::file_of(std::size_t index) const {
  if (policy_.folder.empty()) return {};
  return (policy_.folder / fmt::format("rescan-{:03d}.gwy", index)).string();
}

void SessionRescans::save(const Rescan& r) {
  // The recording's note: which rescan, why and where (the text holds 39 bytes).
  SessionCommand note;
  note.code = SessionCommandCode::kNote;
  note.value = static_cast<double>(r.index);
  const std::string text = fmt::format("rescan {} {}", r.index, r.reason);
  std::strncpy(note.text, text.c_str(), sizeof(note.text) - 1);
  (void)session_.post(note);
  if (policy_.folder.empty()) return;
  std::vector<surface::HeightMap> channels = r.result.channels;
  const std::vector<std::pair<std::string, std::string>> meta = {
      {"telenano:rescan_index", std::to_string(r.index)},
      {"telenano:rescan_reason", r.reason},
      {"telenano:rescan_t_start_s", fmt::format("{:.9g}", r.t_start)},
      {"telenano:rescan_seconds", fmt::format("{:.9g}", r.seconds)},
      {"telenano:rescan_window_m",
       fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}", r.window.x0, r.window.y0, r.window.width, r.window.height)},
      {"telenano:rescan_drift_m", fmt::format("{:.6g},{:.6g},{:.6g}", r.drift.x(), r.drift.y(), r.drift.z())}};
  for (surface::HeightMap& m : channels) {
    m.metadata.insert(m.metadata.end(), meta.begin(), meta.end());
    // The window's place in the scan, as Gwyddion reads offsets (top-left, y down).
    m.xoff = scan_.xoff + r.window.x0;
    m.yoff = scan_.yoff + (scan_.yreal - r.window.y0 - r.window.height);
  }
  surface::write_gwy_file(file_of(r.index), channels);
}

void SessionRescans::apply_policy(double t, bool reference) {
  // What moved makes the picture stale there. Without rescans after pushes it
  // learns so at once; with them, once the push has ended, and the rescan
  // then covers all that moved (at least the settings' size).
  if (replica_.moved() && (!policy_.after_push || t > replica_.last_motion() + policy_.quiet)) {
    const Vec3 lo = replica_.moved_min(), hi = replica_.moved_max();
    rescanner_.picture().mark_changed(lo.x(), lo.y(), hi.x(), hi.y());
    if (policy_.after_push) {
      const double size = std::max({rescanner_.settings().size, hi.x() - lo.x(), hi.y() - lo.y()});
      const Vec3 c = 0.5 * (lo + hi);
      driver_.request(rescanner_.window_around(c.x(), c.y(), size), "after push");
    }
    replica_.clear_motion();
  }
  if (reference && policy_.every > 0.0 && t >= next_reference_ && !driver_.busy()) {
    driver_.request(rescanner_.window_around(policy_.reference.x(), policy_.reference.y()), "reference");
    next_reference_ = t + policy_.every;
  }
}

void SessionRescans::measure_drift(const Rescan& r) {
  const double mid = r.t_start + 0.5 * r.seconds;  // the rows were scanned over the whole scan
  const std::optional<SessionCommand> ff =
      drift_.add(r.height, mid, rescanner_.compensation_at(mid), session_.latest().t, policy_.compensate_drift);
  if (ff && session_.post(*ff))
    rescanner_.set_compensation(DriftTracker::feed_forward_at(*ff, ff->value), Vec3(ff->vec[3], ff->vec[4], ff->vec[5]),
                                ff->value);
}

void SessionRescans::follow_dents(const deformation::DeformerParams& params) {
  deformation::DeformerParams plastic = params;
  plastic.recovery = deformation::Recovery::kPlastic;  // the dents that stay are what a rescan sees
  dents_ = std::make_unique<deformation::SurfaceDeformer>(scan_, plastic);
  dented_ = &dents_->deformed();
}

void SessionRescans::replay_dents() {
  if (!dents_) return;
  DeformationEvent ev;
  while (session_.pop_deformation(ev)) (void)(ev.touching ? dents_->touch(ev.contact) : dents_->release());
}

const Rescan* SessionRescans::poll() {
  replica_.follow(session_);
  replay_dents();
  apply_policy(session_.latest().t, true);
  const Rescan* r = driver_.poll(substrate(), replica_.scene());
  if (r != nullptr) {
    save(*r);
    if (r->reason == "reference") measure_drift(*r);
  }
  return r;
}

std::size_t SessionRescans::finish() {
  replica_.follow(session_);
  replay_dents();
  const double t = session_.latest().t;
  // The session is over: a push that ended is over however short the pause.
  apply_policy(std::numeric_limits<double>::infinity(), false);
  std::size_t n = 0;
  for (const RescanDriver::Request& q : driver_.take_pending()) {
    save(rescanner_.rescan(substrate(), replica_.scene(), q.window, t, q.reason));
    ++n;
  }
  return n;
}

}  // namespace telenano::runtime
