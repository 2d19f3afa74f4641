// `telenano run [stack options] [--objects FILE] [--seconds S] [--record FILE] [--json]`: one
// headless teleoperation session on the real-time haptic thread (scripted
// operator, simulated hand or a replayed session driving the simulated AFM),
// optionally recorded (`telenano export FILE --csv|--hdf5` converts it).
// Ends when the scripted or replayed motion ends, or after --seconds.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "command.hpp"
#include "session_options.hpp"

namespace telenano::app {
namespace {

void run_session(const SessionRunOptions& o) {
  if (!(o.seconds > 0.0 && o.seconds <= 24 * 3600.0))
    throw InvalidParameter("--seconds", o.seconds, "must be in (0, 86400] s");
  if (o.stack.device == "virtual")
    throw InvalidParameter("--device", "virtual", "needs the GUI's mouse (telenano gui); use scripted, hand or replay");
  runtime::StackConfig c = to_stack_config(o.stack);
  c.session.duration = o.seconds;
  c.session.stop_when_device_finishes = true;
  runtime::TeleopStack stack(c);
  runtime::Session& s = stack.session();

  std::unique_ptr<runtime::Recorder> recorder;
  if (!o.record.empty())
    recorder =
        runtime::start_recording(s, o.record,
                                 fmt::format("telenano run: surface {} device {} profile {} alpha_p {} alpha_f {}",
                                             c.surface, c.device, c.profile.name, c.position_scale, c.force_scale));
  s.start();
  s.wait();
  if (recorder) runtime::stop_recording(s, *recorder);

  const runtime::LoopStats& st = s.stats();
  nlohmann::json doc = session_json(s);
  doc["components_us"] = components_us(st);
  doc["objects"] = stack.objects().size();
  if (const objects::ObjectWorld* w = stack.object_world()) {
    // The thread has stopped: the world may be read.
    const objects::ObjectWorldCounters& k = w->counters();
    doc["object_pushes"] = {{"pushes", k.pushes},
                            {"moves", k.moves},
                            {"slip_events", k.slip_events},
                            {"breaks", k.breaks},
                            {"neighbour_moves", k.neighbour_moves},
                            {"pieces", w->size()}};
  }
  const auto recording = add_recording_json(doc, o.record, recorder.get());
  if (recording) doc["events"] = recording->events;
  if (o.json) {
    print_json(doc);
    return;
  }
  std::cout << fmt::format("{} ticks at {} Hz ({:.3f} s), SCHED_FIFO {}, {} missed deadlines\n", s.ticks(),
                           c.session.rate_hz, doc["seconds"].get<double>(),
                           s.realtime_granted() ? "granted" : "not granted", st.missed.load());
  std::cout << fmt::format("period error p99 {:.1f} us, tick p99 {:.1f} us\n",
                           doc["period_error_us"]["p99"].get<double>(), doc["tick_us"]["p99"].get<double>());
  if (recording) std::cout << recording_line(o.record, *recording);
  if (const objects::ObjectWorld* w = stack.object_world())
    std::cout << fmt::format("{} objects: {} pushes moved them {} times, {} rods broke\n", w->size(),
                             w->counters().pushes, w->counters().moves, w->counters().breaks);
}

const RegisterCommand kRun("run", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("run", "Run one headless teleoperation session (optionally recorded)");
  auto o = std::make_shared<SessionRunOptions>();
  add_stack_options(*cmd, o->stack);
  cmd->add_option("--seconds", o->seconds, "Longest loop time [s]")->capture_default_str();
  cmd->add_option("--record", o->record, "Record every tick into this session file");
  cmd->add_flag("--json", o->json, "Print a JSON summary");
  cmd->callback([o] { run_session(*o); });
});

}  // namespace
}  // namespace telenano::app
