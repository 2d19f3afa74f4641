// A Session's recording as the commands and the GUI make it: a Recorder
// created, started and attached in one call, detached and stopped in
// another, and the figures of the file read back afterwards.
//
// Setup code (the control thread); nothing here is real-time.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "telenano/runtime/recorder.hpp"
#include "telenano/runtime/recorder_reader.hpp"
#include "telenano/runtime/session.hpp"

namespace telenano::runtime {

// Creates `path`, starts its writer thread and attaches it to `session`,
// the header holding the session's rate and `description` cut to the
// longest one the format holds (recfmt::kDescriptionMax). Throws what
// Recorder throws (FileError for the file), Error when the session already
// has a recorder.
std::unique_ptr<Recorder> start_recording(Session& session, const std::filesystem::path& path, std::string description);
// Detaches `recorder` from `session` and stops it (everything queued is
// written). Throws FileError when a write failed during the session.
void stop_recording(Session& session, Recorder& recorder);

// What a run's summary says of its recording.
struct RecordingSummary {
  std::size_t samples = 0;
  std::size_t events = 0;
  double fz_min = 0.0;            // most attractive sensed Fz, f_T_S z [N] (0 when never < 0)
  double fz_max = 0.0;            // most repulsive [N] (0 when never > 0)
  double max_hand_force = 0.0;    // largest |f_DM| commanded to the device [N]
  std::size_t contact_ticks = 0;  // samples with the tip in contact
};
RecordingSummary summarize(const Recording& recording) noexcept;
// Reads the session file at `path` and summarizes it (throws what read_recording throws).
RecordingSummary summarize_recording(const std::filesystem::path& path);

}  // namespace telenano::runtime
