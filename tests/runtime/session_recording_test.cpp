#include "telenano/runtime/session_recording.hpp"

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/runtime/recorder_format.hpp"
#include "telenano/runtime/teleop_stack.hpp"
#include "temp_path.hpp"

namespace telenano::runtime {
namespace {

StackConfig small_config() {
  StackConfig c;
  c.surface = "synthetic:tips,xres=64,yres=64";
  c.session.rate_hz = 2000.0;
  return c;
}

TEST(SessionRecording, RecordsTheTicksRunWhileAttached) {
  const auto path = test::temp_path("ticks.tnrec");
  TeleopStack stack(small_config());
  Session& s = stack.session();
  auto recorder = start_recording(s, path, "a test run");
  for (int i = 0; i < 25; ++i) s.tick();
  stop_recording(s, *recorder);

  const Recording rec = read_recording(path);
  EXPECT_EQ(rec.sample_rate, 2000.0);
  EXPECT_EQ(rec.description, "a test run");
  EXPECT_EQ(rec.samples.size(), 25u);
  const RecordingSummary r = summarize_recording(path);
  EXPECT_EQ(r.samples, 25u);
  EXPECT_EQ(r.events, rec.events.size());
  EXPECT_GE(r.events, 2u);  // the session's start and stop
  std::filesystem::remove(path);
}

TEST(SessionRecording, ALongDescriptionIsCutToTheFormatsLimit) {
  const auto path = test::temp_path("long.tnrec");
  TeleopStack stack(small_config());
  Session& s = stack.session();
  auto recorder = start_recording(s, path, std::string(500, 'd'));
  stop_recording(s, *recorder);
  EXPECT_EQ(read_recording(path).description, std::string(recfmt::kDescriptionMax, 'd'));
  std::filesystem::remove(path);
}

TEST(SessionRecording, ASecondRecorderIsRefused) {
  const auto a = test::temp_path("a.tnrec"), b = test::temp_path("b.tnrec");
  TeleopStack stack(small_config());
  Session& s = stack.session();
  auto first = start_recording(s, a, "first");
  EXPECT_THROW((void)start_recording(s, b, "second"), Error);
  stop_recording(s, *first);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(SessionRecording, SummaryOfKnownSamples) {
  Recording rec;
  LoopSample s;
  s.f_T_S = {0.0, 0.0, -2e-9};
  s.f_DM = {3.0, 4.0, 0.0};  // |f| = 5 N
  s.contact = 1;
  rec.samples.push_back(s);
  s.f_T_S = {0.0, 0.0, 7e-9};
  s.f_DM = {0.0, 0.0, 1.0};
  s.contact = 0;
  rec.samples.push_back(s);
  rec.events.resize(3);
  const RecordingSummary r = summarize(rec);
  EXPECT_EQ(r.samples, 2u);
  EXPECT_EQ(r.events, 3u);
  EXPECT_EQ(r.fz_min, -2e-9);
  EXPECT_EQ(r.fz_max, 7e-9);
  EXPECT_EQ(r.max_hand_force, 5.0);
  EXPECT_EQ(r.contact_ticks, 1u);
  const RecordingSummary none = summarize(Recording{});
  EXPECT_EQ(none.samples, 0u);
  EXPECT_EQ(none.fz_min, 0.0);
  EXPECT_EQ(none.fz_max, 0.0);
}

}  // namespace
}  // namespace telenano::runtime
