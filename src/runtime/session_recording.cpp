#include "telenano/runtime/session_recording.hpp"

#include <algorithm>

#include "telenano/runtime/recorder_format.hpp"

namespace telenano::runtime {

std::unique_ptr<Recorder> start_recording(Session& session, const std::filesystem::path& path,
                                          std::string description) {
  RecorderParams rp;
  rp.sample_rate = session.params().rate_hz;
  rp.description = recfmt::fit_description(std::move(description));
  auto recorder = std::make_unique<Recorder>(path, rp);
  recorder->start();
  session.attach_recorder(*recorder);
  return recorder;
}

void stop_recording(Session& session, Recorder& recorder) {
  session.detach_recorder();
  recorder.stop();
}

RecordingSummary summarize(const Recording& recording) noexcept {
  RecordingSummary r;
  r.samples = recording.samples.size();
  r.events = recording.events.size();
  for (const LoopSample& s : recording.samples) {
    r.fz_min = std::min(r.fz_min, s.f_T_S[2]);
    r.fz_max = std::max(r.fz_max, s.f_T_S[2]);
    r.max_hand_force = std::max(r.max_hand_force, to_vec3(s.f_DM).norm());
    r.contact_ticks += s.contact;
  }
  return r;
}

RecordingSummary summarize_recording(const std::filesystem::path& path) { return summarize(read_recording(path)); }

}  // namespace telenano::runtime
